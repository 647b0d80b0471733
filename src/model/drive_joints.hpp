#pragma once

#include "model/robot_description.hpp"

namespace wmr {

/// Finds the two driven wheels of a robot whose fixed links are merged (merge_fixed_links)
/// and fills robot.drive. Named joints are taken as named; where neither is named, the drive
/// wheels are the two joints on the chassis (links[0]) that turn about its y axis and carry a
/// round wheel with nothing below it, the left one on the +y side whatever their names say
/// (ros2_control's diffbot calls its -y wheel left_wheel_joint); a robot without two such
/// joints but with left_wheel_joint and right_wheel_joint has those checked as named. Checks what
/// the plants need of them: on one axle along y, of one radius, with a sphere or a cylinder about
/// the axle as collision shape. Throws InputError naming the file, the line and the element, and
/// the robot.*_wheel_joint keys where the choice is the user's.
void describe_drive(RobotDescription& robot, const DriveJointNames& names);

}  // namespace wmr
