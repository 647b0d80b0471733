#pragma once

#include "model/robot_description.hpp"

namespace wmr {

/// Merges every link that hangs from a fixed joint into its parent, as Gazebo and MuJoCo's URDF
/// import do: its mass and inertia join the parent's (about their common centre of mass), its
/// shapes and child joints move into the parent's frame, and `robot.merged` records it. A
/// frame link (no <inertial>, as base_footprint and imu_link) brings nothing but its place, so
/// a massless root with a fixed chassis below it becomes that chassis, in the root's frame.
/// A robot without fixed joints is returned unchanged, bit for bit.
void merge_fixed_links(RobotDescription& robot);

}  // namespace wmr
