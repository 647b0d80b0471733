"""The path and plant a Python controller sees (wmr.Path, wmr.PlantState), and the laws of
examples/path_laws.py built on them."""

import math

import numpy as np
import pytest
from conftest import physics_plants
from path_laws import PurePursuit, Stanley

import wmr

SHORT = {"duration": "12"}  # [s]


def circle(set=None):
    """scenarios/circle.yaml: radius 2 m about the origin at 0.15 rad/s, counter-clockwise."""
    return wmr.load("scenarios/circle.yaml", set=set)


def test_the_path_samples_what_the_run_logs_as_its_reference():
    scenario = wmr.load("scenarios/mixed.yaml")
    log = wmr.run(scenario, plants="kinematic")["kinematic"]
    path = scenario.path
    assert path.duration == 40.0 and path.period is None
    points = path.positions(log["t"])
    np.testing.assert_array_equal(points[:, 0], log["x_ref"])
    np.testing.assert_array_equal(points[:, 1], log["y_ref"])
    samples = path.samples(log["t"])
    np.testing.assert_array_equal(samples["vx"], log["vx_ref"])
    np.testing.assert_array_equal(samples["vy"], log["vy_ref"])
    at = path.at(float(log["t"][100]))
    assert (at.x, at.y, at.vx, at.vy) == (log["x_ref"][100], log["y_ref"][100],
                                          log["vx_ref"][100], log["vy_ref"][100])


def test_the_nearest_point_of_a_circle_is_its_closed_form():
    path = circle().path  # centre (0, 0), R = 2 m, w = 0.15 rad/s, phase 0
    radius, rate = 2.0, 0.15
    assert path.period == pytest.approx(2 * math.pi / rate)
    for x, y in [(2.5, 0.4), (-1.0, 1.2), (0.3, -2.9)]:
        bearing = math.atan2(y, x) % (2 * math.pi)
        near = path.nearest(x, y, t_from=0.0, t_to=path.period - 1e-9)
        assert near.t == pytest.approx(bearing / rate, abs=1e-9)
        assert (near.x, near.y) == pytest.approx(
            (radius * math.cos(bearing), radius * math.sin(bearing)), abs=1e-12)
        # Outside a counter-clockwise circle is right of the direction of travel.
        assert near.distance == pytest.approx(abs(math.hypot(x, y) - radius), abs=1e-12)
        assert near.cross_track == pytest.approx(radius - math.hypot(x, y), abs=1e-12)
        assert near.s == pytest.approx(radius * bearing, abs=1e-9)
        assert near.curvature == pytest.approx(1 / radius, abs=1e-12)
        assert math.cos(near.heading - (bearing + math.pi / 2)) == pytest.approx(1.0, abs=1e-12)


def test_the_nearest_point_of_a_line_is_the_projection():
    path = wmr.load("scenarios/line.yaml").path  # from (0.5, 0) at (0.25, 0.1) m/s
    start, velocity = np.array([0.5, 0.0]), np.array([0.25, 0.1])
    point = np.array([3.0, -0.4])
    t = float((point - start) @ velocity / (velocity @ velocity))
    near = path.nearest(*point)
    assert near.t == pytest.approx(t, abs=1e-12)
    foot = start + velocity * t
    assert (near.x, near.y) == pytest.approx(tuple(foot), abs=1e-12)
    speed = math.hypot(*velocity)
    assert near.s == pytest.approx(speed * t, abs=1e-12)
    offset = point - foot
    assert near.cross_track == pytest.approx(
        (velocity[0] * offset[1] - velocity[1] * offset[0]) / speed, abs=1e-12)
    assert near.curvature == 0.0
    # A window that ends before the foot gives its end.
    early = path.nearest(*point, t_to=t / 2)
    assert early.t == pytest.approx(t / 2, abs=1e-12)


def test_the_polyline_and_arc_length_of_the_mixed_path():
    path = wmr.load("scenarios/mixed.yaml").path  # 0.25 m/s throughout, corners take no time
    line = path.polyline(step=0.05)
    assert line["points"].shape == (801, 2)
    np.testing.assert_array_equal(line["t"], np.arange(801) * 0.05)
    np.testing.assert_allclose(line["s"], 0.25 * line["t"], atol=1e-12)
    assert path.arc_length(17.123) == pytest.approx(0.25 * 17.123, abs=1e-12)
    # Its curvature is an arc's turn rate over the speed, or none on a straight.
    segments = wmr.load("scenarios/mixed.yaml").parameters["trajectory"]["segments"]
    expected = {0.0} | {s["turn_rate"] / 0.25 for s in segments if s["type"] == "arc"}
    curvature = path.samples(line["t"])["curvature"]
    assert len(expected) > 1
    assert {min(expected, key=lambda k: abs(k - c)) for c in curvature} == expected
    for c in curvature:
        assert min(abs(k - c) for k in expected) < 1e-12


@pytest.mark.parametrize("call, message", [
    (lambda p: p.at(-1.0), "t = -1"),
    (lambda p: p.at(float("nan")), "t = nan"),
    (lambda p: p.nearest(float("inf"), 0.0), "finite"),
    (lambda p: p.nearest(0.0, 0.0, t_from=5.0, t_to=1.0), "before t_from"),
    (lambda p: p.polyline(step=0.0), "step = 0"),
    (lambda p: p.polyline(step=1e-9), "more than 10000000 samples"),
    (lambda p: p.positions(np.zeros((2, 2))), "one-dimensional"),
])
def test_bad_queries_raise_value_errors_that_say_why(call, message):
    with pytest.raises(ValueError, match=message):
        call(wmr.load("scenarios/mixed.yaml").path)


