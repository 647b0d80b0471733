#pragma once

#include <memory>

#include "core/stop.hpp"
#include "core/types.hpp"
#include "model/robot_description.hpp"
#include "plant/physics_params.hpp"
#include "plant/plant.hpp"
#include "plant/registry.hpp"

namespace wmr {

/// The robot of a URDF as a Bullet multibody (float64): a floating chassis, motorised wheel
/// joints whose btMultiBodyJointMotor tracks the held wheel-speed target with at most the
/// joint's effort, passive caster joints, and a static ground plane.
///
/// Contacts become solver rows through WheelContactSolver: by default each wheel's friction rows
/// follow its rolling direction and axle, and every row starts from the last step's impulse
/// (PhysicsParams::contact_frame, PhysicsParams::warm_start).
///
/// The physics steps at PhysicsParams::dt inside each advance(). Extra log channels: the
/// chassis height and tilt, measured wheel speeds, mean motor torques over the last period,
/// the share of its physics steps in which a motor was at its torque limit, each wheel's slip,
/// the sideways speed of R, and the odometry pose with its drift from the truth.
///
/// fault() reports a robot that has flipped, left the ground or sunk into it, or run away, by
/// the limits of PhysicsParams: checked after every physics step from t = 0, the first fault
/// is kept, with the time it was first seen.
class BulletPlant final : public Plant {
 public:
  /// `odometry_geometry` is what the robot believes its r and b are (the controller's). The
  /// physics steps (settling included) check `stop` and throw Interrupted when it is raised.
  BulletPlant(const RobotDescription& robot, const PhysicsParams& physics,
              const DiffDriveGeometry& odometry_geometry, StopToken stop = {});
  ~BulletPlant() override;
  BulletPlant(const BulletPlant&) = delete;
  BulletPlant& operator=(const BulletPlant&) = delete;

  std::string_view name() const override { return "bullet"; }
  void reset(const Pose2& pose) override;
  void apply(const WheelSpeeds& target) override;
  void advance(double dt) override;
  Pose2 pose() const override;
  Pose2 feedback_pose() const override;
  std::optional<WheelAngles> wheel_angles() const override;
  RobotSnapshot snapshot() const override;
  std::optional<std::string> fault() const override;
  std::vector<std::string> extra_channel_names() const override;
  void extra_channels(std::span<double> out) const override;

  /// Advances by exactly `steps` physics steps with the current targets.
  void step_physics(long long steps);

  /// The fault of the robot's state right now, if any (fault() keeps the first one seen
  /// after any physics step since t = 0).
  std::optional<std::string> physical_fault() const;

  /// The benchmark baseline: `steps` physics steps of this model as Bullet's stepSimulation
  /// and the passive joints' damping torques make them (the same physics as step_physics),
  /// without the plant's bookkeeping of torques, odometry and faults. Leaves the plant's own
  /// state (odometry, counters) stale; reset() before using it as a plant again.
  void step_bullet_only(long long steps);

 private:
  struct World;
  std::unique_ptr<World> world_;
  RobotDescription robot_;
  PhysicsParams physics_;
  DiffDriveGeometry odometry_geometry_;
  StopToken stop_;
};

/// Adds the Bullet plant, "bullet".
void register_bullet_plant(PlantRegistry& registry);

}  // namespace wmr
