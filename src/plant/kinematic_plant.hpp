#pragma once

#include "core/types.hpp"
#include "model/robot_description.hpp"
#include "plant/plant.hpp"

namespace wmr {

/// The ideal unicycle of the paper's eq. (3): the wheels turn at exactly the commanded speed
/// and roll without slipping, so the pose follows the exact arc of each held twist.
///
/// Given the robot's model, it also keeps the wheel angles, so that its snapshot can be drawn
/// as that robot (the caster stays straight).
class KinematicPlant final : public Plant {
 public:
  explicit KinematicPlant(const DiffDriveGeometry& geometry,
                          const RobotDescription* model = nullptr)
      : geometry_(geometry), model_(model) {}

  std::string_view name() const override { return "kinematic"; }
  void reset(const Pose2& pose) override;
  void apply(const WheelSpeeds& target) override { wheels_ = target; }
  void advance(double dt) override;
  Pose2 pose() const override { return pose_; }
  RobotSnapshot snapshot() const override;

 private:
  DiffDriveGeometry geometry_;
  const RobotDescription* model_;  // may be null
  Pose2 pose_;
  WheelSpeeds wheels_;        // [rad/s]
  double left_angle_ = 0.0;   // [rad]
  double right_angle_ = 0.0;  // [rad]
};

}  // namespace wmr
