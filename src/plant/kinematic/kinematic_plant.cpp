#include "plant/kinematic/kinematic_plant.hpp"

#include <algorithm>
#include <cmath>

#include "core/diff_drive.hpp"

namespace wmr {

void KinematicPlant::reset(const Pose2& pose) {
  pose_ = pose;
  wheels_ = target_ = {};
  left_angle_ = right_angle_ = 0.0;
  time_ = 0.0;
  fault_.reset();
}

void KinematicPlant::apply(const WheelSpeeds& target) {
  target_ = target;
  if (!motor_time_constant_) wheels_ = target;
  if (runaway_ && !fault_) {
    const Twist twist = wheels_to_twist(geometry_, target);
    fault_ = runaway_fault(*runaway_, std::abs(twist.linear), std::abs(twist.angular), time_);
  }
}

void KinematicPlant::advance(double dt) {
  time_ += dt;
  if (!motor_time_constant_) {
    pose_ = integrate_unicycle(pose_, wheels_to_twist(geometry_, wheels_), dt);
    left_angle_ += wheels_.left * dt;
    right_angle_ += wheels_.right * dt;
    return;
  }
  const double tau = *motor_time_constant_;
  // At most tau / 10 a sub-step, and at most kMaxLagSubsteps of them (tau's range keeps the
  // bound from mattering at any controller period the scenario allows).
  constexpr double kMaxLagSubsteps = 1000.0;
  const double substeps = std::clamp(std::ceil(10.0 * dt / tau), 1.0, kMaxLagSubsteps);
  const double h = dt / substeps;
  const double decay = std::exp(-h / tau);
  // Over a sub-step, a lagging speed w approaches its target c as c + (w - c) e^(-t/tau); its
  // mean over the sub-step is c + (w - c) (tau / h) (1 - e^(-h/tau)), exactly.
  // Written in h / tau, which is small and finite for any tau: tau / h alone overflows for a
  // tau near the largest double and made the pose NaN.
  const double step_over_tau = h / tau;
  constexpr double kSeriesBelow = 1e-8;  // where 1 - x / 2 is (1 - e^-x) / x to the last bit
  const double mean_factor = step_over_tau < kSeriesBelow
                                 ? 1.0 - 0.5 * step_over_tau
                                 : -std::expm1(-step_over_tau) / step_over_tau;
  for (int i = 0; i < static_cast<int>(substeps); ++i) {
    const WheelSpeeds mean{target_.right + (wheels_.right - target_.right) * mean_factor,
                           target_.left + (wheels_.left - target_.left) * mean_factor};
    pose_ = integrate_unicycle(pose_, wheels_to_twist(geometry_, mean), h);
    left_angle_ += mean.left * h;
    right_angle_ += mean.right * h;
    wheels_ = {target_.right + (wheels_.right - target_.right) * decay,
               target_.left + (wheels_.left - target_.left) * decay};
  }
}

RobotSnapshot KinematicPlant::snapshot() const {
  RobotSnapshot s;
  // R rides at wheel-axis height, one wheel radius above the ground.
  const Eigen::Vector3d axle = model_ ? model_->drive.axle_midpoint : Eigen::Vector3d::Zero();
  s.root = Eigen::Translation3d(pose_.x, pose_.y, geometry_.wheel_radius) *
           Eigen::AngleAxisd(pose_.theta, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(-axle);
  if (model_) {
    s.joints.assign(model_->joints.size(), 0.0);
    s.joints[model_->drive.left_joint] = left_angle_;
    s.joints[model_->drive.right_joint] = right_angle_;
  }
  return s;
}

void register_kinematic_plant(PlantRegistry& registry) {
  registry.add({"kinematic", false, [] { return std::string(); },
                [](const PlantSetup& setup) -> std::unique_ptr<Plant> {
                  // The ideal robot has the model's true geometry; the controller may believe
                  // otherwise.
                  return std::make_unique<KinematicPlant>(
                      setup.geometry, setup.model, runaway_limits(*setup.model, setup.physics),
                      setup.motor_time_constant);
                }});
}

}  // namespace wmr
