#include "plant/kinematic_plant.hpp"

#include <cmath>

#include "core/diff_drive.hpp"

namespace wmr {

void KinematicPlant::reset(const Pose2& pose) {
  pose_ = pose;
  wheels_ = {};
  left_angle_ = right_angle_ = 0.0;
  time_ = 0.0;
  fault_.reset();
}

void KinematicPlant::apply(const WheelSpeeds& target) {
  wheels_ = target;
  if (runaway_ && !fault_) {
    const Twist twist = wheels_to_twist(geometry_, wheels_);
    fault_ = runaway_fault(*runaway_, std::abs(twist.linear), std::abs(twist.angular), time_);
  }
}

void KinematicPlant::advance(double dt) {
  time_ += dt;
  pose_ = integrate_unicycle(pose_, wheels_to_twist(geometry_, wheels_), dt);
  left_angle_ += wheels_.left * dt;
  right_angle_ += wheels_.right * dt;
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

}  // namespace wmr
