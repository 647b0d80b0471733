#include "plant/dynamic_unicycle/dynamic_unicycle_plant.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <tuple>

#include "plant/dynamic_unicycle/dynamic_unicycle_params.hpp"
#include "plant/physics_params.hpp"
#include "plant/plant.hpp"

namespace wmr {

namespace {

// The state a sub-step integrates: the pose, and the speed v [m/s] and yaw rate w [rad/s].
using State = std::array<double, 5>;  // x, y, theta, v, w

// A rigid body that rolls without side slip, pushed at each wheel by a force
// F = clamp(k (r w_target - u), -F_max, F_max), u being that wheel's ground speed:
//   m v' = F_r + F_l,   J w' = (b / 2) (F_r - F_l).
// Unsaturated, v and w approach their targets with the time constants m / 2k and 2 J / (k b^2).
class DynamicUnicyclePlant final : public Plant {
 public:
  DynamicUnicyclePlant(const RobotDescription& model, const DiffDriveGeometry& geometry,
                       const DynamicUnicycleParams& params, double max_force)
      : model_(model), geometry_(geometry), params_(params), max_force_(max_force) {}

  std::string_view name() const override { return "dynamic_unicycle"; }

  void reset(const Pose2& pose) override {
    state_ = {pose.x, pose.y, pose.theta, 0.0, 0.0};
    target_ = {};
    right_angle_ = left_angle_ = 0.0;
  }

  void apply(const WheelSpeeds& target) override { target_ = target; }

  void advance(double dt) override {
    // Classic RK4 at sub-steps of at most kSubstep: the servo's time constant is tens of ms.
    constexpr double kSubstep = 1e-3;  // [s]
    constexpr double kMaxSubsteps = 1e5;
    const double substeps = std::clamp(std::ceil(dt / kSubstep), 1.0, kMaxSubsteps);
    const double h = dt / substeps;
    for (int i = 0; i < static_cast<int>(substeps); ++i) {
      const State k1 = rates(state_);
      const State k2 = rates(along(state_, k1, h / 2));
      const State k3 = rates(along(state_, k2, h / 2));
      const State k4 = rates(along(state_, k3, h));
      const double v0 = state_[3];
      const double w0 = state_[4];
      for (std::size_t j = 0; j < state_.size(); ++j) {
        state_[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
      }
      // The wheels turn with the ground under them (no slip): trapezoidal in v and w.
      const double half_track = geometry_.track_width / 2;
      const double mean_v = (v0 + state_[3]) / 2;
      const double mean_w = (w0 + state_[4]) / 2;
      right_angle_ += (mean_v + half_track * mean_w) / geometry_.wheel_radius * h;
      left_angle_ += (mean_v - half_track * mean_w) / geometry_.wheel_radius * h;
    }
  }

  Pose2 pose() const override { return {state_[0], state_[1], state_[2]}; }

  std::optional<WheelAngles> wheel_angles() const override {
    return WheelAngles{right_angle_, left_angle_};
  }

  RobotSnapshot snapshot() const override {
    // R rides at wheel-axis height; the model's root sits where the axle midpoint puts it.
    RobotSnapshot s;
    s.root = Eigen::Translation3d(state_[0], state_[1], geometry_.wheel_radius) *
             Eigen::AngleAxisd(state_[2], Eigen::Vector3d::UnitZ()) *
             Eigen::Translation3d(-model_.drive.axle_midpoint);
    s.joints.assign(model_.joints.size(), 0.0);
    s.joints[model_.drive.left_joint] = left_angle_;
    s.joints[model_.drive.right_joint] = right_angle_;
    return s;
  }

  std::vector<std::string> extra_channel_names() const override { return {"speed", "yaw_rate"}; }
  void extra_channels(std::span<double> out) const override {
    out[0] = state_[3];
    out[1] = state_[4];
  }

 private:
  State rates(const State& s) const {
    const double half_track = geometry_.track_width / 2;
    const auto force = [&](double target, double ground_speed) {
      return std::clamp(params_.servo_gain * (geometry_.wheel_radius * target - ground_speed),
                        -max_force_, max_force_);
    };
    const double right = force(target_.right, s[3] + half_track * s[4]);
    const double left = force(target_.left, s[3] - half_track * s[4]);
    return {s[3] * std::cos(s[2]), s[3] * std::sin(s[2]), s[4], (right + left) / params_.mass,
            half_track * (right - left) / params_.yaw_inertia};
  }

  static State along(const State& s, const State& rate, double h) {
    State out = s;
    for (std::size_t j = 0; j < out.size(); ++j) out[j] += h * rate[j];
    return out;
  }

  const RobotDescription& model_;  // the registry's caller keeps it alive for the plant
  DiffDriveGeometry geometry_;
  DynamicUnicycleParams params_;
  double max_force_;  // [N], each wheel's
  State state_{};
  WheelSpeeds target_;        // [rad/s]
  double right_angle_ = 0.0;  // [rad]
  double left_angle_ = 0.0;   // [rad]
};

}  // namespace

void register_dynamic_unicycle_plant(PlantRegistry& registry) {
  registry.add({"dynamic_unicycle", false, [] { return std::string(); },
                [](const PlantSetup& setup) -> std::unique_ptr<Plant> {
                  const RobotDescription& model = *setup.model;
                  const double effort = drive_wheel_effort(model, setup.physics);  // [N m]
                  return std::make_unique<DynamicUnicyclePlant>(
                      model, setup.geometry, std::get<DynamicUnicycleParams>(setup.settings),
                      effort / setup.geometry.wheel_radius);
                }});
}

}  // namespace wmr
