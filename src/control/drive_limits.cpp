#include "control/drive_limits.hpp"

#include <algorithm>

namespace wmr {

namespace {

// ROS's defaults for the limits not given (control_toolbox's RateLimiter::set_params): each
// min_* (here, the reverse magnitude) is its max_*; braking forwards defaults to speeding up
// backwards, and braking backwards to speeding up forwards. The second is what the code does;
// ROS's parameter description promises max_deceleration instead (ros2_controllers issue
// 2029). Without its max_* a family of limits is off, whatever else is given.
AxisLimits with_ros_defaults(AxisLimits limits) {
  if (limits.max_velocity) {
    limits.min_velocity = limits.min_velocity.value_or(*limits.max_velocity);
  }
  if (limits.max_acceleration) {
    limits.max_acceleration_reverse =
        limits.max_acceleration_reverse.value_or(*limits.max_acceleration);
    limits.max_deceleration = limits.max_deceleration.value_or(*limits.max_acceleration_reverse);
    limits.max_deceleration_reverse =
        limits.max_deceleration_reverse.value_or(*limits.max_acceleration);
  }
  if (limits.max_jerk) limits.min_jerk = limits.min_jerk.value_or(*limits.max_jerk);
  return limits;
}

}  // namespace

AxisLimiter::AxisLimiter(const AxisLimits& limits) : limits_(with_ros_defaults(limits)) {}

double AxisLimiter::limit(double desired, double dt) {
  double command = desired;
  if (limits_.max_jerk) command = limit_jerk(command, dt);
  if (limits_.max_acceleration) command = limit_acceleration(command, dt);
  if (limits_.max_velocity) command = limit_velocity(command);
  before_previous_ = previous_;
  previous_ = command;
  return command;
}

double AxisLimiter::limit_jerk(double command, double dt) const {
  const double step = command - previous_;                // [m/s] this period's change, as asked
  const double last_step = previous_ - before_previous_;  // [m/s] the last period's change
  const double step_change = step - last_step;            // [m/s] jerk * dt^2
  // Only while the acceleration moves away from zero or changes sign: ROS leaves its fall
  // toward zero free (control_toolbox issue 240: a jerk-limited fall made closed loops
  // oscillate), so a ramp may end, or braking stop, within one period.
  if (step_change * step <= 0.0) return command;
  const double most_rise = *limits_.max_jerk * dt * dt;  // [m/s]
  const double most_fall = *limits_.min_jerk * dt * dt;  // [m/s]
  // No factor 2: the jerk is the change of the acceleration over one period. (The Humble-era
  // SpeedLimiter had 2 dt^2 here.)
  return previous_ + last_step + std::clamp(step_change, -most_fall, most_rise);
}

double AxisLimiter::limit_acceleration(double command, double dt) const {
  // The sign of the previous command alone picks the pair of bounds, so that a step may pass
  // through zero at the rate of the side it starts from; from rest, speeding up either way.
  double lowest = 0.0, highest = 0.0;  // [m/s] the change allowed this period
  if (previous_ > 0.0) {
    lowest = -*limits_.max_deceleration * dt;
    highest = *limits_.max_acceleration * dt;
  } else if (previous_ < 0.0) {
    lowest = -*limits_.max_acceleration_reverse * dt;
    highest = *limits_.max_deceleration_reverse * dt;
  } else {
    lowest = -*limits_.max_acceleration_reverse * dt;
    highest = *limits_.max_acceleration * dt;
  }
  return previous_ + std::clamp(command - previous_, lowest, highest);
}

double AxisLimiter::limit_velocity(double command) const {
  // 0 - x, not -x: a min_velocity of 0 gives the bound +0, not -0, which a log would print.
  return std::clamp(command, 0.0 - *limits_.min_velocity, *limits_.max_velocity);
}

}  // namespace wmr
