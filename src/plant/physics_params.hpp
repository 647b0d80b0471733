#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>

#include "core/params.hpp"
#include "model/model_error.hpp"
#include "model/robot_description.hpp"
#include "model/static_load.hpp"
#include "plant/motor_params.hpp"

namespace wmr {

/// Where the controller's pose feedback comes from (every plant: the physics plants dead-reckon
/// at their physics step, the kinematic plant once a controller period).
enum class Feedback {
  kGroundTruth,  // the simulated pose of R
  kOdometry,     // dead reckoning from the wheel joint angles, as encoders would give
};
constexpr auto enum_names(Feedback) {
  return std::array{EnumName<Feedback>{Feedback::kGroundTruth, "ground_truth"},
                    EnumName<Feedback>{Feedback::kOdometry, "odometry"}};
}

/// How a wheel contact's two friction rows are oriented in the physics solver.
enum class ContactFrame {
  kWorld,  // Bullet 3.24's own: btPlaneSpace1 of the normal, the world x and y on flat ground
  kWheel,  // along the wheel's rolling direction and its axle, whatever the robot's heading
};
constexpr auto enum_names(ContactFrame) {
  return std::array{EnumName<ContactFrame>{ContactFrame::kWorld, "world"},
                    EnumName<ContactFrame>{ContactFrame::kWheel, "wheel"}};
}

/// How the physics solver updates a contact point's two friction rows.
enum class FrictionSolve {
  kRows,     // the engine's stock update: each row on its own, then the pair scaled onto the disc
  kCoulomb,  // as one 2x2 block, projected onto the disc in its own metric (Coulomb's law)
};
constexpr auto enum_names(FrictionSolve) {
  return std::array{EnumName<FrictionSolve>{FrictionSolve::kRows, "rows"},
                    EnumName<FrictionSolve>{FrictionSolve::kCoulomb, "coulomb"}};
}

/// Whether a physics plant whose step the scenario leaves to its default is checked against runs
/// at half the step, and run finer until the check passes (experiment/step_refinement.hpp).
enum class StepRefinement {
  kAuto,  // check the default step, and halve it while a half-step run moves the run too far
  kOff,   // run at the step as resolved, unchecked (`wmr run --check-steps` still checks)
};
constexpr auto enum_names(StepRefinement) {
  return std::array{EnumName<StepRefinement>{StepRefinement::kAuto, "auto"},
                    EnumName<StepRefinement>{StepRefinement::kOff, "off"}};
}

/// Settings of the physics plant (scenario key `physics`), and the runaway limits of every
/// plant. The defaults are measured (docs/physics-bullet-contacts.md): wheel-frame friction rows
/// and warm starting let 5 iterations at 1/240 s stay within millimetres of a converged 1 ms run.
struct PhysicsParams {
  double dt = 1.0 / 240.0;         // [s], physics step; the controller still runs at its dt
  double gravity = 9.81;           // [m/s^2]
  double friction = 1.0;           // wheel-ground Coulomb coefficient
  double rolling_friction = 0.0;   // [m], Bullet's rolling friction of the wheels
  double spinning_friction = 0.0;  // [m], torsional friction of the wheel contacts
  double caster_friction = 0.3;    // coefficient of the caster's contacts
  // [m], how far a contact point carrying the whole robot would sink into Bullet's ground,
  // whose stiffness is the weight over it (0: rigid). Rigid contacts leave the shares of a robot
  // on four or more supports to the solver's order (docs/physics-bullet-contacts.md).
  double contact_sink = 1e-5;
  int solver_iterations = 5;                               // constraint solver iterations per step
  StepRefinement step_refinement = StepRefinement::kAuto;  // of a default step
  // [m], the RMS distance a half-step run may move a run by for its step to be kept: the same
  // 2 mm that `--check-steps` holds a step to.
  double step_tolerance = 0.002;
  // How often a default step may be halved: 1/240 s becomes at most 1/3840 s, the half-step
  // checks at most 1/7680 s, and a run costs at most 63 runs at the default step.
  int max_step_halvings = 4;
  ContactFrame contact_frame = ContactFrame::kWheel;       // of the contacts' friction rows
  FrictionSolve friction_solve = FrictionSolve::kCoulomb;  // of each point's friction pair
  bool warm_start = true;              // solver rows start from the last step's impulses
  double settle_time = 0.2;            // [s], the robot settles on its wheels before t = 0
  std::optional<double> wheel_effort;  // [N m], overrides the URDF's <limit effort>
  MotorParams motor;                   // the drive wheels' motor law, in every engine
  Feedback feedback = Feedback::kGroundTruth;
  // When the run stops on a physical fault (BulletPlant::fault()).
  double max_tilt = 1.0471975511965976;  // [rad], 60 deg: past it the robot has flipped
  double max_height_change = 0.05;       // [m], R off its resting height: left the ground
  // [m/s] and [rad/s]: a chassis faster than this has run away. Unset, three times the top
  // rim speed (and spin) that the URDF's wheel velocity limits allow, or 20 m/s (100 rad/s)
  // when they give none.
  std::optional<double> max_speed;
  std::optional<double> max_spin;

