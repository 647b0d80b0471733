#pragma once

#include <array>
#include <string>
#include <string_view>

#include "model/robot_description.hpp"
#include "plant/mujoco/mujoco_params.hpp"
#include "plant/physics_params.hpp"

namespace wmr {

/// `text` as it may stand inside a double-quoted XML attribute: &, <, >, " and ' become
/// entities, and control characters numeric references, so that any URDF name reads back
/// unchanged and cannot end the attribute or start an element.
std::string xml_attribute_escape(std::string_view text);

/// The contact dimension of a gliding geom: a link welded to the chassis, other than a drive
/// wheel, whose contacts carry a normal force only; MujocoEngine applies their Coulomb drag.
inline constexpr int kGlidingCondim = 1;

/// The robot as MuJoCo's MJCF: the root link a free body standing at the origin, every other
/// link a body welded (fixed joint) or hinged (revolute, continuous) to its parent as the URDF
/// says, with the URDF's inertials and collision shapes; on each drive wheel a velocity servo by
/// physics.motor's law (gain, torque range at rest, the rotor as the joint's armature, rolling
/// resistance as its dry friction); a ground plane at z = 0. No robot geom
/// collides with another (as in the Bullet plant). Friction, gravity and the motors come from
/// `physics`, the rest from `mujoco`. Names are the URDF's, escaped.
std::string robot_mjcf(const RobotDescription& robot, const PhysicsParams& physics,
                       const MujocoParams& mujoco);

}  // namespace wmr
