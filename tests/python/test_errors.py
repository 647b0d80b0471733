"""Bad input raises wmr.ScenarioError with the command line's message (less its `wmr: `)."""

import pytest

import wmr


def cli_message(cli, *args):
    code, _, err = cli(*args)
    assert code == 2, err
    assert err.startswith("wmr: ") and err.count("\n") == 1, err
    return err[len("wmr: "):].rstrip("\n")


def test_a_bad_override_has_the_command_lines_message(cli):
    expected = cli_message(cli, "validate", "scenarios/mixed.yaml", "--set",
                           "controller.k_theta=abc")
    with pytest.raises(wmr.ScenarioError) as raised:
        wmr.load("scenarios/mixed.yaml", set={"controller.k_theta": "abc"})
    assert str(raised.value) == expected
    assert raised.value.key == "controller.k_theta"
    assert isinstance(raised.value, ValueError)


def test_a_bad_file_names_its_line_and_key(cli, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("duration: 10\ninitial_pose: [0, 0, 0]\ncontroller:\n  k_l: 0.5\n"
                   "trajectory: {type: line}\n")
    expected = cli_message(cli, "validate", bad)
    with pytest.raises(wmr.ScenarioError) as raised:
        wmr.load(bad)
    assert str(raised.value) == expected
    error = raised.value
    assert (error.file, error.line, error.key) == (str(bad), 4, "controller.k_l")


def test_a_dict_names_the_line_of_its_key(cli, tmp_path):
    # The same scenario as a file, written out by hand in the block style from_dict writes.
    text = "duration: 10\ninitial_pose: [0, 0, 0]\ncontroller:\n  k_l: 0.5\n" \
           "trajectory:\n  type: \"line\"\n"
    (tmp_path / "dict.yaml").write_text(text)
    expected = cli_message(cli, "validate", tmp_path / "dict.yaml")
    data = {"duration": 10, "initial_pose": [0, 0, 0], "controller": {"k_l": 0.5},
            "trajectory": {"type": "line"}}
    with pytest.raises(wmr.ScenarioError) as raised:
        wmr.Scenario.from_dict(data)
    assert "dict.yaml:" + str(raised.value) == expected.replace(str(tmp_path / "dict.yaml"),
                                                                "dict.yaml:dict.yaml")
    assert (raised.value.line, raised.value.key) == (4, "controller.k_l")


def test_missing_file_unknown_plant_and_bad_sweep_values(cli):
    expected = cli_message(cli, "validate", "scenarios/none.yaml")
    with pytest.raises(wmr.ScenarioError, match="none.yaml") as raised:
        wmr.load("scenarios/none.yaml")
    assert str(raised.value) == expected

    expected = cli_message(cli, "run", "scenarios/mixed.yaml", "--plant", "nope", "--no-plots")
    with pytest.raises(wmr.ScenarioError) as raised:
        wmr.run("scenarios/mixed.yaml", plants="nope")
    assert str(raised.value) == expected

    expected = cli_message(cli, "sweep", "scenarios/mixed.yaml", "--param", "controller.k_theta",
                           "--values", "-1,-1", "--plant", "kinematic", "--no-plots")
    with pytest.raises(wmr.ScenarioError) as raised:
        wmr.sweep("scenarios/mixed.yaml", "controller.k_theta", [-1, "-1"], plants="kinematic")
    assert str(raised.value) == expected

    expected = cli_message(cli, "sweep", "scenarios/mixed.yaml", "--param", "controller.k_theta",
                           "--values", "-1,x", "--plant", "kinematic", "--no-plots")
    with pytest.raises(wmr.ScenarioError) as raised:
        wmr.sweep("scenarios/mixed.yaml", "controller.k_theta", ["-1", "x"], plants="kinematic")
    assert str(raised.value) == expected


def test_values_that_are_not_yaml_are_refused_before_validation():
    with pytest.raises(TypeError, match="set"):
        wmr.load("scenarios/mixed.yaml", set=[("duration", 1)])
    with pytest.raises(TypeError, match="object"):
        wmr.Scenario.from_dict({"duration": object()})


def test_none_is_refused_where_a_key_needs_a_value(cli, tmp_path):
    # Once a null took the key's default in silence: duration: None ran 40 s.
    bad = tmp_path / "null.yaml"
    bad.write_text("duration:\ntrajectory: {type: mixed}\n")
    expected = cli_message(cli, "validate", bad)
    assert expected.endswith("duration: is empty (null); give it a value (the key is "
                             "required)"), expected
    with pytest.raises(wmr.ScenarioError, match=r"duration: is empty \(null\)"):
        wmr.load("scenarios/mixed.yaml", set={"duration": None})
    with pytest.raises(wmr.ScenarioError, match="is empty"):
        wmr.Scenario.from_dict({"duration": None, "trajectory": {"type": "mixed"}})
    # A key declared optional takes None as "not set".
    assert wmr.load("scenarios/mixed.yaml",
                    set={"controller.max_wheel_speed": None}).parameters["controller"][
                        "max_wheel_speed"] is None


def _import_wmr_in(python_path, prelude=""):
    """Imports wmr from `python_path` in a fresh interpreter; returns its stderr's last line."""
    import subprocess
    import sys
    env = {"PATH": "/usr/bin:/bin", "PYTHONPATH": str(python_path), "PYTHONDONTWRITEBYTECODE": "1"}
    done = subprocess.run([sys.executable, "-c", prelude + "import wmr"], env=env,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode != 0, done.stdout
    return done.stderr.strip().splitlines()[-1]


def test_an_interpreter_without_numpy_is_told_what_to_install():
    import os
    here = os.path.dirname(os.path.dirname(wmr.__file__))
    # numpy made unimportable, as in an interpreter that lacks it.
    last = _import_wmr_in(here, "import sys; sys.modules['numpy'] = None; ")
    assert last.startswith("ImportError: wmr needs numpy, which this Python"), last
    assert "apt-get install python3-numpy" in last and "/usr/bin/python3" in last, last


def test_a_module_built_for_another_python_says_which_to_use(tmp_path):
    import os
    import shutil
    package = os.path.dirname(wmr.__file__)
    copy = tmp_path / "wmr"
    shutil.copytree(package, copy, ignore=shutil.ignore_patterns("__pycache__"))
    # The native module as another Python's build names it.
    for name in os.listdir(copy):
        if name.startswith("_wmr."):
            os.rename(copy / name, copy / "_wmr.cpython-39-x86_64-linux-gnu.so")
    last = _import_wmr_in(tmp_path)
    assert last.startswith("ImportError: wmr's native module (_wmr.cpython-39-x86_64-linux-gnu.so)"
                           " was built for another Python"), last
    assert "-DPython3_EXECUTABLE" in last, last
