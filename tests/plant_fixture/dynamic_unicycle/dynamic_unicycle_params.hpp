#pragma once

#include <string_view>

#include "core/params.hpp"

namespace wmr {

/// The dynamic unicycle's own settings (scenario section `dynamic_unicycle`). Its wheel force
/// limit is the motors' torque (physics.wheel_effort, else the URDF's) over the wheel radius.
struct DynamicUnicycleParams {
  static constexpr std::string_view kName = "dynamic_unicycle";
  static constexpr std::string_view kDoc = "the dynamic unicycle's mass, inertia and servos";

  double mass = 2.0;           // [kg]
  double yaw_inertia = 0.045;  // [kg m^2] about R; m b^2 / 4 gives both axes one time constant
  double servo_gain = 20.0;    // [N s/m], wheel force per m/s of rim speed below the command

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.mass, {.name = "mass", .unit = "kg", .doc = "the robot's mass", .range = positive()});
    v.field(s.yaw_inertia, {.name = "yaw_inertia",
                            .unit = "kg m^2",
                            .doc = "the robot's moment of inertia about R, vertical axis",
                            .range = positive()});
    v.field(s.servo_gain, {.name = "servo_gain",
                           .unit = "N s/m",
                           .doc = "each wheel's force per m/s its rim lags its command",
                           .range = positive()});
  }
};

}  // namespace wmr
