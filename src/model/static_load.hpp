#pragma once

#include <cstddef>

#include "model/robot_description.hpp"

namespace wmr {

/// [N], the load on the lighter-loaded drive wheel of `robot` standing at rest on level ground
/// under `gravity` [m/s^2]. The supports are the drive wheels, under their centres, and every
/// other collision shape that reaches as low as the lowest of them (0.1 mm), under the shape's
/// centre (the caster wheel at rest trails straight behind its swivel). On three supports the
/// moments decide; on more (two fixed casters, a caster ahead and one behind) rigid statics leave
/// the shares open, and they are taken as on equal springs, the chassis sinking along a plane.
/// Bullet's stiff ground (physics.contact_sink) shares them so; MuJoCo's soft contacts do not
/// quite (docs/your-robot.md). Each shape is one support, under its centre (a box skid too). A
/// support that would have to pull is dropped. Throws std::logic_error for a robot whose centre of
/// mass no contact besides the drive wheels holds up.
double static_drive_wheel_load(const RobotDescription& robot, double gravity);

/// [N], the load at rest, as static_drive_wheel_load shares it, on the drive wheel that turns
/// about `robot.joints[joint]`. Throws std::logic_error as static_drive_wheel_load does, and for
/// a joint that is not a drive wheel's.
double static_wheel_load(const RobotDescription& robot, double gravity, std::size_t joint);

/// How many points `robot` stands on at rest if the drive wheels' total share of its weight is
/// statically indeterminate there, else 0. On three supports, or on four where two casters
/// stand side by side behind the axle (the TurtleBot3 Waffle: only the split between left and
/// right is open), the balances fix the wheels' total. Where casters stand at two distances
/// from the axle (ros2_control's diffbot: one ahead, one behind), they do not: the engines'
/// contact models then decide how much the wheels carry, and with it their grip. Throws
/// std::logic_error as static_drive_wheel_load does.
std::size_t indeterminate_drive_supports(const RobotDescription& robot);

/// The Coulomb coefficient below which a drive wheel of `robot`, loaded as at rest under
/// `gravity` [m/s^2], slides when its motor applies `effort` [N m]: effort / (load r). Infinite
/// without gravity. Throws std::logic_error as static_drive_wheel_load does.
double grip_limit_friction(const RobotDescription& robot, double gravity, double effort);

/// [kg m^2], the moment of inertia of the child link of `robot.joints[joint]` about that
/// joint's axis (through the joint's origin): what the joint's motor drives when nothing but
/// the link moves, as a wheel that slides.
double axle_inertia(const RobotDescription& robot, std::size_t joint);

}  // namespace wmr
