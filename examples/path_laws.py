"""Two path-following laws written in Python with wmr's path API: pure pursuit and Stanley.

Both take the keyword `path` (a wmr.Path), so wmr.run hands them the run's whole reference:

    import wmr
    from path_laws import PurePursuit, Stanley
    scenario = wmr.load("scenarios/mixed.yaml")
    r = wmr.run(scenario, plants="both", controller=Stanley())

`PurePursuit` is the built-in `pure_pursuit` (src/control/controllers/pure_pursuit.cpp) step for
step: the same search of the path in 0.01 s steps, the same goal and the same speed law, so
that its logs equal the built-in controller's (a test holds them within 1e-9 on two paths).
`Stanley` is Hoffmann et al.'s law (2007) for a robot that turns in place: it steers the
heading towards the path's tangent plus the angle atan(k e / v) that brings a cross-track
error e back, and feeds the path's curvature forward.
"""

import math

import numpy

import wmr

# The built-in pure pursuit's constants (pure_pursuit.cpp).
PATH_STEP = 0.01  # [s], the step in path time of every search
NEAREST_WINDOW = 2.0  # [s] past the schedule that the nearest point is searched
LOOKAHEAD_HORIZON = 20.0  # [s] of path searched for the goal
STANDING_SPEED = 1e-9  # [m/s]: a slower reference has no direction (kStandingSpeed)


def _norm(x, y):
    # sqrt of the sum of squares, as Eigen's norm() is: math.hypot rounds differently.
    return math.sqrt(x * x + y * y)


def _speed_for_schedule(reference, x, y, theta, k_speed):
    """The schedule's speed plus k_speed times the along-track lag of (x, y) behind the
    reference, never negative: both laws keep to the trajectory's timing this way."""
    speed = _norm(reference.vx, reference.vy)
    if speed > STANDING_SPEED:
        along_x, along_y = reference.vx / speed, reference.vy / speed
    else:
        along_x, along_y = math.cos(theta), math.sin(theta)
    lag = (reference.x - x) * along_x + (reference.y - y) * along_y
    return max(0.0, speed + k_speed * lag)


class PurePursuit:
    """Coulter's pure pursuit: drive the circle through the path point `lookahead` [m] ahead.
    `k_speed` [1/s] is the speed added per metre of lag behind the schedule."""

    def __init__(self, lookahead=0.3, k_speed=1.0):
        self.lookahead = lookahead
        self.k_speed = k_speed
        self.nearest_time = 0.0  # [s], never decreasing

    def reset(self):
        self.nearest_time = 0.0

    def _steps(self, start, end, first=0):
        """Path times start + i PATH_STEP for i = first, first + 1, ... while <= end."""
        count = int((end - start) / PATH_STEP) + 2
        times = start + numpy.arange(first, count) * PATH_STEP
        return times[times <= end]

    def step(self, t, pose, reference, path):
        x, y, theta = pose

        # The nearest path point, searched forward only (the first of equal ones).
        times = self._steps(self.nearest_time, max(self.nearest_time, t) + NEAREST_WINDOW)
        points = path.positions(times)
        dx, dy = points[:, 0] - x, points[:, 1] - y
        squared = dx * dx + dy * dy
        best = int(numpy.argmin(squared))
        nearest = float(times[best])
        self.nearest_time = nearest

        # The goal: the first point past the nearest that lies a lookahead away, interpolated
        # between path steps; the farthest one when none does; the nearest when off by more.
        previous = points[best]
        previous_distance = math.sqrt(float(squared[best]))
        goal = previous
        if previous_distance < self.lookahead:
            ahead_times = self._steps(nearest, nearest + LOOKAHEAD_HORIZON, first=1)
            ahead = path.positions(ahead_times)
            ax, ay = ahead[:, 0] - x, ahead[:, 1] - y
            distances = numpy.sqrt(ax * ax + ay * ay)
            reached = numpy.flatnonzero(distances >= self.lookahead)
            if reached.size:
                j = int(reached[0])
                if j > 0:
                    previous, previous_distance = ahead[j - 1], float(distances[j - 1])
                fraction = (self.lookahead - previous_distance) / \
                    (float(distances[j]) - previous_distance)
                goal = previous + fraction * (ahead[j] - previous)
            elif distances.size and distances.max() > previous_distance:
                goal = ahead[int(numpy.argmax(distances))]

        v = _speed_for_schedule(reference, x, y, theta, self.k_speed)
        return wmr.Twist(v, _pursuit_curvature(x, y, theta, float(goal[0]), float(goal[1])) * v)


def _pursuit_curvature(x, y, theta, goal_x, goal_y):
    """2 sin(alpha) / L towards the goal, alpha its bearing from the robot's heading."""
    offset_x, offset_y = goal_x - x, goal_y - y
    distance = _norm(offset_x, offset_y)
    if distance == 0.0:
        return 0.0
    lateral = -math.sin(theta) * offset_x + math.cos(theta) * offset_y
    return 2.0 * (lateral / distance) / distance


def _wrap(angle):
    """The angle in (-pi, pi]."""
    wrapped = math.remainder(angle, 2.0 * math.pi)
    return math.pi if wrapped == -math.pi else wrapped


class Stanley:
    """Stanley's law for a differential drive. The turn rate is

        w = kappa v + k_heading (psi + atan2(-k_cross e, v_soft + v))

    with psi the path's heading less the robot's at the nearest path point, e the signed
    cross-track error there (positive left of the path), kappa the path's curvature and v the
    schedule's speed (as for pure pursuit). `window` [s] bounds the nearest-point search past
    the schedule, so that a path that comes back near itself does not capture it."""

    def __init__(self, k_cross=2.0, k_heading=2.0, k_speed=1.0, soft_speed=0.05, window=2.0):
        self.k_cross = k_cross  # [1/s]
        self.k_heading = k_heading  # [1/s]
        self.k_speed = k_speed  # [1/s]
        self.soft_speed = soft_speed  # [m/s], keeps atan's argument finite at a stop
        self.window = window  # [s]
        self.nearest_time = 0.0

    def reset(self):
        self.nearest_time = 0.0

    def step(self, t, pose, reference, path):
        x, y, theta = pose
        near = path.nearest(x, y, t_from=self.nearest_time,
                            t_to=max(self.nearest_time, t) + self.window)
        self.nearest_time = near.t
        v = _speed_for_schedule(reference, x, y, theta, self.k_speed)
        if math.isnan(near.heading):  # the path stands still here: hold the heading
            return wmr.Twist(v, 0.0)
        heading_error = _wrap(near.heading - theta)
        steer = heading_error + math.atan2(-self.k_cross * near.cross_track, self.soft_speed + v)
        return wmr.Twist(v, near.curvature * v + self.k_heading * steer)
