"""Controllers written in Python: the same loop, limits, logs and metrics as the built-in ones."""

import os
import signal
import threading
import time

import numpy as np
import pytest
from carrot_law import CarrotLaw
from conftest import physics_plants

import wmr


@pytest.fixture(scope="module")
def mixed():
    return wmr.load("scenarios/mixed.yaml")


def plants_to_check():
    return ["kinematic", *physics_plants()[:1]]


def test_the_carrot_law_in_python_gives_the_built_in_logs(mixed):
    plants = plants_to_check()
    # 4 rad/s: above the 2.5 rad/s of cruising, below what the corners ask for.
    limited = mixed.with_set({"controller.max_wheel_speed": 4.0})
    built_in = wmr.run(limited, plants=plants)
    law = CarrotLaw(limited)
    own = wmr.run(limited, plants=plants, controller=law)
    for plant in plants:
        # The guard columns are a built-in controller's own report; a Python controller does
        # not report them. On this path the guards never act, so they are 0 in both.
        assert not built_in[plant]["guard_cos"].any()
        for column in built_in[plant].columns:
            assert np.array_equal(own[plant][column], built_in[plant][column]), (plant, column)
        # The wheel limit acted, the same way.
        assert built_in[plant]["limited"].any()
    assert own.summary["plants"] == built_in.summary["plants"]
    assert law.steps == len(own[plants[-1]]["t"])


def test_wheel_speeds_go_through_the_same_wheel_limit(mixed):
    built_in = wmr.run(mixed, plants="kinematic")["kinematic"]
    own = wmr.run(mixed, plants="kinematic", controller=CarrotLaw(mixed, twist=False))["kinematic"]
    # Wheel speeds computed in Python as twist_to_wheels does: the same bits, so the same run.
    for column in built_in.columns:
        if column in ("v", "w"):
            # The twist is then derived from the wheels, not the other way: a rounding apart.
            np.testing.assert_allclose(own[column], built_in[column], rtol=1e-14, atol=1e-15)
        else:
            assert np.array_equal(own[column], built_in[column]), column


def test_a_function_is_called_once_per_period_on_every_plant(mixed):
    calls = []

    def stand_still(t, pose, reference):
        calls.append((t, pose, reference.x))
        return (0.0, 0.0)

    # physics.step_refinement would run a physics plant again at half its step, calling the
    # function again: once per period is per run (the next test counts the runs).
    scenario = mixed.with_set({"duration": 1.0, "physics.step_refinement": "off"})
    result = wmr.run(scenario, plants=plants_to_check(), controller=stand_still)
    rows = int(1.0 / 0.05) + 1
    assert len(calls) == rows * len(plants_to_check())
    assert [t for t, _, _ in calls[:rows]] == list(result["kinematic"]["t"])
    # The robot stands: every pose it measured is the initial one.
    assert all(pose == (-0.3, -0.2, 0.0) for _, pose, _ in calls[:rows])
    np.testing.assert_array_equal(result["kinematic"]["omega_r"], 0.0)


def test_a_class_is_reset_before_each_plant(mixed):
    class Counting:
        def __init__(self):
            self.resets = 0
            self.steps = 0

        def reset(self):
            self.resets += 1

        def step(self, t, pose, reference):
            self.steps += 1
            return wmr.Twist(0.1, 0.0)

    counting = Counting()
    result = wmr.run(mixed.with_set({"duration": 1.0}), plants=plants_to_check(),
                     controller=counting)
    # Each physics plant runs once more for each check of its default step (at half the step),
    # and each of those runs starts from a reset.
    runs = {p: 1 + len(result.summary["plants"][p].get("step_refinement", {}).get("checks", []))
            for p in result}
    assert runs["kinematic"] == 1
    assert all(runs[p] >= 2 for p in physics_plants()[:1])
    assert counting.resets == sum(runs.values())
    assert counting.steps == sum(len(result[p]["t"]) * runs[p] for p in result)
    # A twist of 0.1 m/s on the ideal robot: 0.1 m/s / r = 1 rad/s on each wheel.
    np.testing.assert_allclose(result["kinematic"]["omega_l"], 1.0, rtol=1e-15)


def test_an_exception_in_the_controller_stops_the_run_and_propagates(mixed):
    class Broken(Exception):
        pass

    def breaks_at_one_second(t, pose, reference):
        if t >= 1.0:
            raise Broken("at t = 1")
        return (1.0, 1.0)

    with pytest.raises(Broken, match="at t = 1"):
        wmr.run(mixed, plants="kinematic", controller=breaks_at_one_second)
    with pytest.raises(TypeError, match="omega_r, omega_l"):
        wmr.run(mixed, plants="kinematic", controller=lambda t, pose, ref: 3.0)
    with pytest.raises(TypeError, match="controller"):
        wmr.run(mixed, plants="kinematic", controller=42)


@pytest.mark.parametrize("returned, named", [
    (("a", "b"), "omega_r is a str"),
    ((1.0, None), "omega_l is a NoneType"),
    ("ab", "omega_r is a str"),
])
def test_wheel_speeds_that_are_not_numbers_are_a_type_error(mixed, returned, named):
    # Once a RuntimeError ("Unable to cast Python instance..."), not the documented TypeError.
    with pytest.raises(TypeError, match=named):
        wmr.run(mixed, plants="kinematic", controller=lambda t, pose, ref: returned)


def test_numpy_numbers_are_wheel_speeds(mixed):
    result = wmr.run(mixed, plants="kinematic",
                     controller=lambda t, pose, ref: (np.float32(1.0), np.int64(1)))
    np.testing.assert_array_equal(result["kinematic"]["omega_r"], 1.0)


def test_a_non_finite_command_fails_the_run_as_for_a_built_in_controller(mixed):
    result = wmr.run(mixed, plants="kinematic", controller=lambda t, pose, ref: (float("nan"), 0))
    assert result.failed
    assert "non-finite command" in result["kinematic"].failure
    assert result.summary["status"] == "failed"


def interrupt_soon(after_s):
    """Sends this process SIGINT after `after_s` from another thread, as Ctrl-C would."""
    timer = threading.Timer(after_s, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


# A run that takes seconds on any machine: a million steps of 1 ms, and their metrics.
LONG = {"duration": 1000, "controller.dt": 0.001}


def test_ctrl_c_stops_a_native_run(mixed):
    scenario = mixed.with_set(LONG)
    timer = interrupt_soon(0.3)
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        wmr.run(scenario, plants="kinematic")
    elapsed = time.monotonic() - start
    timer.join()
    # The stop is checked at every step; the watcher looks every 20 ms.
    assert elapsed < 0.3 + 1.0


def test_ctrl_c_stops_a_python_controllers_run(mixed):
    scenario = mixed.with_set(LONG)
    timer = interrupt_soon(0.3)
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        wmr.run(scenario, plants="kinematic", controller=lambda t, pose, ref: (0.0, 0.0))
    timer.join()
    assert time.monotonic() - start < 0.3 + 1.0