  // The keys of physics.step_refinement, declared after solver_iterations.
  template <class S, class V>
  static void step_fields(S& s, V& v) {
    v.field(s.step_refinement,
            {.name = "step_refinement",
             .doc = "auto: a physics step left to its default is rerun at half of it, and "
                    "halved while that moves the run by more than step_tolerance; off: "
                    "the step as resolved, unchecked"});
    v.field(s.step_tolerance, {.name = "step_tolerance",
                               .unit = "m",
                               .doc = "how far (RMS) a half-step run may move a run whose step "
                                      "is kept",
                               .range = positive()});
    v.field(s.max_step_halvings, {.name = "max_step_halvings",
                                  .doc = "how often step_refinement may halve a default step",
                                  .range = whole(0, 8)});
  }

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.dt, {.name = "dt",
                   .unit = "s",
                   .doc = "physics step; it must divide controller.dt",
                   .range = positive(),
                   .default_text = "1/240 s, or the largest step below it that divides "
                                   "controller.dt"});
    v.field(s.gravity, {.name = "gravity", .unit = "m/s^2", .range = positive()});
    v.field(s.friction, {.name = "friction",
                         .doc = "Coulomb coefficient of the drive wheels and the chassis",
                         .range = non_negative()});
    v.field(s.rolling_friction, {.name = "rolling_friction",
                                 .unit = "m",
                                 .doc = "Bullet's rolling friction of every link",
                                 .range = non_negative()});
    v.field(s.spinning_friction, {.name = "spinning_friction",
                                  .unit = "m",
                                  .doc = "torsional friction at the contacts",
                                  .range = non_negative()});
    v.field(s.caster_friction, {.name = "caster_friction",
                                .doc = "Coulomb coefficient of the caster's links",
                                .range = non_negative()});
    v.field(s.contact_sink, {.name = "contact_sink",
                             .unit = "m",
                             .doc = "Bullet's ground: how far a contact carrying the robot's "
                                    "weight would sink; it shares the weight of a robot on four "
                                    "or more supports (0: rigid)",
                             .range = non_negative()});
    v.field(s.solver_iterations, {.name = "solver_iterations",
                                  .doc = "constraint solver iterations per step",
                                  .range = whole(1, 10000)});
    step_fields(s, v);
    v.field(s.contact_frame,
            {.name = "contact_frame",
             .doc = "friction rows of a wheel contact: along its rolling direction "
                    "and axle (wheel), or Bullet's world-fixed pair (world)"});
    v.field(s.friction_solve,
            {.name = "friction_solve",
             .doc = "a contact point's two friction rows: one block whose sliding friction "
                    "opposes the slip (coulomb), or the engine's row by row, scaled onto the "
                    "disc (rows)"});
    v.field(s.warm_start, {.name = "warm_start",
                           .doc = "contact, friction and motor rows start from the last step's "
                                  "impulses"});
    v.field(s.settle_time, {.name = "settle_time",
                            .unit = "s",
                            .doc = "the robot settles on its wheels, motors holding, before t = 0",
                            .range = non_negative()});
    v.field(s.wheel_effort, {.name = "wheel_effort",
                             .unit = "N m",
                             .doc = "motor torque limit; the URDF's <limit effort> when absent",
                             .range = positive()});
    v.section({.name = "motor", .doc = "the drive wheels' motors, the same in every engine"},
              [&](auto& sub) { MotorParams::fields(s.motor, sub); });
    v.field(s.feedback, {.name = "feedback",
                         .doc = "the pose fed back: the truth, or dead reckoning from the wheel "
                                "joint angles (on every plant)"});
    v.field(s.max_tilt, {.name = "max_tilt",
                         .unit = "rad",
                         .doc = "tilted more, the robot has flipped: the run stops",
                         .range = left_open_interval(0.0, 3.141592653589793)});
    v.field(s.max_height_change, {.name = "max_height_change",
                                  .unit = "m",
                                  .doc = "R this far off its resting height: it left the ground",
                                  .range = positive()});
    v.field(s.max_speed, {.name = "max_speed",
                          .unit = "m/s",
                          .doc = "faster, the robot ran away (every plant); 3 x the top rim "
                                 "speed of the URDF's wheel limits when absent",
                          .range = positive()});
    v.field(s.max_spin, {.name = "max_spin",
                         .unit = "rad/s",
                         .doc = "turning faster, the robot ran away (every plant); from the "
                                "wheel limits when absent",
                         .range = positive()});
  }
};

