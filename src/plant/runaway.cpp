#include "plant/runaway.hpp"

#include <algorithm>
#include <cmath>

#include "core/format.hpp"

namespace wmr {

RunawayLimits runaway_limits(const RobotDescription& robot, const PhysicsParams& physics) {
  constexpr double kRunawayFactor = 3.0;
  constexpr double kUnlimitedSpeed = 20.0;  // [m/s]
  constexpr double kUnlimitedSpin = 100.0;  // [rad/s]
  const DriveDescription& drive = robot.drive;
  const double top_wheel = std::min(robot.joints[drive.left_joint].max_velocity,
                                    robot.joints[drive.right_joint].max_velocity);  // [rad/s]
  const double rim = drive.wheel_radius * top_wheel;                                // [m/s]
  RunawayLimits limits;
  limits.speed =
      physics.max_speed.value_or(top_wheel > 0.0 ? kRunawayFactor * rim : kUnlimitedSpeed);
  limits.spin = physics.max_spin.value_or(
      top_wheel > 0.0 ? kRunawayFactor * 2.0 * rim / drive.track_width : kUnlimitedSpin);
  return limits;
}

std::optional<std::string> runaway_fault(const RunawayLimits& limits, double speed, double spin,
                                         double t) {
  const std::string when = "; first seen at t = " + format_decimal(t, 3) + " s)";
  if (!(speed <= limits.speed)) {
    return "the robot ran away: the chassis moves at " + format_decimal(speed, 2) + " m/s (limit " +
           format_number(limits.speed) + " m/s" + when;
  }
  if (!(spin <= limits.spin)) {
    return "the robot ran away: the chassis turns at " + format_decimal(spin, 2) +
           " rad/s (limit " + format_number(limits.spin) + " rad/s" + when;
  }
  return std::nullopt;
}

}  // namespace wmr
