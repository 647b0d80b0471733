#include "plant/spin_slide_oracle.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "plant/open_loop.hpp"

namespace wmr::test {

namespace {

using Vector7d = Eigen::Matrix<double, 7, 1>;
using Matrix7d = Eigen::Matrix<double, 7, 7>;

// What the balances need of the robot, read from its description.
struct Parts {
  const RobotDescription* robot = nullptr;
  std::size_t swivel_joint = 0;         // the caster's vertical joint
  std::size_t caster_wheel_link = 0;    // the link with the caster's sphere
  std::vector<bool> turns_with_swivel;  // per link
  double wheel_radius = 0.0;            // [m]
  double caster_radius = 0.0;           // [m]
};

Parts parts_of(const RobotDescription& robot) {
  Parts parts;
  parts.robot = &robot;
  parts.wheel_radius = robot.drive.wheel_radius;
  bool found = false;
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    if (j == robot.drive.left_joint || j == robot.drive.right_joint) continue;
    const Eigen::Vector3d axis = robot.rest_pose(j + 1).linear() * robot.joints[j].axis;
    if (std::abs(axis.z()) > 0.999 && robot.joints[j].type != JointDescription::Type::kFixed) {
      parts.swivel_joint = j;
      found = true;
    }
  }
  if (!found) throw std::runtime_error("the oracle needs a robot with a swivel caster");
  parts.turns_with_swivel.assign(robot.links.size(), false);
  parts.turns_with_swivel[parts.swivel_joint + 1] = true;
  for (std::size_t i = parts.swivel_joint + 2; i < robot.links.size(); ++i) {
    parts.turns_with_swivel[i] = parts.turns_with_swivel[robot.parent_of(i)];
  }
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    if (!parts.turns_with_swivel[i]) continue;
    for (const ShapeDescription& shape : robot.links[i].collisions) {
      if (shape.kind == ShapeDescription::Kind::kSphere) {
        parts.caster_wheel_link = i;
        parts.caster_radius = shape.radius;
      }
    }
  }
  if (!(parts.caster_radius > 0))
    throw std::runtime_error("the oracle needs a sphere caster wheel");
  return parts;
}

// The chassis frame's velocity field: (u - r y, v + r x, 0), and its centripetal acceleration.
struct Motion {
  double u, v, r;
  Eigen::Vector3d velocity(const Eigen::Vector3d& p) const {
    return {u - r * p.y(), v + r * p.x(), 0.0};
  }
  Eigen::Vector3d acceleration(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d w = velocity(p);
    return {-r * w.y(), r * w.x(), 0.0};
  }
};

// The seven residuals: the three force and three moment balances about R, and the caster
// wheel's sideslip.
Vector7d residuals(const Parts& parts, const Vector7d& x, double friction, double omega_left,
                   double omega_right, double gravity) {
  const RobotDescription& robot = *parts.robot;
  const Motion motion{x[0], x[1], x[2]};
  const double loads[3] = {x[3], x[4], x[5]};  // left, right, caster [N]
  std::vector<double> angles(robot.joints.size(), 0.0);
  angles[parts.swivel_joint] = x[6];
  const std::vector<Eigen::Isometry3d> poses =
      robot.link_poses(Eigen::Isometry3d::Identity(), angles);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();

  // Inertia and weight, link by link; the gyroscopic moment of each spinning wheel.
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // external minus inertial [N]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // about R [N m]
  const Eigen::Vector3d pivot = poses[parts.swivel_joint + 1].translation();
  double swivel_moment = 0.0;  // the fork's inertia about the pivot's vertical axis [N m]
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const LinkDescription& link = robot.links[i];
    const Eigen::Vector3d com = poses[i] * link.inertial_origin.translation();
    const Eigen::Vector3d inertial = link.mass * motion.acceleration(com);
    const Eigen::Vector3d weight = -link.mass * gravity * up;
    force += weight - inertial;
    moment += com.cross(weight - inertial);
    if (parts.turns_with_swivel[i]) swivel_moment += (com - pivot).cross(inertial).z();
  }
  const auto spin = [&](std::size_t joint, double rate) {
    const std::size_t link = joint + 1;
    const Eigen::Vector3d axis = poses[link].linear() * robot.joints[joint].axis;
    const Eigen::Matrix3d inertia =
        poses[link].linear() * robot.links[link].inertia * poses[link].linear().transpose();
    // d/dt of the spin's angular momentum as the chassis turns at r about z.
    moment -= motion.r * up.cross(inertia * axis * rate);
  };
  spin(robot.drive.left_joint, omega_left);
  spin(robot.drive.right_joint, omega_right);

  // The drive wheels: friction x load against the contact's slip.
  const std::size_t wheel_joints[2] = {robot.drive.left_joint, robot.drive.right_joint};
  const double wheel_rates[2] = {omega_left, omega_right};
  for (int w = 0; w < 2; ++w) {
    const std::size_t link = wheel_joints[w] + 1;
    const Eigen::Vector3d centre = poses[link].translation();
    const Eigen::Vector3d contact = centre - parts.wheel_radius * up;
    const Eigen::Vector3d axis = poses[link].linear() * robot.joints[wheel_joints[w]].axis;
    const Eigen::Vector3d slip =
        motion.velocity(contact) + wheel_rates[w] * axis.cross(contact - centre);
    const Eigen::Vector3d contact_force =
        loads[w] * up - friction * loads[w] * slip / std::max(slip.norm(), 1e-300);
    force += contact_force;
    moment += contact.cross(contact_force);
  }

  // The caster wheel rolls: along its axle it takes only the force that turns the fork.
  const Eigen::Vector3d caster_centre =
      poses[parts.caster_wheel_link] *
      robot.links[parts.caster_wheel_link].collisions.front().origin.translation();
  const Eigen::Vector3d caster_contact = caster_centre - parts.caster_radius * up;
  const std::size_t caster_joint = parts.caster_wheel_link - 1;
  Eigen::Vector3d caster_axle =
      poses[parts.caster_wheel_link].linear() * robot.joints[caster_joint].axis;
  caster_axle.z() = 0.0;
  caster_axle.normalize();
  const double lever = (caster_contact - pivot).cross(caster_axle).z();
  const double lateral = swivel_moment / lever;  // [N], along the axle
  const double caster_spin =
      -motion.velocity(caster_contact).dot(up.cross(caster_axle)) /
      (caster_axle.cross(-parts.caster_radius * up)).dot(up.cross(caster_axle));
  spin(caster_joint, caster_spin);
  const Eigen::Vector3d caster_force = loads[2] * up + lateral * caster_axle;
  force += caster_force;
  moment += caster_contact.cross(caster_force);

  Vector7d f;
  f << force, moment, motion.velocity(caster_contact).dot(caster_axle);
  return f;
}

}  // namespace

