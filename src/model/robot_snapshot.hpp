#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace wmr {

/// The full configuration of a robot at one instant, for drawing it: where its root link
/// (the chassis) is, and the angle of every joint of its RobotDescription.
struct RobotSnapshot {
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();  // root link frame in the world
  std::vector<double> joints;  // [rad], one per RobotDescription joint (fixed ones 0)
};

}  // namespace wmr
