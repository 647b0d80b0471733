#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include "core/params.hpp"
#include "model/robot_description.hpp"
#include "model/static_load.hpp"
#include "plant/physics_params.hpp"

namespace wmr {

/// How MuJoCo integrates velocities.
enum class MujocoIntegrator {
  kEuler,     // semi-implicit Euler: the motors' velocity feedback is explicit
  kImplicit,  // implicit in velocity: stiff velocity feedback stays stable at large steps
};
constexpr auto enum_names(MujocoIntegrator) {
  return std::array{EnumName<MujocoIntegrator>{MujocoIntegrator::kEuler, "euler"},
                    EnumName<MujocoIntegrator>{MujocoIntegrator::kImplicit, "implicit"}};
}

/// The shape of MuJoCo's friction cone.
enum class MujocoCone { kPyramidal, kElliptic };
constexpr auto enum_names(MujocoCone) {
  return std::array{EnumName<MujocoCone>{MujocoCone::kPyramidal, "pyramidal"},
                    EnumName<MujocoCone>{MujocoCone::kElliptic, "elliptic"}};
}

/// Below this many times the wheels' grip limit (grip_limit_friction), a wheel may slide in
/// the corners, and MuJoCo's default step is cut to what a sliding wheel's servo needs
/// (docs/physics-mujoco.md).
inline constexpr double kSlidingFrictionMargin = 1.5;

/// The range of the wheel servo's time constant J / wheel_kv on a gripping wheel [s] that the
/// default wheel_kv keeps: 15 N m s/rad where that falls inside it (1.85 ms on the shipped
/// robot), else the nearer end. A light robot's servo is as stiff for its mass as the shipped
/// robot's, and so is a heavy one's: a fixed 15 left a robot with 20 kg wheels a 74 ms servo,
/// 3.4 cm RMS from Bullet on the mixed path.
inline constexpr double kShortestServoTimeConstant = 0.0015;
inline constexpr double kLongestServoTimeConstant = 0.002;

/// Below this Euler step [s] a run crawls (a 40 s run needs 400,000 steps or more); where the
/// robot's wheels would force the default step below it, the default integrator is implicit.
inline constexpr double kSlowestEulerStep = 1e-4;

/// The implicit integrator's default step [s] where a wheel may slide: on the TurtleBot3
/// Burger's circle it stays within 0.73 mm RMS (3 mm at most) of Euler at 0.05 ms over the
/// whole run, where 2.5 ms is 6.3 mm off, at 0.68 s of CPU for the 40 s (measured
/// 2026-12-24, docs/your-robot.md).
inline constexpr double kImplicitSlidingStep = 0.001;

/// Settings of the MuJoCo plant that have no Bullet counterpart (scenario key `mujoco`). The
/// rest (gravity, friction, settling, feedback, fault limits) come from `physics`. The
/// defaults are the measured choices of docs/physics-mujoco.md.
///
/// As a plant's settings (src/plant/<name>/<name>_params.hpp) it names its section (kName,
/// kDoc) and its own physics step: the key (kStepKey) that must divide controller.dt and
/// bounds the run's work, the solver iterations every step runs (kIterationsKey), and the
/// step a scenario that leaves it out gets (default_step).
struct MujocoParams {
  static constexpr std::string_view kName = "mujoco";
  static constexpr std::string_view kDoc = "the MuJoCo plant's own settings";
  static constexpr std::string_view kStepKey = "timestep";
  // MuJoCo's main solver stops at its tolerance; its no-slip pass runs every iteration given.
  static constexpr std::string_view kIterationsKey = "noslip_iterations";

  double timestep = 0.0025;  // [s], MuJoCo's step; it must divide controller.dt
  MujocoIntegrator integrator = MujocoIntegrator::kEuler;
  // [N m s/rad], gain of the wheels' velocity motors. Euler is stable up to about
  // wheel_kv * timestep = 0.04 on this robot; the lag behind the target is torque / wheel_kv.
  double wheel_kv = 15.0;
  MujocoCone cone = MujocoCone::kElliptic;
  double impratio = 10.0;           // friction-to-normal impedance ratio of the contacts
  double contact_timeconst = 0.01;  // [s], solref: how fast a contact's penetration recovers
  double contact_dampratio = 1.0;   // solref: its damping ratio (1: critical)
  int noslip_iterations = 0;        // of MuJoCo's no-slip solver, after the main one

  double& step() { return timestep; }
  double step() const { return timestep; }
  int iterations_per_step() const { return noslip_iterations; }

