#pragma once

#include "core/types.hpp"
#include "model/robot_description.hpp"
#include "plant/plant.hpp"
#include "plant/registry.hpp"
#include "plant/runaway.hpp"

namespace wmr {

/// The ideal unicycle of the paper's eq. (3): the wheels turn at exactly the commanded speed
/// and roll without slipping, so the pose follows the exact arc of each held twist.
///
/// Given the robot's model, it also keeps the wheel angles, so that its snapshot can be drawn
/// as that robot (the caster stays straight). Given runaway limits, fault() reports a
/// command past them, as the physics plants do, so an unstable gain stops the run here too.
///
/// Given a motor time constant tau, each wheel instead follows its command with a first-order
/// lag, w' = (w_target - w) / tau: the ideal unicycle with a drive's delay, to compare with
/// the physics engines. Its wheel speeds and heading then stay exact; the position is
/// integrated in sub-steps of at most tau / 10.
class KinematicPlant final : public Plant {
 public:
  explicit KinematicPlant(const DiffDriveGeometry& geometry,
                          const RobotDescription* model = nullptr,
                          std::optional<RunawayLimits> runaway = std::nullopt,
                          std::optional<double> motor_time_constant = std::nullopt)
      : geometry_(geometry),
        model_(model),
        runaway_(runaway),
        motor_time_constant_(motor_time_constant) {}

  std::string_view name() const override { return "kinematic"; }
  void reset(const Pose2& pose) override;
  void apply(const WheelSpeeds& target) override;
  void advance(double dt) override;
  /// The wheels' speeds now [rad/s]: the commanded ones, unless they lag behind them.
  WheelSpeeds wheel_speeds() const { return wheels_; }
  Pose2 pose() const override { return pose_; }
  std::optional<WheelAngles> wheel_angles() const override {
    return WheelAngles{right_angle_, left_angle_};
  }
  RobotSnapshot snapshot() const override;
  std::optional<std::string> fault() const override { return fault_; }

 private:
  DiffDriveGeometry geometry_;
  const RobotDescription* model_;  // may be null
  std::optional<RunawayLimits> runaway_;
  std::optional<double> motor_time_constant_;  // [s]
  Pose2 pose_;
  double time_ = 0.0;                 // [s] since reset
  std::optional<std::string> fault_;  // the first one seen
  WheelSpeeds target_;                // [rad/s], as commanded
  WheelSpeeds wheels_;                // [rad/s], as turning: the target, unless they lag
  double left_angle_ = 0.0;           // [rad]
  double right_angle_ = 0.0;          // [rad]
};

/// Adds the ideal kinematic unicycle, "kinematic".
void register_kinematic_plant(PlantRegistry& registry);

}  // namespace wmr
