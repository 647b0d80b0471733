#pragma once

#include <cstddef>

#include "model/robot_description.hpp"

namespace wmr {

/// [N], the load on each drive wheel of `robot` standing at rest on level ground under
/// `gravity` [m/s^2]: the weight is shared between the axle and the caster by the balance of
/// moments about the axle, and the axle's share halved. The caster's contact is taken under
/// the centre of the lowest collision shape that is not a drive wheel (the caster wheel); the
/// swivel at rest trails straight behind. Throws std::logic_error for a robot without a
/// contact behind the axle.
double static_drive_wheel_load(const RobotDescription& robot, double gravity);

/// The Coulomb coefficient below which a drive wheel of `robot`, loaded as at rest under
/// `gravity` [m/s^2], slides when its motor applies `effort` [N m]: effort / (load r). Infinite
/// without gravity. Throws std::logic_error as static_drive_wheel_load does.
double grip_limit_friction(const RobotDescription& robot, double gravity, double effort);

/// [kg m^2], the moment of inertia of the child link of `robot.joints[joint]` about that
/// joint's axis (through the joint's origin): what the joint's motor drives when nothing but
/// the link moves, as a wheel that slides.
double axle_inertia(const RobotDescription& robot, std::size_t joint);

}  // namespace wmr
