#include "control/drive_limits.hpp"

#include <algorithm>
#include <cmath>

#include "core/diff_drive.hpp"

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

namespace {

class LimitedController final : public Controller {
 public:
  LimitedController(std::unique_ptr<Controller> inner, const DriveLimits& limits,
                    const DiffDriveGeometry& geometry, const std::optional<double>& max_wheel_speed,
                    double dt)
      : inner_(std::move(inner)),
        linear_(limits.linear),
        angular_(limits.angular),
        geometry_(geometry),
        max_wheel_speed_(max_wheel_speed),
        dt_(dt) {}

  void reset() override {
    inner_->reset();
    linear_.reset();
    angular_.reset();
  }

  ControlCommand step(double t, const Pose2& pose, const ReferenceSample& reference) override {
    ControlCommand command = inner_->step(t, pose, reference);
    const Twist asked = command.twist;
    const Twist allowed{linear_.limit(asked.linear, dt_), angular_.limit(asked.angular, dt_)};
    // Relative to the twist's size, so that rounding in the conversions does not count.
    const double tolerance = 1e-12 * (1.0 + std::abs(asked.linear) + std::abs(asked.angular));
    command.drive_limited = std::abs(allowed.linear - asked.linear) > tolerance ||
                            std::abs(allowed.angular - asked.angular) > tolerance;
    if (command.drive_limited) {
      const double scale = command.limit_scale;
      command_wheels(geometry_, allowed, max_wheel_speed_, command);
      command.limit_scale *= scale;
    }
    return command;
  }

 private:
  std::unique_ptr<Controller> inner_;
  AxisLimiter linear_, angular_;
  DiffDriveGeometry geometry_;
  std::optional<double> max_wheel_speed_;
  double dt_;  // [s], the controller period
};

}  // namespace

std::unique_ptr<Controller> with_drive_limits(std::unique_ptr<Controller> inner,
                                              const DriveLimits& limits,
                                              const DiffDriveGeometry& geometry,
                                              const std::optional<double>& max_wheel_speed,
                                              double dt) {
  if (!limits.any()) return inner;
  return std::make_unique<LimitedController>(std::move(inner), limits, geometry, max_wheel_speed,
                                             dt);
}

}  // namespace wmr
