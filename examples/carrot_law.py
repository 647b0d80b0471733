"""The paper's Follow-the-Carrot law as a wmr Python controller.

It is src/control/controllers/carrot_iol.cpp written again in Python, operation for
operation, so that `wmr.run(scenario, controller=CarrotLaw(scenario))` gives the built-in controller's logs
exactly (tests/python/test_controller.py checks it, bench/python_controller.py times it).
Copy it as the start of your own controller.
"""

import math

import wmr


def wrap_angle(angle):
    """`angle` [rad] in (-pi, pi], as core/angles.hpp wraps it."""
    if -math.pi < angle <= math.pi:
        return angle
    if math.pi < angle <= 3.0 * math.pi:
        return angle - 2.0 * math.pi
    if -3.0 * math.pi < angle <= -math.pi:
        return angle + 2.0 * math.pi
    wrapped = math.remainder(angle, 2.0 * math.pi)
    return wrapped + 2.0 * math.pi if wrapped <= -math.pi else wrapped


def away_from_zero(value, floor):
    """`value` moved away from zero to at least `floor` in magnitude, keeping its sign."""
    if abs(value) >= floor:
        return value
    return -floor if math.copysign(1.0, value) < 0 else floor


class CarrotLaw:
    """K = diag(k_l, k_theta) on the errors towards the carrot (the paper's eqs. 5-9, in the
    exact or the printed form), with the scenario's gains and what its controller believes of
    r and b. `twist=True` returns the body twist (wmr.Twist), as the built-in controller
    computes it; `twist=False` returns the wheel speeds (omega_r, omega_l)."""

    def __init__(self, scenario, twist=True):
        gains = scenario.parameters["controller"]
        self.rho = gains["rho"]  # [m]
        self.k_l = gains["k_l"]  # [1/s]
        self.k_theta = gains["k_theta"]  # [1/s]
        self.exact = gains["derivative_form"] == "exact"
        self.guard_min_cos = gains["guard_min_cos"]
        self.guard_min_distance = gains["guard_min_distance"]  # [m]
        robot = scenario.robot
        self.wheel_radius = robot["controller_wheel_radius"]  # [m]
        self.track_width = robot["controller_track_width"]  # [m]
        self.twist = twist
        self.steps = 0

    def reset(self):
        self.steps = 0

    def step(self, t, pose, reference):
        self.steps += 1
        x, y, theta = pose
        e_x = reference.x - x
        e_y = reference.y - y
        distance = math.sqrt(e_x * e_x + e_y * e_y)
        e_l = distance - self.rho
        e_theta = wrap_angle(math.atan2(e_y, e_x) - theta)
        divisor = away_from_zero(distance if self.exact else e_l, self.guard_min_distance)
        distance = away_from_zero(distance, self.guard_min_distance)
        cos_heading = away_from_zero(math.cos(e_theta), self.guard_min_cos)
        along = e_x * reference.vx + e_y * reference.vy
        across = e_x * reference.vy - e_y * reference.vx
        v = (along - self.k_l * e_l * divisor) / (distance * cos_heading)
        w = (across + v * distance * math.sin(e_theta)) / (divisor * divisor) - \
            self.k_theta * e_theta
        if self.twist:
            return wmr.Twist(v, w)
        half_track = self.track_width / 2.0
        return ((v + w * half_track) / self.wheel_radius, (v - w * half_track) / self.wheel_radius)
