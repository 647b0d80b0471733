#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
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

/// Below this many times the wheels' grip limit (grip_limit_friction, the static one), a wheel
/// may slide in the corners, and MuJoCo's default step is cut to what a sliding wheel's servo
/// needs (docs/physics-mujoco.md). The load moves between the wheels and the caster as the robot
/// speeds up, brakes and turns: on the mixed path with 1 N m motors the wheels still slid
/// 0.17-0.3 m/s in the corners at friction 0.9 (1.61 times the limit; MuJoCo's gripping step was
/// then 2.4 mm RMS off a run at a tenth of it, its sliding step 0.18 mm), and under 0.015 m/s at
/// 1.2 (2.1 times).
inline constexpr double kSlidingFrictionMargin = 1.7;

/// The largest share of the wheel servo's time constant that MuJoCo's Euler step takes where
/// the wheels grip (MujocoParams::default_step): 1.23 ms on the shipped robot.
inline constexpr double kGrippingServoShare = 2.0 / 3.0;

/// Below this Euler step [s] a run crawls (a 40 s run needs 400,000 steps or more); where the
/// robot's wheels would force the default step below it, the default integrator is implicit.
inline constexpr double kSlowestEulerStep = 1e-4;

/// The implicit integrator's default step [s] where a wheel may slide: on the TurtleBot3
/// Burger's circle it stays within 0.73 mm RMS (3 mm at most) of Euler at 0.05 ms over the
/// whole run, where 2.5 ms is 6.3 mm off, at 0.68 s of CPU for the 40 s (measured
/// 2026-12-24, docs/your-robot.md).
inline constexpr double kImplicitSlidingStep = 0.001;

