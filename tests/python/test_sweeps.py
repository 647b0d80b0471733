"""Sweeps from Python: on the module's threads, through any concurrent.futures executor (a
process pool, a Dask cluster), and into an output folder that equals the command line's."""

import concurrent.futures
import multiprocessing
import os

import numpy as np
import pytest
from conftest import SOURCE_DIR
from path_laws import PurePursuit

import wmr

SHORT = {"duration": "8"}  # [s]
VALUES = ["-1", "-5", "-35"]


def _tree(folder):
    """Every file under `folder` by its relative path, with its bytes."""
    return {str(path.relative_to(folder)): path.read_bytes()
            for path in sorted(folder.rglob("*")) if path.is_file()}


def _cli_sweep(cli, out, plots, plants="kinematic"):
    args = ["sweep", "scenarios/mixed.yaml", "--set", "duration=8", "--param",
            "controller.k_theta", "--values", ",".join(VALUES), "--plant", plants, "--out", out,
            "--quiet"]
    code, _, err = cli(*(args + ([] if plots else ["--no-plots"])))
    assert code == 0, err


def assert_same_folders(ours, theirs):
    mine, cli = _tree(ours), _tree(theirs)
    assert sorted(mine) == sorted(cli)
    assert "sweep.csv" in mine and "sweep.md" in mine and "scenario.resolved.yaml" in mine
    assert f"001_k_theta={VALUES[1]}/kinematic.csv" in mine
    for name in mine:
        if name == ".wmr-manifest.json":
            continue  # names its own command line; the files it lists are compared here
        assert mine[name] == cli[name], name


@pytest.mark.parametrize("plots", [False, True], ids=["no-plots", "plots"])
def test_sweep_out_writes_what_the_command_line_writes(cli, tmp_path, plots):
    _cli_sweep(cli, tmp_path / "cli", plots)
    swept = wmr.sweep(wmr.load("scenarios/mixed.yaml", set=SHORT), "controller.k_theta",
                      [-1, -5, -35], plants="kinematic", out=tmp_path / "python", plots=plots)
    assert list(swept) == VALUES
    assert_same_folders(tmp_path / "python", tmp_path / "cli")
    assert any(name.endswith(".png") for name in _tree(tmp_path / "python")) == plots


def test_a_sweep_on_one_thread_equals_one_on_two():
    scenario = wmr.load("scenarios/mixed.yaml", set=SHORT)
    values = np.linspace(-2.0, -30.0, 12)
    one = wmr.sweep(scenario, "controller.k_theta", values, plants="kinematic", jobs=1)
    two = wmr.sweep(scenario, "controller.k_theta", values, plants="kinematic", jobs=2)
    assert list(one) == list(two)
    for value in one:
        assert one[value].summary == two[value].summary
        for column in one[value]["kinematic"]:
            assert np.array_equal(one[value]["kinematic"][column],
                                  two[value]["kinematic"][column], equal_nan=True)


def test_the_first_bad_value_has_the_command_lines_message_and_nothing_is_written(cli,
                                                                                  tmp_path):
    values = [f"-{k}" for k in range(1, 40)]
    values[25] = "soft"
    values[31] = "[1, 2]"
    code, _, err = cli("sweep", "scenarios/mixed.yaml", "--param", "controller.k_theta",
                       "--values", ",".join(values).replace("[1, 2]", "x"), "--plant",
                       "kinematic", "--out", tmp_path / "cli", "--quiet")
    assert code == 2 and err.count("\n") == 1, err
    out = tmp_path / "sweep"
    with pytest.raises(wmr.ScenarioError) as raised:
        wmr.sweep("scenarios/mixed.yaml", "controller.k_theta", values, plants="kinematic",
                  jobs=2, out=out)
    assert str(raised.value) == err[len("wmr: "):].rstrip("\n")
    assert "soft" in str(raised.value)
    assert sorted(os.listdir(tmp_path)) == []


def _spawned_pool():
    # Spawned, not forked: a fork of a process whose threads hold locks can deadlock.
    return concurrent.futures.ProcessPoolExecutor(
        max_workers=2, mp_context=multiprocessing.get_context("spawn"),
        initializer=os.chdir, initargs=(str(SOURCE_DIR),))


def test_a_sweep_through_a_process_pool_writes_what_the_command_line_writes(cli, tmp_path):
    _cli_sweep(cli, tmp_path / "cli", plots=True)
    with _spawned_pool() as pool:
        swept = wmr.sweep(wmr.load("scenarios/mixed.yaml", set=SHORT), "controller.k_theta",
                          VALUES, plants="kinematic", out=tmp_path / "python", executor=pool)
    assert_same_folders(tmp_path / "python", tmp_path / "cli")
    here = wmr.sweep(wmr.load("scenarios/mixed.yaml", set=SHORT), "controller.k_theta", VALUES,
                     plants="kinematic")
    for value in VALUES:
        assert swept[value].summary == here[value].summary
        assert np.array_equal(swept[value]["kinematic"]["x"], here[value]["kinematic"]["x"])


def test_a_python_controller_travels_to_the_executor_with_each_task():
    built_in = wmr.load("scenarios/mixed.yaml", set={**SHORT, "controller.type": "pure_pursuit"})
    lookaheads = [0.2, 0.5]
    with _spawned_pool() as pool:
        theirs = {value: wmr.run(built_in.with_set({"controller.pure_pursuit.lookahead": value}),
                                 plants="kinematic") for value in lookaheads}
        ours = [wmr.sweep(built_in, "duration", ["8"], plants="kinematic",
                          controller=PurePursuit(lookahead=value), executor=pool)
                for value in lookaheads]
    for value, swept in zip(lookaheads, ours):
        np.testing.assert_allclose(swept["8"]["kinematic"]["x"], theirs[value]["kinematic"]["x"],
                                   rtol=0, atol=1e-9)


