"""The module's results are the command line's outputs, to the last bit."""

import json

import numpy as np
import pytest
from conftest import physics_plants, read_csv

import wmr

SHORT = {"duration": "12"}  # [s]: the mixed path's first two corners, kept quick


def assert_columns_equal(arrays, csv_columns):
    assert list(arrays) == list(csv_columns)
    for name, column in csv_columns.items():
        # The CSV prints shortest round-trip doubles, so reading them back gives the same
        # doubles; equal here means equal bits (up to the sign of zero, which the CSV drops).
        assert np.array_equal(arrays[name], column, equal_nan=True), name


def test_a_run_equals_the_command_lines_files(cli, tmp_path):
    plants = ["kinematic", *physics_plants()[:1]]
    code, _, err = cli("run", "scenarios/mixed.yaml", "--set", "duration=12", "--plant",
                       ",".join(plants), "--out", tmp_path, "--no-plots", "--quiet")
    assert code == 0, err
    result = wmr.run(wmr.load("scenarios/mixed.yaml", set=SHORT), plants=plants)
    assert list(result) == plants
    for plant in plants:
        assert_columns_equal(result[plant], read_csv(tmp_path / f"{plant}.csv"))
        assert len(result[plant]["t"]) == 12 / 0.05 + 1
    assert result.summary == json.loads((tmp_path / "summary.json").read_text())
    if len(plants) == 2:
        gap = read_csv(tmp_path / "comparison.csv")
        assert np.array_equal(result.gap["t"], gap["t"])
        assert np.array_equal(result.gap["position"], gap["position_gap"])
        assert np.array_equal(result.gap["heading"], gap["heading_gap"])
        assert list(result.gaps) == [tuple(plants)]


def test_the_log_columns_hold_what_they_name():
    result = wmr.run("scenarios/mixed.yaml", plants="kinematic")
    log = result["kinematic"]
    # e_l is the distance to the carrot less rho, worked out from the logged poses.
    distance = np.hypot(log["x_ref"] - log["x"], log["y_ref"] - log["y"])
    np.testing.assert_allclose(log["e_l"], distance - 0.05, atol=1e-12)
    np.testing.assert_array_equal(log["t"], np.arange(len(log["t"])) * 0.05)
    assert log.failure is None and not result.failed
    assert result.gap is None


def test_a_sweep_equals_the_command_lines(cli, tmp_path):
    values = ["-1", "-35"]
    code, _, err = cli("sweep", "scenarios/mixed.yaml", "--set", "duration=12", "--param",
                       "controller.k_theta", "--values", ",".join(values), "--plant",
                       "kinematic", "--out", tmp_path, "--no-plots", "--quiet")
    assert code == 0, err
    swept = wmr.sweep(wmr.load("scenarios/mixed.yaml", set=SHORT), "controller.k_theta",
                      [-1, "-35"], plants="kinematic")
    assert list(swept) == values
    for index, value in enumerate(values):
        folder = tmp_path / f"{index:03d}_k_theta={value}"
        assert_columns_equal(swept[value]["kinematic"], read_csv(folder / "kinematic.csv"))
        assert swept[value].summary == json.loads((folder / "summary.json").read_text())


def test_a_comparison_equals_the_command_lines(cli, tmp_path):
    controllers = ["carrot_iol", "pure_pursuit"]
    code, _, err = cli("compare", "scenarios/mixed.yaml", "--set", "duration=12",
                       "--controllers", ",".join(controllers), "--plant", "kinematic", "--out",
                       tmp_path, "--no-plots", "--quiet")
    assert code == 0, err
    compared = wmr.compare(wmr.load("scenarios/mixed.yaml", set=SHORT), controllers,
                           plants="kinematic")
    assert compared.csv == (tmp_path / "compare.csv").read_text()
    assert [row["controller"] for row in compared.rows] == controllers
    for controller in controllers:
        assert_columns_equal(compared[controller]["kinematic"],
                             read_csv(tmp_path / controller / "kinematic.csv"))


