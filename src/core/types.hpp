#pragma once

#include <Eigen/Core>

namespace wmr {

using Vec2 = Eigen::Vector2d;

/// Planar pose of the robot's reference point R (the midpoint of the wheel axle).
struct Pose2 {
  double x = 0.0;      // [m]
  double y = 0.0;      // [m]
  double theta = 0.0;  // [rad], heading of the robot's x axis

  Vec2 position() const { return {x, y}; }
};

/// Angular speeds of the two driven wheels; positive drives the robot forward.
struct WheelSpeeds {
  double right = 0.0;  // [rad/s]
  double left = 0.0;   // [rad/s]
};

/// The angles the two driven wheels have turned through [rad], forward-positive, as encoders
/// on their axles would count them (from any fixed origin: only differences are used).
struct WheelAngles {
  double right = 0.0;
  double left = 0.0;
};

/// Body twist of a unicycle.
struct Twist {
  double linear = 0.0;   // v [m/s], along the robot's x axis
  double angular = 0.0;  // w [rad/s], counter-clockwise
};

/// The two numbers of a differential drive that the kinematics needs.
struct DiffDriveGeometry {
  double wheel_radius = 0.1;  // r [m]
  double track_width = 0.3;   // b [m], distance between the wheel contact points
};

}  // namespace wmr