# Debian 12's tornado, under distributed, warns of its own deprecated call.
@pytest.mark.filterwarnings("ignore:make_current is deprecated:DeprecationWarning")
def test_a_sweep_on_a_local_dask_cluster_writes_what_the_command_line_writes(cli, tmp_path):
    distributed = pytest.importorskip("distributed", reason="needs python3-distributed")
    _cli_sweep(cli, tmp_path / "cli", plots=True)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        client.run(os.chdir, str(SOURCE_DIR))
        workers = {info["id"] for info in client.scheduler_info()["workers"].values()}
        assert len(workers) == 2
        swept = wmr.sweep(wmr.load("scenarios/mixed.yaml", set=SHORT), "controller.k_theta",
                          VALUES, plants="kinematic", out=tmp_path / "python",
                          executor=client.get_executor())
    assert list(swept) == VALUES
    assert_same_folders(tmp_path / "python", tmp_path / "cli")


class _LosesItsSecondTask(concurrent.futures.ThreadPoolExecutor):
    """An executor whose second task fails, as a lost worker's would."""

    submitted = 0

    def submit(self, fn, /, *args, **kwargs):
        self.submitted += 1
        if self.submitted == 2:
            def lost(*_, **__):
                raise RuntimeError("worker lost")
            return super().submit(lost)
        return super().submit(fn, *args, **kwargs)


def test_a_failed_task_raises_and_leaves_no_folder_behind(tmp_path):
    with _LosesItsSecondTask(max_workers=2) as pool, \
            pytest.raises(RuntimeError, match="worker lost"):
        wmr.sweep(wmr.load("scenarios/mixed.yaml", set=SHORT), "controller.k_theta", VALUES,
                  plants="kinematic", out=tmp_path / "sweep", executor=pool)
    assert os.listdir(tmp_path) == []


class _CancelsItsThirdTask(concurrent.futures.ThreadPoolExecutor):
    """An executor that cancels a task itself, as one shut down elsewhere would."""

    submitted = 0

    def submit(self, fn, /, *args, **kwargs):
        self.submitted += 1
        if self.submitted == 3:
            cancelled = concurrent.futures.Future()
            cancelled.cancel()
            cancelled.set_running_or_notify_cancel()  # as an executor's worker does
            return cancelled
        return super().submit(fn, *args, **kwargs)


def test_a_task_cancelled_in_the_executor_is_an_error_that_names_its_value(tmp_path):
    with _CancelsItsThirdTask(max_workers=2) as pool, \
            pytest.raises(concurrent.futures.CancelledError, match="k_theta = -35"):
        wmr.sweep(wmr.load("scenarios/mixed.yaml", set=SHORT), "controller.k_theta", VALUES,
                  plants="kinematic", out=tmp_path / "sweep", executor=pool)
    assert os.listdir(tmp_path) == []


class _RetriesEveryTask(concurrent.futures.ThreadPoolExecutor):
    """An executor that runs every task again, as one does that thought a worker lost: the
    first attempt of the first task dies after making its partial folder, every other first
    attempt finishes."""

    submitted = 0

    def submit(self, fn, /, *args, **kwargs):
        self.submitted += 1
        task = args[0]
        if self.submitted == 1:
            dead = os.path.join(task["dir"], task["folder"] + ".partial")
            os.mkdir(dead)
            with open(os.path.join(dead, "kinematic.csv"), "w") as cut:
                cut.write("cut short")
        else:
            fn(*args, **kwargs)
        return super().submit(fn, *args, **kwargs)


def test_tasks_run_again_give_the_command_lines_folder(cli, tmp_path):
    _cli_sweep(cli, tmp_path / "cli", plots=False)
    with _RetriesEveryTask(max_workers=2) as pool:
        wmr.sweep(wmr.load("scenarios/mixed.yaml", set=SHORT), "controller.k_theta", VALUES,
                  plants="kinematic", out=tmp_path / "python", plots=False, executor=pool)
    assert_same_folders(tmp_path / "python", tmp_path / "cli")


class _EditsTheFile(concurrent.futures.ThreadPoolExecutor):
    """An executor before whose first task someone edits the scenario file."""

    def __init__(self, scenario_file, **kwargs):
        super().__init__(**kwargs)
        self.scenario_file = scenario_file

    def submit(self, fn, /, *args, **kwargs):
        text = self.scenario_file.read_text()
        self.scenario_file.write_text(text.replace("k_l: -0.1", "k_l: -0.9"))
        return super().submit(fn, *args, **kwargs)


def test_an_edit_to_the_scenario_file_during_a_sweep_changes_no_run(tmp_path):
    scenario_file = tmp_path / "mixed.yaml"
    scenario_file.write_text((SOURCE_DIR / "scenarios/mixed.yaml").read_text())
    before = wmr.sweep(wmr.load(scenario_file, set=SHORT), "controller.k_theta", VALUES,
                       plants="kinematic")
    with _EditsTheFile(scenario_file, max_workers=2) as pool:
        during = wmr.sweep(wmr.load(scenario_file, set=SHORT), "controller.k_theta", VALUES,
                           plants="kinematic", executor=pool)
    assert "k_l: -0.9" in scenario_file.read_text()
    for value in VALUES:
        assert np.array_equal(during[value]["kinematic"]["x"], before[value]["kinematic"]["x"])