  /// [s], the step `robot` needs by default (before it is fitted into controller.dt).
  /// MuJoCo's velocity servo is integrated explicitly, stable only while wheel_kv step / I < 2
  /// for the inertia I it drives: a gripping wheel drives the robot's mass behind it, but a
  /// sliding one only its own (0.33 ms at most on the shipped robot, against the 2.5 ms
  /// default), and at the default step it chatters at full torque and seldom grips again.
  /// Measured on the mixed path (docs/physics-mujoco.md), the default step is 5 mm RMS or more
  /// off a 0.1 ms run at friction up to 1.1 times the grip limit, 2 to 4 mm at 1.25 to 1.45
  /// times, 0.6 mm at 1.8 times (the default friction). Below kSlidingFrictionMargin times the
  /// limit, the step is cut to 3/4 of the free wheel's stability limit, which stays within 2 mm
  /// of the 0.1 ms run at every friction.
  /// With the implicit integrator, the servo's feedback is stable at any step, and a wheel
  /// that may slide gets kImplicitSlidingStep.
  double default_step(const RobotDescription* robot, const PhysicsParams& physics) const {
    constexpr double kShareOfStabilityLimit = 0.75;
    const double preferred = MujocoParams{}.timestep;
    if (!robot || !(wheel_kv > 0.0)) return preferred;
    const bool sliding = may_slide(*robot, physics);
    if (integrator == MujocoIntegrator::kImplicit) {
      return sliding ? kImplicitSlidingStep : preferred;
    }
    // A gripping wheel's servo drives the robot too; a sliding one its own inertia only.
    const double driven = sliding ? free_wheel_inertia(*robot) : gripping_inertia(*robot);
    const double stable = 2.0 * driven / wheel_kv;  // [s]
    return std::min(preferred, kShareOfStabilityLimit * stable);
  }

  /// The defaults that follow the robot, for the keys the scenario leaves out (`given` says
  /// which it sets): wheel_kv is 15 clamped to [J / kLongestServoTimeConstant,
  /// J / kShortestServoTimeConstant] for the inertia J a gripping wheel drives (its own about
  /// the axle and half the robot's mass at r), so that the shipped robot keeps 15 and a 28 g
  /// TurtleBot3 wheel gets 0.38; and the integrator is implicit where Euler's default step would be
  /// below kSlowestEulerStep, even where the scenario sets the step.
  template <class Given>
  void follow_robot(const RobotDescription& robot, const PhysicsParams& physics,
                    const Given& given) {
    if (!given("wheel_kv")) {
      const double gripping = gripping_inertia(robot);
      if (std::isfinite(gripping) && gripping > 0.0) {
        wheel_kv = std::clamp(MujocoParams{}.wheel_kv, gripping / kLongestServoTimeConstant,
                              gripping / kShortestServoTimeConstant);
      }
    }
    // Whether or not the scenario sets the step: a smaller step than the default (as
    // --check-steps and its advice use) must not bring back the Euler step the robot forbids.
    if (!given("integrator") && default_step(&robot, physics) < kSlowestEulerStep) {
      integrator = MujocoIntegrator::kImplicit;
    }
  }

  /// Below kSlidingFrictionMargin times the wheels' grip limit, a wheel may slide in the
  /// corners (and its servo then drives only the wheel's own inertia).
  static bool may_slide(const RobotDescription& robot, const PhysicsParams& physics) {
    // Values that the checks after this refuse leave the default for them to name.
    if (!(physics.friction >= 0.0)) return false;
    const double effort =
        physics.wheel_effort.value_or(robot.joints[robot.drive.left_joint].effort);
    if (!(effort > 0.0)) return false;
    try {
      return physics.friction <
             kSlidingFrictionMargin * grip_limit_friction(robot, physics.gravity, effort);
    } catch (const std::logic_error&) {
      return false;  // the robot would tip: no prediction; the slip warning remains
    }
  }

  /// [kg m^2] about a wheel's axle: its own, and half the robot's mass at the wheel radius.
  static double gripping_inertia(const RobotDescription& robot) {
    const double r = robot.drive.wheel_radius;
    return free_wheel_inertia(robot) + 0.5 * robot.total_mass() * r * r;
  }

  static double free_wheel_inertia(const RobotDescription& robot) {
    return std::min(axle_inertia(robot, robot.drive.left_joint),
                    axle_inertia(robot, robot.drive.right_joint));
  }

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.timestep, {.name = "timestep",
                         .unit = "s",
                         .doc = "MuJoCo's step; it must divide controller.dt",
                         .range = positive(),
                         .default_text = "0.0025 s; below 1.5 times the wheels' grip limit "
                                         "in physics.friction, 3/4 of a sliding wheel's servo "
                                         "stability limit 2 I / wheel_kv (0.25 ms on the "
                                         "shipped robot); then the largest step below that "
                                         "divides controller.dt"});
    v.field(s.integrator,
            {.name = "integrator", .doc = "euler (semi-implicit) or implicit in velocity"});
    v.field(s.wheel_kv, {.name = "wheel_kv",
                         .unit = "N m s/rad",
                         .doc = "gain of the wheels' velocity motors, torque-limited to their "
                                "effort",
                         .range = positive(),
                         .default_text = "15, or what keeps the servo's time constant on a "
                                         "gripping wheel within 1.5 to 2 ms"});
    v.field(s.cone, {.name = "cone", .doc = "the friction cone: pyramidal or elliptic"});
    v.field(s.impratio, {.name = "impratio",
                         .doc = "friction-to-normal impedance ratio of the contacts",
                         .range = positive()});
    v.field(s.contact_timeconst,
            {.name = "contact_timeconst",
             .unit = "s",
             .doc = "solref time constant of the contacts; MuJoCo keeps it at least 2 timesteps",
             .range = positive()});
    v.field(s.contact_dampratio, {.name = "contact_dampratio",
                                  .doc = "solref damping ratio of the contacts (1: critical)",
                                  .range = positive()});
    v.field(s.noslip_iterations,
            {.name = "noslip_iterations",
             .doc = "iterations of the no-slip solver, which removes the soft contacts' creep",
             .range = whole(0, 1000)});
  }
};

}  // namespace wmr
