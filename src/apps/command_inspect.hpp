#pragma once

#include <iosfwd>

#include "apps/command_args.hpp"
#include "core/stop.hpp"

namespace wmr {

/// `wmr inspect FILE`: what wmr makes of a robot (output/robot_report.hpp). FILE is a URDF,
/// read as the robot of an otherwise default scenario, or a scenario, whose robot it is; --set
/// overrides either (physics.wheel_effort, physics.motor.servo_gain, ...). Returns the exit code.
int command_inspect(const CommonArgs& args, std::ostream& out, const StopToken& stop);

}  // namespace wmr