def test_from_dict_is_the_same_scenario_as_its_file(tmp_path):
    data = {
        "name": "square",
        "duration": 4.0,
        "initial_pose": [0.1, -0.1, 0.0],
        "robot": {"wheel_radius": 0.1, "track_width": 0.3},
        "controller": {"dt": 0.05, "k_theta": -5},
        "trajectory": {"type": "circle", "radius": 1.0, "angular_speed": 0.2},
    }
    (tmp_path / "square.yaml").write_text(
        "name: square\nduration: 4.0\ninitial_pose: [0.1, -0.1, 0.0]\n"
        "robot: {wheel_radius: 0.1, track_width: 0.3}\ncontroller: {dt: 0.05, k_theta: -5}\n"
        "trajectory: {type: circle, radius: 1.0, angular_speed: 0.2}\n")
    from_file = wmr.run(wmr.load(tmp_path / "square.yaml"), plants="kinematic")
    from_dict = wmr.run(wmr.Scenario.from_dict(data), plants="kinematic")
    assert_columns_equal(from_dict["kinematic"], dict(from_file["kinematic"]))
    assert from_dict.summary["parameters"] == from_file.summary["parameters"]


def test_to_pandas_needs_pandas_or_gives_one_frame():
    result = wmr.run("scenarios/mixed.yaml", plants="kinematic")
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="pandas"):
            result.to_pandas()
        return
    frame = result.to_pandas()
    assert list(frame.columns[:2]) == ["plant", "t"]
    assert len(frame) == len(result["kinematic"]["t"])


def test_sweep_results_are_keyed_as_the_values_were_given():
    values = [-1, "-5", np.float64(-10.0)]
    swept = wmr.sweep(wmr.load("scenarios/mixed.yaml", set=SHORT), "controller.k_theta", values,
                      plants="kinematic")
    assert list(swept) == ["-1", "-5", "-10.0"]  # the texts, as the command line names them
    assert swept[-1] is swept["-1"]
    assert swept[-1.0] is swept["-1"]  # any equal number
    assert swept[-5] is swept["-5"]
    assert swept[np.float64(-10.0)] is swept["-10.0"]
    assert swept[np.int32(-10)] is swept["-10.0"]
    assert -1 in swept and -2 not in swept
    with pytest.raises(KeyError):
        swept[-2]
    # Each result is the run of its own value.
    for text in swept:
        assert swept[text].scenario.parameters["controller"]["k_theta"] == float(text)


def test_numpy_scalars_and_arrays_are_scenario_values():
    scenario = wmr.load("scenarios/mixed.yaml",
                        set={"initial_pose": np.array([0.1, -0.2, 0.05]),
                             "controller.k_theta": np.float64(-8.0),
                             "controller.max_wheel_speed": np.int64(25)})
    settings = scenario.parameters
    assert settings["initial_pose"] == [0.1, -0.2, 0.05]
    assert settings["controller"]["k_theta"] == -8.0
    assert settings["controller"]["max_wheel_speed"] == 25
    swept = wmr.sweep(scenario.with_set(SHORT), "controller.k_l", np.array([-0.1, -0.2]),
                      plants="kinematic")
    assert list(swept) == ["-0.1", "-0.2"]
    assert swept[np.float64(-0.2)] is swept["-0.2"]


def _tree(folder):
    """Every file under `folder` by its relative path, with its bytes; the manifest without
    its creation time."""
    files = {}
    for path in sorted(folder.rglob("*")):
        if path.is_file():
            files[str(path.relative_to(folder))] = path.read_bytes()
    return files


@pytest.mark.parametrize("plots", [False, True], ids=["no-plots", "plots"])
def test_run_out_writes_what_the_command_line_writes(cli, tmp_path, plots):
    args = ["run", "scenarios/mixed.yaml", "--set", "duration=12", "--plant", "kinematic",
            "--out", tmp_path / "cli", "--quiet"] + ([] if plots else ["--no-plots"])
    code, _, err = cli(*args)
    assert code == 0, err
    result = wmr.run(wmr.load("scenarios/mixed.yaml", set=SHORT), plants="kinematic",
                     out=tmp_path / "python", plots=plots)
    assert not result.failed
    ours, theirs = _tree(tmp_path / "python"), _tree(tmp_path / "cli")
    assert sorted(ours) == sorted(theirs)
    assert "kinematic.csv" in ours and "summary.json" in ours
    assert any(name.endswith(".png") for name in ours) == plots
    for name in ours:
        if name == ".wmr-manifest.json":
            continue  # names its own command line; its files are compared above
        assert ours[name] == theirs[name], name


def test_run_out_refuses_a_folder_wmr_did_not_write_before_the_run(tmp_path):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("my own file\n")
    with pytest.raises(wmr.ScenarioError) as raised:
        wmr.run("scenarios/mixed.yaml", plants="kinematic", out=mine)
    assert str(mine) in str(raised.value)
    assert (mine / "notes.txt").read_text() == "my own file\n"
    assert sorted(p.name for p in mine.iterdir()) == ["notes.txt"]
