#pragma once

#include "core/stop.hpp"
#include "core/types.hpp"
#include "model/robot_description.hpp"
#include "plant/mujoco/mujoco_params.hpp"
#include "plant/physics_params.hpp"
#include "plant/registry.hpp"
#include "plant/rigid_body_plant.hpp"

namespace wmr {

/// The robot of a URDF in MuJoCo, a second physics engine beside Bullet: the same robot (built
/// in memory as MJCF from the same RobotDescription, plant/mujoco/mjcf.hpp), the same settling,
/// feedback, fault checks and extra log channels as BulletPlant (RigidBodyPlant's), so that a
/// difference between the two plants' logs is an engine's artifact, not the robot's.
///
/// MuJoCo steps at MujocoParams::timestep inside each advance(). The drive wheels' motors follow
/// the law the Bullet plant's do (physics.motor, MotorLaw): MuJoCo velocity actuators of the
/// servo's gain, their force range moved each step along the DC line where there is one.
class MujocoPlant final : public RigidBodyPlant {
 public:
  /// Builds the MuJoCo model; throws InputError naming the URDF when MuJoCo refuses it.
  /// `odometry_geometry` is what the robot believes its r and b are (the controller's). The
  /// physics steps (settling included) check `stop` and throw Interrupted when it is raised.
  MujocoPlant(const RobotDescription& robot, const PhysicsParams& physics,
              const MujocoParams& mujoco, const DiffDriveGeometry& odometry_geometry,
              StopToken stop = {});

  /// The benchmark baseline: `steps` bare calls of mj_step on this model, without the plant's
  /// torque, odometry and fault bookkeeping. Leaves the plant's own state stale; reset()
  /// before using it as a plant again.
  void step_mujoco_only(long long steps);
};

/// The MuJoCo library's version, "MuJoCo 2.2.2".
std::string mujoco_engine_version();

/// Adds the MuJoCo plant, "mujoco".
void register_mujoco_plant(PlantRegistry& registry);

}  // namespace wmr
