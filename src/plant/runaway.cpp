#include "plant/runaway.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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

namespace {

std::string first_seen(double t) { return "; first seen at t = " + format_decimal(t, 3) + " s)"; }

}  // namespace

std::optional<std::string> runaway_fault(const RunawayLimits& limits, double speed, double spin,
                                         double t) {
  if (!(speed <= limits.speed)) {
    return "the robot ran away: the chassis moves at " + format_past(speed, limits.speed, 2) +
           " m/s (limit " + format_number(limits.speed) + " m/s" + first_seen(t);
  }
  if (!(spin <= limits.spin)) {
    return "the robot ran away: the chassis turns at " + format_past(spin, limits.spin, 2) +
           " rad/s (limit " + format_number(limits.spin) + " rad/s" + first_seen(t);
  }
  return std::nullopt;
}

std::optional<std::string> posture_fault(double tilt, double rise, const PhysicsParams& physics,
                                         double t) {
  if (!(tilt <= physics.max_tilt)) {
    const double degrees = 180.0 / std::numbers::pi;
    return "the robot flipped: the chassis is tilted " +
           format_past(tilt * degrees, physics.max_tilt * degrees, 0) + " deg (limit " +
           format_number(physics.max_tilt * degrees) + " deg" + first_seen(t);
  }
  if (!(std::abs(rise) <= physics.max_height_change)) {
    return std::string(rise > 0.0 ? "the robot left the ground"
                                  : "the robot sank into the ground") +
           ": R is " + format_past(std::abs(rise), physics.max_height_change, 3) + " m " +
           (rise > 0.0 ? "above" : "below") + " its resting height (limit " +
           format_number(physics.max_height_change) + " m" + first_seen(t);
  }
  return std::nullopt;
}

}  // namespace wmr
