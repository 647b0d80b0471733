#pragma once

#include <string>
#include <string_view>

#include "model/robot_description.hpp"

namespace wmr {

/// The loader's one-line refusal of the robot's `kind` ("link", "joint") `name`, declared at
/// `line` of its file (0: unknown): "FILE:LINE: KIND "NAME": PROBLEM", as InputError.
[[noreturn]] void refuse(const RobotDescription& robot, std::string_view kind,
                         const std::string& name, int line, const std::string& problem);

/// The same for the file as a whole: "FILE: PROBLEM".
[[noreturn]] void refuse(const RobotDescription& robot, const std::string& problem);

}  // namespace wmr
