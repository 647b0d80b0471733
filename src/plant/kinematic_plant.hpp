#pragma once

#include "core/types.hpp"
#include "plant/plant.hpp"

namespace wmr {

/// The ideal unicycle of the paper's eq. (3): the wheels turn at exactly the commanded speed
/// and roll without slipping, so the pose follows the exact arc of each held twist.
class KinematicPlant final : public Plant {
 public:
  explicit KinematicPlant(const DiffDriveGeometry& geometry) : geometry_(geometry) {}

  std::string_view name() const override { return "kinematic"; }
  void reset(const Pose2& pose) override;
  void apply(const WheelSpeeds& target) override { wheels_ = target; }
  void advance(double dt) override;
  Pose2 pose() const override { return pose_; }

 private:
  DiffDriveGeometry geometry_;
  Pose2 pose_;
  WheelSpeeds wheels_;  // [rad/s]
};

}  // namespace wmr
