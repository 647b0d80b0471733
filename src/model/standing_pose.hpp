#pragma once

#include <Eigen/Geometry>

#include "core/types.hpp"
#include "model/robot_description.hpp"

namespace wmr {

/// Height [m] of the lowest point of a collision shape placed by `pose` in the root frame.
double lowest_point(const ShapeDescription& shape, const Eigen::Isometry3d& pose);

/// Where the root link goes for R to stand at `pose` [m, m, rad] with the lowest collision
/// point of the robot at rest on the ground (z = 0), so that nothing drops when a physics
/// engine starts. Every physics plant places its robot so.
Eigen::Isometry3d standing_pose(const RobotDescription& robot, const Pose2& pose);

}  // namespace wmr
