#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/stop.hpp"
#include "core/types.hpp"
#include "model/robot_description.hpp"
#include "plant/odometry.hpp"
#include "plant/physics_params.hpp"
#include "plant/plant.hpp"
#include "plant/runaway.hpp"

namespace wmr {

/// The log columns every rigid-body plant writes after the common ones, in this order, so that
/// the engines' CSVs have the same columns and can be read side by side.
std::vector<std::string> rigid_body_channel_names();

/// A drive wheel, as RigidBodyPlant addresses it.
enum class Wheel { kLeft = 0, kRight = 1 };

/// What one physics step did at a wheel's motor.
struct MotorStep {
  double impulse = 0.0;    // [N m s], the torque times the step, in the joint's own sense
  bool saturated = false;  // the motor was at its torque limit
};

/// The limits of the quick fault test after every physics step (RigidBodyPlant::step_physics),
/// as an engine compares its raw state with them: a cosine and squared speeds, so that the test
/// needs no isometry, arc cosine or square root. Each is a hair inside the real limit.
struct QuickWatchLimits {
  double rest_height = 0.0;        // [m], R's height once settled
  double min_up_z = 0.0;           // of the root's z axis in the world: cos(max_tilt)
  double max_rise = 0.0;           // [m], of R above or below its resting height
  double max_speed_squared = 0.0;  // [m^2/s^2], of the chassis's centre of mass
  double max_spin_squared = 0.0;   // [rad^2/s^2], of the chassis
};

/// The calls through which RigidBodyPlant drives one physics engine: build or reset the robot,
/// step it, drive the two wheel motors, read the state back. An engine (plant/<engine>/)
/// implements them and nothing else.
class RigidBodyEngine {
 public:
  virtual ~RigidBodyEngine() = default;

  /// [s], the engine's physics step.
  virtual double step_size() const = 0;
  /// Puts the robot, at rest, in `world_from_root` (its standing pose at the start pose), with
  /// both motors' targets at zero, as a fresh world would hold it: every run repeats exactly.
  virtual void place(const Eigen::Isometry3d& world_from_root) = 0;
  /// One physics step.
  virtual void step() = 0;
  /// Sets a wheel motor's speed target [rad/s], in its joint's own sense.
  virtual void set_motor_target(Wheel wheel, double joint_speed) = 0;
  /// What the last step did at a wheel's motor.
  virtual MotorStep motor_step(Wheel wheel) const = 0;
  /// Joint `joint`'s angle [rad] and speed [rad/s] in its own sense (not for fixed joints).
  virtual double joint_position(std::size_t joint) const = 0;
  virtual double joint_velocity(std::size_t joint) const = 0;
  /// The pose of the robot's root link in the world.
  virtual Eigen::Isometry3d root_pose() const = 0;
  /// The chassis's centre of mass in the world [m].
  virtual Eigen::Vector3d chassis_com() const = 0;
  /// The velocity [m/s] of the chassis's point now at world position `point`.
  virtual Eigen::Vector3d point_velocity(const Eigen::Vector3d& point) const = 0;
  /// The velocity of the chassis's centre of mass [m/s], as the engine keeps it (the fault
  /// watch's speed; point_velocity(chassis_com()) may differ from it in the last bits).
  virtual Eigen::Vector3d chassis_com_velocity() const = 0;
  /// The chassis's angular velocity in the world [rad/s].
  virtual Eigen::Vector3d chassis_omega() const = 0;
  /// The kinetic energy of every link [J].
  virtual double kinetic_energy() const = 0;
  /// The state clearly within `limits`, by a margin far above the rounding in which this
  /// test and RigidBodyPlant::physical_fault() differ; otherwise physical_fault() decides
  /// alone. It runs after every step: it should read the engine's state as it is. False for
  /// NaN.
  virtual bool clearly_sound(const QuickWatchLimits& limits) const = 0;
  /// A fault that only the engine sees (its own divergence), found at time `t` [s], or nothing.
  virtual std::optional<std::string> engine_fault(double t) const {
    (void)t;
    return std::nullopt;
  }
};

/// A robot of a RobotDescription in a rigid-body physics engine, with everything that does not
/// depend on the engine written once: the wheel commands (the joints' velocity limits), the
/// settling, the torque and saturation bookkeeping, odometry at the physics rate, the fault
/// watch after every step (flipped, off the ground, sunk, run away: the first fault is kept
/// with its time), the snapshot and the extra log channels (rigid_body_channel_names()).
class RigidBodyPlant : public Plant {
 public:
  /// `name` is what --plant and the files call the plant; `odometry_geometry` is what the robot
  /// believes its r and b are. The physics steps (settling included) check `stop` and throw
  /// Interrupted when it is raised. Puts the robot at the origin (reset({})).
  RigidBodyPlant(std::string_view name, const RobotDescription& robot, const PhysicsParams& physics,
                 const DiffDriveGeometry& odometry_geometry, StopToken stop,
                 std::unique_ptr<RigidBodyEngine> engine);

  std::string_view name() const final { return name_; }
  void reset(const Pose2& pose) final;
  void apply(const WheelSpeeds& target) final;
  void advance(double dt) final;
  Pose2 pose() const final;
  Pose2 feedback_pose() const final;
  std::optional<WheelAngles> wheel_angles() const final;
  RobotSnapshot snapshot() const final;
  std::optional<std::string> fault() const final { return fault_; }
  std::vector<std::string> extra_channel_names() const final { return rigid_body_channel_names(); }
  void extra_channels(std::span<double> out) const final;

  /// Advances by exactly `steps` physics steps with the current targets.
  void step_physics(long long steps);

  /// The fault of the robot's state right now, if any (fault() keeps the first one seen after
  /// any physics step since t = 0).
  std::optional<std::string> physical_fault() const;

 protected:
  RigidBodyEngine& engine() { return *engine_; }

 private:
  struct Motor {
    std::size_t joint = 0;        // its index in the robot's joints
    double sign = 1.0;            // +1 when positive joint speed drives the robot forward
    double max_speed = 0.0;       // [rad/s], the joint's velocity limit (0: none)
    double torque_sum = 0.0;      // [N m s], forward-positive, over the current period
    double previous_angle = 0.0;  // [rad], forward-positive, for odometry
  };
  Motor& motor(Wheel wheel) { return motors_[static_cast<std::size_t>(wheel)]; }
  const Motor& motor(Wheel wheel) const { return motors_[static_cast<std::size_t>(wheel)]; }
  void start_watch();

  std::string name_;
  RobotDescription robot_;
  PhysicsParams physics_;
  StopToken stop_;
  std::unique_ptr<RigidBodyEngine> engine_;
  double step_;                  // [s], the engine's
  std::array<Motor, 2> motors_;  // by Wheel
  Odometry odometry_;
  int period_steps_ = 0;
  int saturated_steps_ = 0;  // physics steps of the period in which a motor hit its limit
  RunawayLimits runaway_;
  QuickWatchLimits quick_;
  // Faults are looked for after every physics step from t = 0 on; the first one is kept.
  bool watching_ = false;
  long long steps_since_start_ = 0;
  std::optional<std::string> fault_;
};

}  // namespace wmr
