#include "plant/sensed_plant.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wmr {

std::pair<double, double> standard_normal_pair(std::mt19937_64& source) {
  // 53 random bits each, offset by half a step so that u is in (0, 1) and log(u) is finite.
  constexpr double kStep = 1.0 / 9007199254740992.0;  // 2^-53
  const double u = (static_cast<double>(source() >> 11) + 0.5) * kStep;
  const double v = (static_cast<double>(source() >> 11) + 0.5) * kStep;
  const double radius = std::sqrt(-2.0 * std::log(u));
  const double angle = 2.0 * std::numbers::pi * v;
  return {radius * std::cos(angle), radius * std::sin(angle)};
}

double quantise_angle(double angle, int resolution) {
  if (resolution <= 0) return angle;
  const double tick = 2.0 * std::numbers::pi / resolution;
  return std::floor(angle / tick) * tick;
}

SensedPlant::SensedPlant(std::unique_ptr<Plant> plant, const SensorParams& sensors,
                         const DiffDriveGeometry& believed, bool read_encoders)
    : plant_(std::move(plant)),
      sensors_(sensors),
      read_encoders_(read_encoders),
      odometry_(believed),
      history_(static_cast<std::size_t>(sensors.latency) + 1) {}

WheelAngles SensedPlant::read_encoders() {
  const std::optional<WheelAngles> angles = plant_->wheel_angles();
  if (!angles) {
    throw std::logic_error("the " + std::string(plant_->name()) +
                           " plant has no wheel angles to read");
  }
  WheelAngles reading = *angles;
  if (sensors_.encoder_noise > 0.0) {
    const auto [right_noise, left_noise] = standard_normal_pair(noise_source_);
    reading.right += sensors_.encoder_noise * right_noise;
    reading.left += sensors_.encoder_noise * left_noise;
  }
  return {quantise_angle(reading.right, sensors_.encoder_resolution),
          quantise_angle(reading.left, sensors_.encoder_resolution)};
}

Pose2 SensedPlant::sensed_pose() const {
  return read_encoders_ ? odometry_.pose() : plant_->feedback_pose();
}

void SensedPlant::reset(const Pose2& pose) {
  plant_->reset(pose);
  // Every run draws the same noise: the generator restarts with the plant.
  noise_source_.seed(static_cast<std::uint64_t>(sensors_.seed));
  if (read_encoders_) {
    // Dead reckoning starts where the plant put the robot (a physics plant after settling).
    odometry_.reset(plant_->pose());
    last_reading_ = read_encoders();
  }
  std::fill(history_.begin(), history_.end(), sensed_pose());
  newest_ = 0;
}

void SensedPlant::advance(double dt) {
  plant_->advance(dt);
  if (read_encoders_) {
    const WheelAngles reading = read_encoders();
    odometry_.update(reading.right - last_reading_.right, reading.left - last_reading_.left);
    last_reading_ = reading;
  }
  newest_ = (newest_ + 1) % history_.size();
  history_[newest_] = sensed_pose();
}

}  // namespace wmr
