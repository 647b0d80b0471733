#pragma once

#include "model/robot_description.hpp"

namespace wmr {

/// Merges the frames of a robot, as URDF consumers read them (a frame is not a body): a link
/// fixed to its parent where one of the two is massless (no <inertial>, as base_footprint and
/// imu_link) joins its parent. Its mass and inertia (if any) move into the parent's frame, its
/// shapes and child joints too, and `robot.merged` records it; so a massless root with a fixed
/// chassis below it becomes that chassis, in the root's frame. Two bodies with mass that are
/// welded together stay two links (the engines weld them), so that each keeps its own contact
/// friction: a fixed caster is not the chassis. A robot with nothing to merge is returned
/// unchanged, bit for bit.
void merge_fixed_links(RobotDescription& robot);

}  // namespace wmr