double SpinSlide::radius() const {
  return std::hypot(forward_speed, lateral_speed) / std::abs(yaw_rate);
}

SpinSlide coulomb_spin_slide(const RobotDescription& robot, double friction, double omega_left,
                             double omega_right, double gravity) {
  const Parts parts = parts_of(robot);
  const double rho = parts.wheel_radius;
  const double b = robot.drive.track_width;
  // From half the rolling robot's motion, so that both wheels start sliding; the caster
  // trailing behind its pivot's velocity; the weight in thirds.
  Vector7d x;
  const double u = 0.25 * rho * (omega_left + omega_right);
  const double r = 0.5 * rho * (omega_right - omega_left) / b;
  const double third = robot.total_mass() * gravity / 3.0;
  x << u, 0.0, r, third, third, third, 0.0;
  {
    const Eigen::Vector3d pivot = robot.rest_pose(parts.swivel_joint + 1).translation();
    const Eigen::Vector3d velocity = Motion{u, 0.0, r}.velocity(pivot);
    x[6] = std::atan2(velocity.y(), velocity.x());
  }
  const auto f = [&](const Vector7d& at) {
    return residuals(parts, at, friction, omega_left, omega_right, gravity);
  };
  constexpr int kMaxIterations = 200;
  constexpr double kTolerance = 1e-10;
  Vector7d value = f(x);
  for (int iteration = 0;
       iteration < kMaxIterations && value.lpNorm<Eigen::Infinity>() > kTolerance; ++iteration) {
    Matrix7d jacobian;
    for (int k = 0; k < 7; ++k) {
      const double h = 1e-7 * std::max(1.0, std::abs(x[k]));
      Vector7d up = x, down = x;
      up[k] += h;
      down[k] -= h;
      jacobian.col(k) = (f(up) - f(down)) / (2 * h);
    }
    const Vector7d step = jacobian.fullPivLu().solve(-value);
    // Damped: halve the step until the residual falls.
    double scale = 1.0;
    for (int halving = 0; halving < 30; ++halving, scale *= 0.5) {
      const Vector7d trial = f(x + scale * step);
      if (trial.norm() < value.norm()) break;
    }
    x += scale * step;
    value = f(x);
  }
  if (!(value.lpNorm<Eigen::Infinity>() <= kTolerance)) {
    throw std::runtime_error("the spin-slide oracle did not converge");
  }
  SpinSlide s;
  s.forward_speed = x[0];
  s.lateral_speed = x[1];
  s.yaw_rate = x[2];
  s.left_load = x[3];
  s.right_load = x[4];
  s.caster_load = x[5];
  s.caster_angle = x[6];
  s.residual = value.lpNorm<Eigen::Infinity>();
  return s;
}

void expect_steady_spin_slides(Plant& plant, double friction, double yaw_tolerance,
                               double radius_tolerance) {
  for (const auto& [left, right] : kSpinSlideWheelSpeeds) {
    const SpinSlide exact = coulomb_spin_slide(shipped_robot(), friction, left, right);
    const SteadyTurn turn = steady_turn(plant, {right, left}, 8.0, 4.0);
    EXPECT_NEAR(turn.yaw_rate / exact.yaw_rate, 1.0, yaw_tolerance)
        << plant.name() << ", " << friction << " (" << left << ", " << right
        << "): " << turn.yaw_rate << " against " << exact.yaw_rate;
    EXPECT_NEAR(turn.circle.radius / exact.radius(), 1.0, radius_tolerance)
        << plant.name() << ", " << friction << " (" << left << ", " << right
        << "): " << turn.circle.radius << " against " << exact.radius();
  }
}

}  // namespace wmr::test