/// The contacts' default time constant [s]: kContactTimeconstSteps MuJoCo steps (the stiffest
/// MuJoCo integrates: it raises a smaller one to that), but not under kShortestContactTimeconst.
/// A soft contact at rest under gravity g sinks (1 - d) / d x g x (d_max tc zeta)^2 for the
/// impedance d at its depth (d_max at 1 mm and more), time constant tc and damping ratio zeta,
/// whatever its load: MuJoCo's old defaults (0.01 s, d = 0.9 to 0.95) sank the shipped robot's
/// wheels 0.098 mm, which shortened their rolling radius and
/// put 1.3 mm between the engines on a 10 m line; at 5 ms and d = 0.99 they sink 2.4 um. A
/// stiffer contact lifts a wheel that slides (MuJoCo's convex model asks a sliding contact to
/// separate in proportion to its friction's reference acceleration): at 0.5 ms the steady
/// spin-slide's yaw rate came out 16 % under Coulomb's (docs/physics-mujoco.md).
inline constexpr double kContactTimeconstSteps = 2.0;
inline constexpr double kShortestContactTimeconst = 0.005;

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

  // [s], MuJoCo's step, at most this by default (default_step); it must divide controller.dt
  double timestep = 0.0025;
  MujocoIntegrator integrator = MujocoIntegrator::kEuler;
  MujocoCone cone = MujocoCone::kElliptic;
  double impratio = 10.0;  // friction-to-normal impedance ratio of the contacts
  // [s], solref: how fast a contact's penetration recovers; unset, 2 timesteps and at least
  // 5 ms (contact_time_constant()).
  std::optional<double> contact_timeconst;
  double contact_dampratio = 1.0;  // solref: its damping ratio (1: critical)
  // solimp's impedance d at every depth: the share of a contact's force the constraint gives
  // at once (MuJoCo's default is 0.9 to 0.95 over 1 mm).
  double contact_impedance = 0.99;
  int noslip_iterations = 0;  // of MuJoCo's no-slip solver, after the main one

  /// [s], the contacts' solref time constant: as given, else as kContactTimeconstSteps says.
  double contact_time_constant() const {
    return contact_timeconst.value_or(
        std::max(kContactTimeconstSteps * timestep, kShortestContactTimeconst));
  }

  double& step() { return timestep; }
  double step() const { return timestep; }
  int iterations_per_step() const { return noslip_iterations; }

  /// [s], the step `robot` needs by default (before it is fitted into controller.dt).
  /// MuJoCo's velocity servo (physics.motor.servo_gain, k) is integrated explicitly: each step
  /// closes k step / I of its speed error for the inertia I it drives, stable only below 2. A
  /// gripping wheel drives the robot's mass behind it, but a sliding one only its own (0.33 ms at
  /// most on the shipped robot), and at a larger step it chatters at full torque and seldom
  /// grips again. Measured on the mixed path (docs/physics-mujoco.md), 2.5 ms is 5 mm RMS or more
  /// off a 0.1 ms run at friction up to 1.1 times the grip limit, 2 to 4 mm at 1.25 to 1.45
  /// times. Below kSlidingFrictionMargin times the limit, the step is cut to 3/4 of the free
  /// wheel's stability limit, which stays within 2 mm of the 0.1 ms run at every friction.
  /// Where the wheels grip, the step is at most kGrippingServoShare of the servo's time constant
  /// I / k, so that a step closes that share of the speed error and never overshoots: at 2.5 ms
  /// (1.35 of it) the servo's error changed sign every step, and the engines were 0.41 mm RMS
  /// apart on the spiral of Fig. 5 where they are 0.16 mm apart at 0.3 ms.
  /// With the implicit integrator, the servo's feedback is stable at any step, and a wheel
  /// that may slide gets kImplicitSlidingStep.
  double default_step(const RobotDescription* robot, const PhysicsParams& physics) const {
    constexpr double kShareOfStabilityLimit = 0.75;
    const double preferred = MujocoParams{}.timestep;
    if (!robot) return preferred;
    const double gain = servo_gain(*robot, physics.motor);  // [N m s/rad]
    if (!(gain > 0.0)) return preferred;
    const bool sliding = may_slide(*robot, physics);
    if (integrator == MujocoIntegrator::kImplicit) {
      return sliding ? kImplicitSlidingStep : preferred;
    }
    if (sliding) {
      const double stable = 2.0 * free_wheel_inertia(*robot, physics.motor) / gain;  // [s]
      return std::min(preferred, kShareOfStabilityLimit * stable);
    }
    const double time_constant = gripping_inertia(*robot, physics.motor) / gain;  // [s]
    return std::min(preferred, kGrippingServoShare * time_constant);
  }

  /// The defaults that follow the robot, for the keys the scenario leaves out (`given` says
  /// which it sets): the integrator is implicit where Euler's default step would be below
  /// kSlowestEulerStep, even where the scenario sets the step.
  template <class Given>
  void follow_robot(const RobotDescription& robot, const PhysicsParams& physics,
                    const Given& given) {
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

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.timestep, {.name = "timestep",
                         .unit = "s",
                         .doc = "MuJoCo's step; it must divide controller.dt",
                         .range = positive(),
                         .default_text = "2/3 of the wheel servo's time constant I / servo_gain on "
                                         "a gripping wheel, at most 0.0025 s; below 1.7 times "
                                         "the wheels' grip limit in physics.friction, 3/4 of a "
                                         "sliding wheel's servo stability limit 2 I / "
                                         "servo_gain; then the largest step below that "
                                         "divides controller.dt (1.22 and 0.25 ms on the "
                                         "shipped robot)"});
    v.field(s.integrator,
            {.name = "integrator", .doc = "euler (semi-implicit) or implicit in velocity"});
    v.field(s.cone, {.name = "cone", .doc = "the friction cone: pyramidal or elliptic"});
    v.field(s.impratio, {.name = "impratio",
                         .doc = "friction-to-normal impedance ratio of the contacts",
                         .range = positive()});
    v.field(s.contact_timeconst,
            {.name = "contact_timeconst",
             .unit = "s",
             .doc = "solref time constant of the contacts; MuJoCo keeps it at least 2 timesteps",
             .range = positive(),
             .default_text = "2 timesteps, at least 0.005 s"});
    v.field(s.contact_dampratio, {.name = "contact_dampratio",
                                  .doc = "solref damping ratio of the contacts (1: critical)",
                                  .range = positive()});
    v.field(s.contact_impedance,
            {.name = "contact_impedance",
             .doc = "solimp impedance of the contacts at every depth: near 1 is stiff",
             .range = open_interval(0.0, 1.0)});
    v.field(s.noslip_iterations,
            {.name = "noslip_iterations",
             .doc = "iterations of the no-slip solver, which removes the soft contacts' creep",
             .range = whole(0, 1000)});
  }
};

}  // namespace wmr
