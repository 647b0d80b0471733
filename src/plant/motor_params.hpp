#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/params.hpp"
#include "model/robot_description.hpp"
#include "model/static_load.hpp"

namespace wmr {

/// The range of the default servo gain's time constant J / servo_gain on a gripping wheel [s]
/// (J: the wheel's own inertia about its axle, its rotor's reflected through the gear, and half
/// the robot's mass at the wheel radius): 15 N m s/rad where that falls inside it (1.85 ms on
/// the shipped robot), else the nearer end. A light robot's servo is then as stiff for its mass
/// as the shipped robot's, and so is a heavy one's: a fixed 15 left a robot with 20 kg wheels a
/// 74 ms servo, 3.4 cm RMS from the other engine on the mixed path.
inline constexpr double kShortestServoTimeConstant = 0.0015;
inline constexpr double kLongestServoTimeConstant = 0.002;
inline constexpr double kPreferredServoGain = 15.0;  // [N m s/rad]

/// The drive wheels' motors (scenario key `physics.motor`), one law for every physics engine:
/// a velocity servo of gain servo_gain whose torque is clamped to the joint's effort and, where
/// stall_torque and no_load_speed are given, to a DC motor's torque-speed line; the rotor's
/// inertia reflected through the gear; and a rolling resistance at each drive wheel.
struct MotorParams {
  // [N m s/rad], torque per rad/s of speed error; unset, it follows the robot
  // (default_servo_gain).
  std::optional<double> servo_gain;
  // [N m] and [rad/s], at the wheel (after the gear): with both, the torque available at wheel
  // speed w is stall_torque (1 - w / no_load_speed) forward and -stall_torque (1 + w /
  // no_load_speed) backward, as a DC motor on a fixed supply voltage gives it.
  std::optional<double> stall_torque;
  std::optional<double> no_load_speed;
  double rotor_inertia = 0.0;  // [kg m^2], of the motor's rotor about its shaft
  double gear_ratio = 1.0;     // motor turns per wheel turn
  // Rolling resistance coefficient: a torque of rolling_resistance x load x r against each
  // drive wheel's turning, with the wheel's load at rest (load transfer is not followed).
  double rolling_resistance = 0.0;

  bool dc_motor() const { return stall_torque.has_value() && no_load_speed.has_value(); }

  /// [kg m^2], the rotor's inertia as the wheel feels it (the scenario loader refuses one that
  /// is not finite).
  double reflected_inertia() const { return rotor_inertia * gear_ratio * gear_ratio; }

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.servo_gain,
            {.name = "servo_gain",
             .unit = "N m s/rad",
             .doc = "gain of the wheels' velocity servos: torque per rad/s of speed error, "
                    "clamped to the effort (and the DC line)",
             .range = positive(),
             .default_text = "15, or what keeps the servo's time constant on a gripping wheel "
                             "within 1.5 to 2 ms"});
    v.field(s.stall_torque, {.name = "stall_torque",
                             .unit = "N m",
                             .doc = "DC motor: torque at the wheel at standstill on full "
                                    "voltage; needs no_load_speed",
                             .range = positive(),
                             .default_text = "none: no torque-speed line"});
    v.field(s.no_load_speed, {.name = "no_load_speed",
                              .unit = "rad/s",
                              .doc = "DC motor: wheel speed at which the torque on full voltage "
                                     "falls to zero; needs stall_torque",
                              .range = positive(),
                              .default_text = "none: no torque-speed line"});
    v.field(s.rotor_inertia, {.name = "rotor_inertia",
                              .unit = "kg m^2",
                              .doc = "the motor rotor's inertia about its shaft, reflected to "
                                     "the wheel as rotor_inertia x gear_ratio^2",
                              .range = non_negative()});
    v.field(s.gear_ratio,
            {.name = "gear_ratio", .doc = "motor turns per wheel turn", .range = positive()});
    v.field(s.rolling_resistance, {.name = "rolling_resistance",
                                   .doc = "coefficient: a torque of coefficient x load at rest "
                                          "x wheel radius against each drive wheel's turning",
                                   .range = non_negative()});
  }
};

/// The torque range [N m] a drive wheel's motor has at the start of a step.
struct TorqueRange {
  double lower = 0.0;
  double upper = 0.0;
};

/// A drive wheel's motor as both engines apply it: the servo's torque
/// servo_gain (target - w) is implicit in the wheel speed w at the step's end and clamped to
/// range(w) at its start.
struct MotorLaw {
  double servo_gain = kPreferredServoGain;  // [N m s/rad]
  double effort = 0.0;                      // [N m], the joint's torque limit
  std::optional<double> stall_torque;       // [N m], with no_load_speed: the DC line
  std::optional<double> no_load_speed;      // [rad/s]
  double friction_torque = 0.0;             // [N m], the rolling resistance at this wheel
  double reflected_inertia = 0.0;           // [kg m^2], the rotor's, at the wheel

  bool dc_motor() const { return stall_torque.has_value() && no_load_speed.has_value(); }

  /// Whether `torque` [N m] is at either end of `range`, within a part in 1e9 of the effort.
  bool at_limit(double torque, const TorqueRange& range) const {
    const double tolerance = 1e-9 * effort;  // [N m]
    return torque >= range.upper - tolerance || torque <= range.lower + tolerance;
  }

  /// The torques the motor can give at joint speed `speed` [rad/s].
  TorqueRange range(double speed) const {
    TorqueRange r{-effort, effort};
    if (dc_motor()) {
      const double back_emf = speed / *no_load_speed;  // share of the supply voltage
      r.upper = std::clamp(*stall_torque * (1.0 - back_emf), -effort, effort);
      r.lower = std::clamp(-*stall_torque * (1.0 + back_emf), -effort, effort);
    }
    return r;
  }
};

/// [kg m^2] about a drive wheel's axle with `motor`'s rotor: what its servo drives when the
/// wheel slides.
inline double driven_wheel_inertia(const RobotDescription& robot, std::size_t joint,
                                   const MotorParams& motor) {
  return axle_inertia(robot, joint) + motor.reflected_inertia();
}

/// [kg m^2], the lighter of the two drive wheels' driven_wheel_inertia.
inline double free_wheel_inertia(const RobotDescription& robot, const MotorParams& motor) {
  return std::min(driven_wheel_inertia(robot, robot.drive.left_joint, motor),
                  driven_wheel_inertia(robot, robot.drive.right_joint, motor));
}

/// [kg m^2] about a wheel's axle: its own with the rotor, and half the robot's mass at the
/// wheel radius: what its servo drives while the wheel grips.
inline double gripping_inertia(const RobotDescription& robot, const MotorParams& motor) {
  const double r = robot.drive.wheel_radius;
  return free_wheel_inertia(robot, motor) + 0.5 * robot.total_mass() * r * r;
}

/// [N m s/rad], motor.servo_gain, else kPreferredServoGain clamped so that the servo's time
/// constant on a gripping wheel lies within [kShortestServoTimeConstant,
/// kLongestServoTimeConstant]: the shipped robot keeps 15 and a 28 g TurtleBot3 wheel gets 0.38.
inline double servo_gain(const RobotDescription& robot, const MotorParams& motor) {
  if (motor.servo_gain) return *motor.servo_gain;
  const double gripping = gripping_inertia(robot, motor);
  if (!(std::isfinite(gripping) && gripping > 0.0)) return kPreferredServoGain;
  return std::clamp(kPreferredServoGain, gripping / kLongestServoTimeConstant,
                    gripping / kShortestServoTimeConstant);
}

}  // namespace wmr
