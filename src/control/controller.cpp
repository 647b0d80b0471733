#include "control/controller.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "core/diff_drive.hpp"

namespace wmr {

CarrotErrors carrot_errors(const Pose2& pose, const Vec2& carrot, double rho) {
  CarrotErrors e;
  e.e_x = carrot.x() - pose.x;
  e.e_y = carrot.y() - pose.y;
  // sqrt, not hypot: the squares cannot overflow for any finite scenario, and it is faster.
  e.distance = std::sqrt(e.e_x * e.e_x + e.e_y * e.e_y);
  e.e_l = e.distance - rho;
  e.e_theta = wrap_angle(std::atan2(e.e_y, e.e_x) - pose.theta);
  return e;
}

double limit_wheel_speeds(WheelSpeeds& wheels, double max_speed) {
  const double fastest = std::max(std::abs(wheels.right), std::abs(wheels.left));
  if (fastest <= max_speed) return 1.0;
  const double scale = max_speed / fastest;
  wheels.right *= scale;
  wheels.left *= scale;
  return scale;
}

void command_wheels(const DiffDriveGeometry& geometry, const Twist& twist,
                    const std::optional<double>& max_wheel_speed, ControlCommand& command) {
  command.twist = twist;
  command.wheels = twist_to_wheels(geometry, twist);
  command.limit_scale = 1.0;
  if (max_wheel_speed) {
    command.limit_scale = limit_wheel_speeds(command.wheels, *max_wheel_speed);
    if (command.limited()) command.twist = wheels_to_twist(geometry, command.wheels);
  }
}

ControlCommand command_for_twist(const Twist& twist, const SharedControl& shared,
                                 const DiffDriveGeometry& geometry, const Pose2& pose,
                                 const ReferenceSample& reference) {
  ControlCommand command;
  command.errors = carrot_errors(pose, reference.position, shared.rho);
  command_wheels(geometry, twist, shared.max_wheel_speed, command);
  return command;
}

}  // namespace wmr
