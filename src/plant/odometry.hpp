#pragma once

#include "core/types.hpp"

namespace wmr {

/// Dead reckoning of a differential drive from its wheel encoders, with the geometry the robot
/// believes (r, b): each update takes the wheels' forward travel since the last one [rad] and
/// moves the pose along the exact arc they describe (a straight line when they are equal). As
/// in ros2_controllers' diff_drive odometry, the arc is exact for any turn; here its chord is
/// computed without dividing by the turn (core/diff_drive.hpp), so tiny turns lose nothing.
class Odometry {
 public:
  explicit Odometry(const DiffDriveGeometry& believed) : geometry_(believed) {}

  /// Starts dead reckoning from `pose`.
  void reset(const Pose2& pose) { pose_ = pose; }

  /// Integrates the travel [rad] of the right and left wheels since the last update,
  /// forward-positive.
  void update(double right_travel, double left_travel);

  /// The pose the encoders imply.
  const Pose2& pose() const { return pose_; }

 private:
  DiffDriveGeometry geometry_;
  Pose2 pose_;
};

}  // namespace wmr
