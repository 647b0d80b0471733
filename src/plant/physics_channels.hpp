#pragma once

#include <string>
#include <vector>

namespace wmr {

/// The log columns every physics plant writes after the common ones, in this order, so that
/// bullet.csv and mujoco.csv have the same columns and can be read side by side.
inline std::vector<std::string> physics_channel_names() {
  return {"z",
          "roll",
          "pitch",
          "omega_r_measured",
          "omega_l_measured",
          "torque_r",
          "torque_l",
          "torque_saturation",
          "slip_r",
          "slip_l",
          "lateral_speed",
          "x_odom",
          "y_odom",
          "theta_odom",
          "odom_drift",
          "chassis_speed",
          "kinetic_energy"};
}

}  // namespace wmr
