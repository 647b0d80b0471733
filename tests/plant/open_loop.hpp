#pragma once

#include <vector>

#include "core/types.hpp"
#include "model/robot_description.hpp"
#include "plant/plant.hpp"

namespace wmr::test {

/// models/diff_drive.urdf, loaded once.
const RobotDescription& shipped_robot();

/// Drives `plant` open loop with constant wheel speeds [rad/s] for `duration` [s], sampling
/// the pose every 0.05 s (the first sample before any step).
std::vector<Pose2> drive(Plant& plant, const WheelSpeeds& wheels, double duration);

/// A circle fitted to poses' positions.
struct Circle {
  Vec2 centre;
  double radius = 0.0;        // [m]
  double residual_rms = 0.0;  // [m], RMS of |p - centre| - radius
};

/// The algebraic (Kasa) least-squares circle x^2 + y^2 + D x + E y + F = 0 through the poses.
Circle fit_circle(const std::vector<Pose2>& poses);

/// A steady turn measured on a plant: its mean yaw rate [rad/s] and R's circle.
struct SteadyTurn {
  double yaw_rate = 0.0;
  Circle circle;
};

/// Drives `plant` from rest at the origin with constant wheel speeds: `settle` [s], then
/// measures over `measure` [s].
SteadyTurn steady_turn(Plant& plant, const WheelSpeeds& wheels, double settle, double measure);

}  // namespace wmr::test
