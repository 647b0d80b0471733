#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"
#include "plant/odometry.hpp"
#include "plant/plant.hpp"
#include "plant/sensor_params.hpp"

namespace wmr {

/// A plant seen through sensors (SensorParams): the robot is the wrapped plant's, only the
/// pose fed back to the controller changes. With `read_encoders`, that pose is dead reckoning
/// with the `believed` geometry over the wheel angles read once per controller period, each
/// reading noisy then quantised; otherwise it is the wrapped plant's own feedback (the truth,
/// or a physics plant's odometry). Latency then hands the controller the pose of
/// `sensors.latency` periods before (the first one until there are that many).
class SensedPlant final : public Plant {
 public:
  SensedPlant(std::unique_ptr<Plant> plant, const SensorParams& sensors,
              const DiffDriveGeometry& believed, bool read_encoders);

  std::string_view name() const override { return plant_->name(); }
  void reset(const Pose2& pose) override;
  void apply(const WheelSpeeds& target) override { plant_->apply(target); }
  void advance(double dt) override;
  Pose2 pose() const override { return plant_->pose(); }
  Pose2 feedback_pose() const override { return history_[(newest_ + 1) % history_.size()]; }
  std::optional<WheelAngles> wheel_angles() const override { return plant_->wheel_angles(); }
  RobotSnapshot snapshot() const override { return plant_->snapshot(); }
  std::optional<std::string> fault() const override { return plant_->fault(); }
  std::vector<std::string> extra_channel_names() const override {
    return plant_->extra_channel_names();
  }
  void extra_channels(std::span<double> out) const override { plant_->extra_channels(out); }

  /// What the encoders read now [rad]: the wheels' angles, noisy, then quantised.
  WheelAngles read_encoders();

 private:
  // The pose the sensors give now, before the latency.
  Pose2 sensed_pose() const;

  std::unique_ptr<Plant> plant_;
  SensorParams sensors_;
  bool read_encoders_;
  Odometry odometry_;
  std::mt19937_64 noise_source_;  // its sequence is fixed by the standard, unlike distributions'
  WheelAngles last_reading_;      // [rad]
  std::vector<Pose2> history_;    // the last latency + 1 sensed poses, a ring
  std::size_t newest_ = 0;        // where in history_ the latest one is
};

/// A pair of independent standard normal numbers from two draws of `source`, by Box-Muller:
/// the same numbers on every standard library, where std::normal_distribution is not.
std::pair<double, double> standard_normal_pair(std::mt19937_64& source);

/// The reading of an encoder of `resolution` ticks per revolution (0: exact) at `angle` [rad]:
/// the angle of the last tick passed, as a counter gives it.
double quantise_angle(double angle, int resolution);

}  // namespace wmr
