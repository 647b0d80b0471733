"""wmr_reproduce's refusals, which come before any run: its arguments, and what is in the way
of the reports it would put in place."""

import os
import pathlib
import subprocess

import pytest


@pytest.fixture
def reproduce():
    binary = os.environ.get("WMR_BINARY")
    if not binary:
        pytest.skip("WMR_BINARY is not set (ctest sets it)")
    program = pathlib.Path(binary).parent / "wmr_reproduce"
    if not program.exists():
        pytest.skip("wmr_reproduce is not built (it needs both physics plants)")

    def call(*args):
        done = subprocess.run([str(program), *map(str, args)], capture_output=True, text=True,
                              timeout=60, check=False)
        return done.returncode, done.stderr
    return call


def test_an_option_given_twice_or_an_empty_root_is_refused(reproduce, tmp_path):
    for args, words in ((["--plots", "png", "--plots", "pdf"], "--plots is given more than once"),
                        (["--print-width", "page", "--print-width", "column"],
                         "--print-width is given more than once"),
                        ([""], "the repository's root is empty")):
        code, err = reproduce(*args)
        assert code == 2 and err.count("\n") == 1 and words in err, (args, err)


def test_a_file_in_the_way_of_a_report_is_refused_before_any_run(reproduce, tmp_path):
    root = tmp_path / "root"
    (root / "docs/templates").mkdir(parents=True)
    for name in ("reproduction.md", "comparison.md"):
        (root / "docs/templates" / name).write_text("{{provenance}}\n")
    mine = tmp_path / "mine.txt"
    mine.write_text("the user's own")
    (root / "docs/reproduction.md.partial").symlink_to(mine)
    code, err = reproduce(root)
    assert code == 2 and "reproduction.md.partial: in the way" in err, err
    assert mine.read_text() == "the user's own"
    assert sorted(p.name for p in (root / "docs").iterdir()) == [
        "reproduction.md.partial", "templates"]
    (root / "docs/reproduction.md.partial").unlink()
    (root / "docs/comparison.md").mkdir()
    code, err = reproduce(root)
    assert code == 2 and "comparison.md: not a file" in err, err


def test_plots_is_true_or_false():
    import wmr
    scenario = wmr.load("scenarios/line.yaml", set={"duration": "1"})
    for plots in ("svg", "png,pdf", ["png"], None):
        with pytest.raises(TypeError, match="plots: True or False"):
            wmr.run(scenario, plants="kinematic", plots=plots)
        with pytest.raises(TypeError, match="plots: True or False"):
            wmr.sweep(scenario, "controller.k_l", [-1], plants="kinematic", plots=plots)
