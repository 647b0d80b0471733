#pragma once

#include "core/types.hpp"

namespace wmr {

/// Paper eq. (2): wheel speeds to the unicycle twist.
inline Twist wheels_to_twist(const DiffDriveGeometry& geometry, const WheelSpeeds& wheels) {
  const double r = geometry.wheel_radius;
  return {r * (wheels.right + wheels.left) / 2.0,
          r * (wheels.right - wheels.left) / geometry.track_width};
}

/// Inverse of eq. (2).
inline WheelSpeeds twist_to_wheels(const DiffDriveGeometry& geometry, const Twist& twist) {
  const double half_track = geometry.track_width / 2.0;
  return {(twist.linear + twist.angular * half_track) / geometry.wheel_radius,
          (twist.linear - twist.angular * half_track) / geometry.wheel_radius};
}

/// Integrates the unicycle of eq. (3) exactly over `dt` [s] with the twist held constant:
/// a circular arc, which becomes a straight line when |w dt| is tiny.
Pose2 integrate_unicycle(const Pose2& start, const Twist& twist, double dt);

}  // namespace wmr