@pytest.mark.parametrize("scenario", ["scenarios/mixed.yaml", "scenarios/sinusoid.yaml"])
def test_pure_pursuit_in_python_equals_the_built_in_law(scenario):
    plants = ["kinematic", *physics_plants()[:1]]
    built_in = wmr.load(scenario, set={**SHORT, "controller.type": "pure_pursuit",
                                       "controller.pure_pursuit.lookahead": 0.4,
                                       "controller.pure_pursuit.k_speed": 0.8})
    theirs = wmr.run(built_in, plants=plants)
    ours = wmr.run(built_in, plants=plants, controller=PurePursuit(lookahead=0.4, k_speed=0.8))
    for plant in plants:
        for column in theirs[plant]:
            if column in ("guard_cos", "guard_distance"):
                continue
            np.testing.assert_allclose(ours[plant][column], theirs[plant][column], rtol=0,
                                       atol=1e-9, err_msg=f"{plant}: {column}")


def _unicycle_loop(scenario, law, steps):
    """The kinematic plant's closed loop done independently: the wheel limit, then each
    period's constant twist integrated along its arc.
    Returns the poses [m, m, rad] at every controller step."""
    r = scenario.robot["wheel_radius"]
    b = scenario.robot["track_width"]
    limit = scenario.parameters["controller"]["max_wheel_speed"]
    dt = scenario.dt
    path = scenario.path
    x, y, theta = scenario.parameters["initial_pose"]
    law.reset()
    poses = []
    for k in range(steps):
        t = k * dt
        poses.append((x, y, theta))
        twist = law.step(t, (x, y, theta), path.at(t), path=path)
        right, left = (twist.v + twist.w * b / 2) / r, (twist.v - twist.w * b / 2) / r
        fastest = max(abs(right), abs(left))
        if fastest > limit:
            right, left = right * limit / fastest, left * limit / fastest
        v, w = r * (right + left) / 2, r * (right - left) / b
        # The arc's chord, 2 (v / w) sin(w dt / 2), along the mid-step heading.
        chord = 2 * v / w * math.sin(w * dt / 2) if w != 0 else v * dt
        x += chord * math.cos(theta + w * dt / 2)
        y += chord * math.sin(theta + w * dt / 2)
        theta = math.remainder(theta + w * dt, 2 * math.pi)
    return np.array(poses)


def test_stanley_converges_as_an_independent_loop_of_the_same_law_does():
    scenario = wmr.load("scenarios/line.yaml")  # starts 0.5 m off the line
    log = wmr.run(scenario, plants="kinematic", controller=Stanley())["kinematic"]
    poses = _unicycle_loop(scenario, Stanley(), len(log["t"]))
    np.testing.assert_allclose(log["x"], poses[:, 0], rtol=0, atol=1e-9)
    np.testing.assert_allclose(log["y"], poses[:, 1], rtol=0, atol=1e-9)
    np.testing.assert_allclose(np.cos(log["theta"] - poses[:, 2]), 1.0, rtol=0, atol=1e-12)
    # And it brings the robot onto the line: 0.5 m off at the start, under 0.1 mm at the end.
    assert log["cross_track"][0] > 0.4
    assert np.max(log["cross_track"][-100:]) < 1e-4


def test_a_controller_that_takes_plant_sees_the_channels_the_log_holds():
    seen = {}

    def law(t, pose, reference, plant):
        seen.setdefault(plant.name, []).append((plant.channels, plant.wheel_angles))
        return (4.0 + math.sin(t), 4.0)

    plants = ["kinematic", *physics_plants()]
    # One run per plant: no reruns at half the step, whose calls would join `seen`.
    scenario = wmr.load("scenarios/mixed.yaml", set={**SHORT, "physics.step_refinement": "off"})
    result = wmr.run(scenario, plants=plants, controller=law)
    kinematic = result["kinematic"]
    # The ideal plant has no channels of its own; its wheels turn by the commands held.
    assert all(channels == {} for channels, _ in seen["kinematic"])
    turned = np.concatenate([[0.0], np.cumsum(kinematic["omega_r"][:-1] * 0.05)])
    np.testing.assert_allclose([angles[0] for _, angles in seen["kinematic"]], turned,
                               rtol=0, atol=1e-12)
    for plant in plants[1:]:
        log = result[plant]
        own = log.columns[log.columns.index("guard_distance") + 1:]
        assert list(seen[plant][0][0]) == own
        for name in own:
            assert np.array_equal([channels[name] for channels, _ in seen[plant]], log[name]), name


def test_a_controller_with_keywords_gets_both_and_one_without_gets_neither():
    kinds = set()

    def everything(t, pose, reference, **inputs):
        kinds.add(tuple(sorted(inputs)))
        return (1.0, 1.0)

    def plain(t, pose, reference):
        return (1.0, 1.0)

    short = wmr.load("scenarios/mixed.yaml", set={"duration": "1"})
    wmr.run(short, plants="kinematic", controller=everything)
    wmr.run(short, plants="kinematic", controller=plain)
    assert kinds == {("path", "plant")}
    with pytest.raises(KeyError, match="has no channel \"slip_r\"; it has none|it has none"):
        wmr.run(short, plants="kinematic",
                controller=lambda t, pose, reference, plant: (plant["slip_r"], 0.0))
