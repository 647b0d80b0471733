#pragma once

#include "model/robot_description.hpp"

namespace wmr {

/// [N], the load on each drive wheel of `robot` standing at rest on level ground under
/// `gravity` [m/s^2]: the weight is shared between the axle and the caster by the balance of
/// moments about the axle, and the axle's share halved. The caster's contact is taken under
/// the centre of the lowest collision shape that is not a drive wheel (the caster wheel); the
/// swivel at rest trails straight behind. Throws std::logic_error for a robot without a
/// contact behind the axle.
double static_drive_wheel_load(const RobotDescription& robot, double gravity);

}  // namespace wmr
