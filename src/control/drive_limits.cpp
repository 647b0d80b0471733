#include "control/drive_limits.hpp"

#include <algorithm>
#include <cmath>

namespace wmr {

namespace {

double clamp_magnitude(double value, double limit) { return std::clamp(value, -limit, limit); }

}  // namespace

double AxisLimiter::limit(double desired, double dt) {
  double target = desired;
  if (limits_.max_velocity) target = clamp_magnitude(target, *limits_.max_velocity);
  const double command = target * previous_ < 0.0 ? reverse(target, dt) : follow(target, dt);
  before_previous_ = previous_;
  previous_ = command;
  return command;
}

double AxisLimiter::reverse(double target, double dt) const {
  // Braking to zero first, under the deceleration limit; then, for what is left of the period,
  // speeding up the other way under the acceleration limit. (A margin of rounding, so that
  // braking steps that sum to the speed reach zero, not 1e-17.)
  constexpr double kRounding = 1.0 + 1e-9;
  const double braking_time =
      limits_.max_deceleration ? std::abs(previous_) / *limits_.max_deceleration : 0.0;  // [s]
  if (braking_time > dt * kRounding) {
    return previous_ - std::copysign(*limits_.max_deceleration * dt, previous_);
  }
  // With a jerk limit the other side starts from rest, with the next period.
  if (limits_.max_jerk) return 0.0;
  const double left = std::max(dt - braking_time, 0.0);  // [s] of the period after the stop
  if (!limits_.max_acceleration || std::abs(target) <= *limits_.max_acceleration * left) {
    return target;
  }
  return std::copysign(*limits_.max_acceleration * left, target);
}

double AxisLimiter::follow(double target, double dt) const {
  double acceleration = (target - previous_) / dt;
  // The speed grows when the command moves away from zero (from rest, any move does).
  const bool speeding_up = previous_ > 0.0   ? acceleration > 0.0
                           : previous_ < 0.0 ? acceleration < 0.0
                                             : acceleration != 0.0;
  if (!speeding_up) {
    if (limits_.max_deceleration) {
      acceleration = clamp_magnitude(acceleration, *limits_.max_deceleration);
    }
    return previous_ + acceleration * dt;
  }
  const double direction = acceleration > 0.0 ? 1.0 : -1.0;
  if (limits_.max_jerk) {
    // The acceleration may grow by max_jerk dt a step, from the last step's acceleration in
    // this direction (or from none, after braking). No factor 2: the jerk is the change of
    // the acceleration over one period.
    // Only a last step that already moved away from zero this way counts: the step that
    // braked to zero before a reversal points the same way, but it was braking.
    const bool moving_this_way = direction * previous_ > 0.0 && direction * before_previous_ >= 0.0;
    const double last = moving_this_way ? direction * (previous_ - before_previous_) / dt : 0.0;
    const double allowed = std::max(last, 0.0) + *limits_.max_jerk * dt;
    acceleration = direction * std::min(direction * acceleration, allowed);
  }
  if (limits_.max_acceleration) {
    acceleration = clamp_magnitude(acceleration, *limits_.max_acceleration);
  }
  return previous_ + acceleration * dt;
}

}  // namespace wmr