/// The torque limit [N m] of a drive wheel's motor: physics.wheel_effort, else the joint's
/// URDF effort. Many published URDFs give none (TurtleBot3): then a physics plant cannot be
/// built, and the InputError names the joint and the key that supplies the limit.
inline double wheel_motor_effort(const RobotDescription& robot, const JointDescription& joint,
                                 const PhysicsParams& physics) {
  const double effort = physics.wheel_effort.value_or(joint.effort);
  if (!(effort > 0.0)) {
    refuse(robot, "joint", joint.name, joint.line,
           "a driven wheel needs a torque limit for the physics plants' motors, and the URDF "
           "gives no <limit effort=...>; set physics.wheel_effort [N m]");
  }
  return effort;
}

/// The same for the robot's left drive wheel, which every plant's motors share with the right.
inline double drive_wheel_effort(const RobotDescription& robot, const PhysicsParams& physics) {
  return wheel_motor_effort(robot, robot.joints[robot.drive.left_joint], physics);
}

/// The motor law of the drive wheel that turns about `robot.joints[joint]`: physics.motor with
/// that joint's effort (wheel_motor_effort) and its rolling resistance from its load at rest.
inline MotorLaw motor_law(const RobotDescription& robot, std::size_t joint,
                          const PhysicsParams& physics) {
  const MotorParams& motor = physics.motor;
  MotorLaw law;
  law.servo_gain = servo_gain(robot, motor);
  law.effort = wheel_motor_effort(robot, robot.joints[joint], physics);
  law.stall_torque = motor.stall_torque;
  law.no_load_speed = motor.no_load_speed;
  law.reflected_inertia = motor.reflected_inertia();
  if (motor.rolling_resistance > 0.0) {
    law.friction_torque = motor.rolling_resistance *
                          static_wheel_load(robot, physics.gravity, joint) *
                          robot.drive.wheel_radius;
  }
  return law;
}

/// The motor laws of `robot`'s left and right drive wheels, in that order (Wheel's).
inline std::array<MotorLaw, 2> motor_laws(const RobotDescription& robot,
                                          const PhysicsParams& physics) {
  return {motor_law(robot, robot.drive.left_joint, physics),
          motor_law(robot, robot.drive.right_joint, physics)};
}

/// The most physics steps (settling included) one run of a physics plant may take: the
/// longest scenario (1,000,000 controller steps of 0.05 s) at a 1 ms physics step, the finest
/// step this project measures with (the default 1/240 s needs a quarter of it); about 15
/// minutes of Bullet.
inline constexpr std::size_t kMaxPhysicsSteps = 50'000'200;

/// The most solver iterations of one run, over all its physics steps: kMaxPhysicsSteps at 30
/// iterations, the old default configuration's. Iterations multiply a step's cost, so without
/// it the 10,000 that physics.solver_iterations allows would let a valid run take weeks.
inline constexpr double kMaxSolverIterations = 30.0 * static_cast<double>(kMaxPhysicsSteps);

/// The physics steps a run of `duration` [s] takes, settling included, in floating point so
/// that no step size overflows it.
inline double physics_step_count(const PhysicsParams& physics, double duration) {
  return std::ceil(physics.settle_time / physics.dt) + std::ceil(duration / physics.dt);
}

/// The same for an engine that steps at its own `step` [s] (MuJoCo's mujoco.timestep).
inline double physics_step_count(const PhysicsParams& physics, double duration, double step) {
  return std::ceil(physics.settle_time / step) + std::ceil(duration / step);
}

}  // namespace wmr
