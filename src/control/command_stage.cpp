#include "control/command_stage.hpp"

#include <algorithm>
#include <cmath>

#include "core/diff_drive.hpp"

namespace wmr {

double limit_wheel_speeds(WheelSpeeds& wheels, double max_speed) {
  const double fastest = std::max(std::abs(wheels.right), std::abs(wheels.left));
  if (fastest <= max_speed) return 1.0;
  const double scale = max_speed / fastest;
  wheels.right *= scale;
  wheels.left *= scale;
  return scale;
}

CommandStage::CommandStage(const CommandSettings& settings, double dt)
    : settings_(settings),
      linear_(settings.limits.linear),
      angular_(settings.limits.angular),
      dt_(dt) {}

void CommandStage::limit_wheels(ControlCommand& command) const {
  command.limit_scale = settings_.max_wheel_speed
                            ? limit_wheel_speeds(command.wheels, *settings_.max_wheel_speed)
                            : 1.0;
}

void CommandStage::drive_twist(const Twist& twist, ControlCommand& command) const {
  command.twist = twist;
  command.wheels = twist_to_wheels(settings_.geometry, twist);
  limit_wheels(command);
  if (command.limited()) command.twist = wheels_to_twist(settings_.geometry, command.wheels);
}

ControlCommand CommandStage::command(const ControlDecision& decision, const Pose2& pose,
                                     const ReferenceSample& reference) {
  ControlCommand command;
  command.errors = carrot_errors(pose, reference.position, settings_.rho);
  command.guard_cos = decision.guard_cos;
  command.guard_distance = decision.guard_distance;
  if (const auto* wheels = std::get_if<WheelSpeeds>(&decision.request)) {
    command.wheels = *wheels;
    limit_wheels(command);
    command.twist = wheels_to_twist(settings_.geometry, command.wheels);
  } else {
    drive_twist(std::get<Twist>(decision.request), command);
  }
  if (!settings_.limits.any()) return command;

  // The drive limits act on the twist the wheel limit let through, as a velocity smoother
  // behind the controller's own clamp does.
  const Twist asked = command.twist;
  const Twist allowed{linear_.limit(asked.linear, dt_), angular_.limit(asked.angular, dt_)};
  // Relative to the twist's size, so that rounding in the conversions does not count.
  const double tolerance = 1e-12 * (1.0 + std::abs(asked.linear) + std::abs(asked.angular));
  command.drive_limited = std::abs(allowed.linear - asked.linear) > tolerance ||
                          std::abs(allowed.angular - asked.angular) > tolerance;
  if (command.drive_limited) {
    const double scale = command.limit_scale;
    drive_twist(allowed, command);
    command.limit_scale *= scale;
  }
  return command;
}

}  // namespace wmr
