#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"
#include "model/robot_snapshot.hpp"

namespace wmr {

/// A robot that the simulation loop drives. The loop sees only this interface.
///
/// Each controller period the loop reads `pose()`, computes wheel-speed targets, calls
/// `apply()` once and `advance(dt)` once. A plant may take any number of internal steps
/// inside `advance`.
class Plant {
 public:
  virtual ~Plant() = default;

  /// Short name used in file names and logs ("kinematic", "bullet").
  virtual std::string_view name() const = 0;

  /// Puts the robot at rest at `pose` [m, m, rad] and restarts its clock.
  virtual void reset(const Pose2& pose) = 0;

  /// Sets the wheel-speed targets [rad/s] held until the next call (zero-order hold).
  virtual void apply(const WheelSpeeds& target) = 0;

  /// Advances the plant by `dt` [s].
  virtual void advance(double dt) = 0;

  /// The true pose of R, the midpoint of the wheel axle, reduced to x, y and yaw.
  virtual Pose2 pose() const = 0;

  /// The pose the controller is fed: the true pose, unless the plant estimates it (odometry).
  virtual Pose2 feedback_pose() const { return pose(); }

  /// The wheels' angles now, for encoder models (plant/sensed_plant.hpp); nothing for a plant
  /// that has no wheels to read.
  virtual std::optional<WheelAngles> wheel_angles() const { return std::nullopt; }

  /// The configuration of the robot now. Plants that know no URDF leave the joints empty.
  virtual RobotSnapshot snapshot() const = 0;

  /// What is physically wrong with the robot now (flipped, off the ground, running away), in
  /// one sentence, or nothing. The loop stops the run at the first step that has a fault.
  virtual std::optional<std::string> fault() const { return std::nullopt; }

  /// Names of the plant-specific log columns that follow the common ones (may be empty).
  virtual std::vector<std::string> extra_channel_names() const { return {}; }

  /// Writes the current values of the extra channels; `out` has one slot per name.
  virtual void extra_channels(std::span<double> out) const { (void)out; }
};

}  // namespace wmr
