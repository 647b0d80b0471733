#include "plant/rigid_body_plant.hpp"

#include <algorithm>
#include <cmath>

#include "model/standing_pose.hpp"

namespace wmr {

std::vector<std::string> rigid_body_channel_names() {
  return {"z",
          "roll",
          "pitch",
          "omega_r_measured",
          "omega_l_measured",
          "torque_r",
          "torque_l",
          "torque_saturation",
          "slip_r",
          "slip_l",
          "lateral_speed",
          "x_odom",
          "y_odom",
          "theta_odom",
          "odom_drift",
          "chassis_speed",
          "kinetic_energy"};
}

RigidBodyPlant::RigidBodyPlant(std::string_view name, const RobotDescription& robot,
                               const PhysicsParams& physics,
                               const DiffDriveGeometry& odometry_geometry, StopToken stop,
                               std::unique_ptr<RigidBodyEngine> engine)
    : name_(name),
      robot_(robot),
      physics_(physics),
      stop_(stop),
      engine_(std::move(engine)),
      step_(engine_->step_size()),
      odometry_(odometry_geometry),
      runaway_(runaway_limits(robot, physics)) {
  const auto setup = [&](Wheel wheel, std::size_t joint_index) {
    const JointDescription& joint = robot_.joints[joint_index];
    Motor& m = motor(wheel);
    m.joint = joint_index;
    m.sign = (joint.origin.linear() * joint.axis).y() > 0.0 ? 1.0 : -1.0;
    m.max_speed = joint.max_velocity;
  };
  setup(Wheel::kLeft, robot_.drive.left_joint);
  setup(Wheel::kRight, robot_.drive.right_joint);
  reset({});
}

void RigidBodyPlant::reset(const Pose2& pose) {
  engine_->place(standing_pose(robot_, pose));
  odometry_.reset(pose);
  watching_ = false;
  steps_since_start_ = 0;
  fault_.reset();
  apply({0.0, 0.0});

  // Settle on the wheels with the motors holding still, then start the clock, the odometry
  // and the fault watch.
  step_physics(std::llround(physics_.settle_time / step_));
  odometry_.reset(this->pose());
  start_watch();
  for (Motor& m : motors_) {
    m.previous_angle = m.sign * engine_->joint_position(m.joint);
    m.torque_sum = 0.0;
  }
  period_steps_ = 0;
  saturated_steps_ = 0;
}

void RigidBodyPlant::start_watch() {
  quick_.rest_height = (engine_->root_pose() * robot_.drive.axle_midpoint).z();
  // 1e-9 (as a cosine, in metres and as a fraction of the limits) is millions of times the
  // rounding of either computation; within it of a limit, physical_fault() decides.
  constexpr double kMargin = 1e-9;
  quick_.min_up_z = std::cos(physics_.max_tilt) + kMargin;
  quick_.max_rise = physics_.max_height_change - kMargin;
  const auto squared = [](double limit) {
    const double below = limit * (1.0 - kMargin);
    return below * below;
  };
  quick_.max_speed_squared = squared(runaway_.speed);
  quick_.max_spin_squared = squared(runaway_.spin);
  watching_ = true;
}

void RigidBodyPlant::apply(const WheelSpeeds& target) {
  const auto set = [&](Wheel wheel, double speed) {
    const Motor& m = motor(wheel);
    if (m.max_speed > 0.0) speed = std::clamp(speed, -m.max_speed, m.max_speed);
    engine_->set_motor_target(wheel, m.sign * speed);
  };
  set(Wheel::kLeft, target.left);
  set(Wheel::kRight, target.right);
  period_steps_ = 0;
  saturated_steps_ = 0;
  for (Motor& m : motors_) m.torque_sum = 0.0;
}

void RigidBodyPlant::step_physics(long long steps) {
  for (long long s = 0; s < steps; ++s) {
    stop_.throw_if_stopped();
    engine_->step();
    ++period_steps_;
    if (watching_) {
      ++steps_since_start_;
      if (!fault_ && !engine_->clearly_sound(quick_)) fault_ = physical_fault();
    }
    double travel[2];  // the wheels' forward travel over the step [rad], by Wheel
    bool saturated = false;
    for (std::size_t side = 0; side < motors_.size(); ++side) {
      Motor& m = motors_[side];
      const MotorStep step = engine_->motor_step(static_cast<Wheel>(side));
      m.torque_sum += m.sign * step.impulse;
      saturated |= step.saturated;
      const double angle = m.sign * engine_->joint_position(m.joint);
      travel[side] = angle - m.previous_angle;
      m.previous_angle = angle;
    }
    saturated_steps_ += saturated;
    // Dead reckoning with the robot's believed geometry, at the encoder rate.
    odometry_.update(travel[static_cast<std::size_t>(Wheel::kRight)],
                     travel[static_cast<std::size_t>(Wheel::kLeft)]);
  }
}

void RigidBodyPlant::advance(double dt) { step_physics(std::llround(dt / step_)); }

Pose2 RigidBodyPlant::pose() const {
  const Eigen::Isometry3d root = engine_->root_pose();
  const Eigen::Vector3d r = root * robot_.drive.axle_midpoint;
  const Eigen::Matrix3d& rot = root.linear();
  return {r.x(), r.y(), std::atan2(rot(1, 0), rot(0, 0))};
}

std::optional<WheelAngles> RigidBodyPlant::wheel_angles() const {
  // The angles of the last physics step, as its odometry read them.
  return WheelAngles{motor(Wheel::kRight).previous_angle, motor(Wheel::kLeft).previous_angle};
}

Pose2 RigidBodyPlant::feedback_pose() const {
  return physics_.feedback == Feedback::kOdometry ? odometry_.pose() : pose();
}

RobotSnapshot RigidBodyPlant::snapshot() const {
  RobotSnapshot s;
  s.root = engine_->root_pose();
  s.joints.assign(robot_.joints.size(), 0.0);
  for (std::size_t j = 0; j < robot_.joints.size(); ++j) {
    if (robot_.joints[j].type != JointDescription::Type::kFixed)
      s.joints[j] = engine_->joint_position(j);
  }
  return s;
}

std::optional<std::string> RigidBodyPlant::physical_fault() const {
  const double t = static_cast<double>(steps_since_start_) * step_;  // [s]
  if (auto fault = engine_->engine_fault(t)) return fault;
  const Eigen::Isometry3d root = engine_->root_pose();
  // The chassis's up axis against the world's: the tilt whatever the heading.
  const double tilt = std::acos(std::clamp(root.linear()(2, 2), -1.0, 1.0));
  const double rise = (root * robot_.drive.axle_midpoint).z() - quick_.rest_height;
  if (auto fault = posture_fault(tilt, rise, physics_, t)) return fault;
  return runaway_fault(runaway_, engine_->chassis_com_velocity().norm(),
                       engine_->chassis_omega().norm(), t);
}

void RigidBodyPlant::extra_channels(std::span<double> out) const {
  const Eigen::Isometry3d root = engine_->root_pose();
  const Eigen::Matrix3d& rot = root.linear();
  const Eigen::Vector3d r = root * robot_.drive.axle_midpoint;
  const Eigen::Vector3d forward = Eigen::Vector3d(rot(0, 0), rot(1, 0), 0.0).normalized();
  const Eigen::Vector3d left{-forward.y(), forward.x(), 0.0};
  const auto wheel = [&](Wheel side) {
    const Motor& m = motor(side);
    const double speed = m.sign * engine_->joint_velocity(m.joint);
    const Eigen::Vector3d centre = root * robot_.joints[m.joint].origin.translation();
    // Slip [m/s]: how much faster the tread turns than the wheel centre moves forward.
    const double slip =
        robot_.drive.wheel_radius * speed - engine_->point_velocity(centre).dot(forward);
    const double torque = period_steps_ ? m.torque_sum / (period_steps_ * step_) : 0.0;
    return std::array<double, 3>{speed, torque, slip};
  };
  const auto right_wheel = wheel(Wheel::kRight);
  const auto left_wheel = wheel(Wheel::kLeft);
  const Pose2 truth = pose();
  const Pose2& odometry = odometry_.pose();
  const double values[] = {
      r.z(),
      std::atan2(rot(2, 1), rot(2, 2)),
      std::asin(std::clamp(-rot(2, 0), -1.0, 1.0)),
      right_wheel[0],
      left_wheel[0],
      right_wheel[1],
      left_wheel[1],
      period_steps_ ? static_cast<double>(saturated_steps_) / period_steps_ : 0.0,
      right_wheel[2],
      left_wheel[2],
      engine_->point_velocity(r).dot(left),
      odometry.x,
      odometry.y,
      odometry.theta,
      std::hypot(odometry.x - truth.x, odometry.y - truth.y),
      engine_->point_velocity(engine_->chassis_com()).norm(),
      engine_->kinetic_energy()};
  std::copy(std::begin(values), std::end(values), out.begin());
}

}  // namespace wmr
