#pragma once

#include "core/stop.hpp"
#include "core/types.hpp"
#include "model/robot_description.hpp"
#include "plant/physics_params.hpp"
#include "plant/registry.hpp"
#include "plant/rigid_body_plant.hpp"

namespace wmr {

/// The robot of a URDF as a Bullet multibody (float64): a floating chassis, motorised wheel
/// joints whose btMultiBodyJointMotor tracks the held wheel-speed target with at most the
/// joint's effort, passive caster joints, and a static ground plane.
///
/// Contacts become solver rows through WheelContactSolver: by default each wheel's friction rows
/// follow its rolling direction and axle, and every row starts from the last step's impulse
/// (PhysicsParams::contact_frame, PhysicsParams::warm_start).
///
/// The physics steps at PhysicsParams::dt inside each advance(). The wheel commands, settling,
/// odometry, fault watch and log channels are RigidBodyPlant's, shared with the MuJoCo plant.
class BulletPlant final : public RigidBodyPlant {
 public:
  /// `odometry_geometry` is what the robot believes its r and b are (the controller's). The
  /// physics steps (settling included) check `stop` and throw Interrupted when it is raised.
  BulletPlant(const RobotDescription& robot, const PhysicsParams& physics,
              const DiffDriveGeometry& odometry_geometry, StopToken stop = {});

  /// The benchmark baseline: `steps` physics steps of this model as Bullet's stepSimulation
  /// and the passive joints' damping torques make them (the same physics as step_physics),
  /// without the plant's bookkeeping of torques, odometry and faults. Leaves the plant's own
  /// state (odometry, counters) stale; reset() before using it as a plant again.
  void step_bullet_only(long long steps);
};

/// Adds the Bullet plant, "bullet".
void register_bullet_plant(PlantRegistry& registry);

}  // namespace wmr
