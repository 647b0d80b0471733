#include "model/static_load.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include "model/standing_pose.hpp"

namespace wmr {
namespace {

/// [m]: a shape whose lowest point is this close to the lowest shape that is not a drive wheel
/// stands on the ground with it. URDFs put supports meant to touch at one height to well within
/// this, and the engines' contacts sink about as far (MuJoCo's about 0.1 mm).
constexpr double kSupportHeightTolerance = 1e-4;

struct Support {
  Eigen::Vector2d place;  // [m], where it touches, from the axle's midpoint in the chassis frame
  bool drive_wheel = false;
  std::size_t link = 0;  // of a drive wheel
};

/// The supports of `robot` at rest: the two drive wheels under their centres, and every other
/// collision shape that reaches as low as the lowest of them, under the shape's centre (a
/// caster wheel, a ball, a skid).
std::vector<Support> supports_at_rest(const RobotDescription& robot) {
  const Eigen::Vector3d axle = robot.drive.axle_midpoint;
  const auto flat = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector2d(p.x() - axle.x(), p.y() - axle.y());
  };
  std::vector<Support> supports;
  struct Candidate {
    Eigen::Vector2d place;
    double height;  // [m], of its lowest point
  };
  std::vector<Candidate> others;
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const Eigen::Isometry3d pose = robot.rest_pose(i);
    if (i == robot.drive.left_joint + 1 || i == robot.drive.right_joint + 1) {
      supports.push_back({flat(pose.translation()), true, i});
      continue;
    }
    for (const ShapeDescription& shape : robot.links[i].collisions) {
      const Eigen::Isometry3d placed = pose * shape.origin;
      others.push_back({flat(placed.translation()), lowest_point(shape, placed)});
    }
  }
  if (others.empty()) return supports;
  const double lowest =
      std::min_element(others.begin(), others.end(), [](const Candidate& a, const Candidate& b) {
        return a.height < b.height;
      })->height;
  for (const Candidate& c : others) {
    if (c.height <= lowest + kSupportHeightTolerance) supports.push_back({c.place, false, 0});
  }
  return supports;
}

/// The three balances of the supports' loads, one row per support: its part in the force and
/// in the moments about the y and x axes.
Eigen::MatrixXd balance_rows(const std::vector<Support>& supports) {
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(supports.size()), 3);
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    const Eigen::Vector2d& p = supports[static_cast<std::size_t>(i)].place;
    rows.row(i) << 1.0, p.x(), p.y();
  }
  return rows;
}

/// [N], each support's share of `weight` [N] standing at `centre` (of mass, in the supports'
/// frame), if every support were an equal spring: the chassis then sinks along a plane, which
/// is the least-squares (minimum-norm) solution of the three equilibrium equations. On three
/// supports it is the statics' unique answer; on more it decides what rigid statics leave
/// open. Empty if the supports lie on one line (the robot would tip).
std::vector<double> elastic_shares(const std::vector<Support>& supports,
                                   const Eigen::Vector2d& centre, double weight) {
  const Eigen::MatrixXd equilibrium = balance_rows(supports).transpose();  // 3 x supports
  const Eigen::Index n = equilibrium.cols();
  const Eigen::Vector3d load(weight, weight * centre.x(), weight * centre.y());
  const Eigen::Matrix3d normal = equilibrium * equilibrium.transpose();
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(normal);
  if (lu.rank() < 3) return {};
  const Eigen::VectorXd shares = equilibrium.transpose() * lu.solve(load);
  return {shares.data(), shares.data() + n};
}

/// The supports that bear the weight of `robot` at rest and their shares [N] of its weight
/// under `gravity`, as static_drive_wheel_load describes.
struct RestingShares {
  std::vector<Support> supports;
  std::vector<double> shares;
};

RestingShares resting_shares(const RobotDescription& robot, double gravity) {
  const Eigen::Vector3d axle = robot.drive.axle_midpoint;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();  // [kg m], of the masses about the axle
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const LinkDescription& link = robot.links[i];
    const Eigen::Vector3d com = (robot.rest_pose(i) * link.inertial_origin).translation();
    moment += link.mass * Eigen::Vector2d(com.x() - axle.x(), com.y() - axle.y());
  }
  const double mass = robot.total_mass();
  const Eigen::Vector2d centre = moment / mass;
  std::vector<Support> supports = supports_at_rest(robot);
  // A support that would have to pull lifts off the ground: drop the one that pulls hardest
  // and share again, until every share pushes (each pass drops one, so this ends).
  while (true) {
    std::vector<double> shares = elastic_shares(supports, centre, mass * gravity);
    if (shares.empty()) {
      throw std::logic_error(robot.name +
                             ": no contact besides the drive wheels holds up its centre of mass");
    }
    const auto pulling = std::min_element(shares.begin(), shares.end());
    // A support that should carry exactly nothing (a centre of mass over the axle) comes out
    // a rounding error below 0: that is not pulling.
    if (*pulling >= -1e-12 * mass * gravity) {
      for (double& share : shares) share = std::max(share, 0.0);
      return {std::move(supports), std::move(shares)};
    }
    const auto index = static_cast<std::size_t>(pulling - shares.begin());
    if (supports[index].drive_wheel) {
      throw std::logic_error(robot.name + ": its centre of mass is not over its supports, and " +
                             "it would tip off a drive wheel");
    }
    supports.erase(supports.begin() + static_cast<std::ptrdiff_t>(index));
  }
}

}  // namespace

double static_drive_wheel_load(const RobotDescription& robot, double gravity) {
  const RestingShares rest = resting_shares(robot, gravity);
  double lighter = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < rest.supports.size(); ++i) {
    if (rest.supports[i].drive_wheel) lighter = std::min(lighter, rest.shares[i]);
  }
  return lighter;
}

double static_wheel_load(const RobotDescription& robot, double gravity, std::size_t joint) {
  const RestingShares rest = resting_shares(robot, gravity);
  for (std::size_t i = 0; i < rest.supports.size(); ++i) {
    if (rest.supports[i].drive_wheel && rest.supports[i].link == joint + 1) return rest.shares[i];
  }
  throw std::logic_error(robot.joints.at(joint).name + " is not a drive wheel's joint");
}

std::size_t indeterminate_drive_supports(const RobotDescription& robot) {
  const std::vector<Support> supports = resting_shares(robot, 1.0).supports;
  if (supports.size() <= 3) return 0;
  // The drive wheels' total is fixed by the three balances exactly when the functional that
  // sums it is a combination of them: the least-squares combination then leaves no residual.
  const Eigen::MatrixXd balances = balance_rows(supports);
  Eigen::VectorXd drive_sum(balances.rows());
  for (Eigen::Index i = 0; i < drive_sum.size(); ++i) {
    drive_sum(i) = supports[static_cast<std::size_t>(i)].drive_wheel ? 1.0 : 0.0;
  }
  const Eigen::Vector3d combination = balances.colPivHouseholderQr().solve(drive_sum);
  constexpr double kTolerance = 1e-9;  // of a residual of order 1: exact up to rounding
  return (balances * combination - drive_sum).norm() > kTolerance ? supports.size() : 0;
}

double grip_limit_friction(const RobotDescription& robot, double gravity, double effort) {
  const double grip_per_unit_friction =
      static_drive_wheel_load(robot, gravity) * robot.drive.wheel_radius;  // [N m]
  if (grip_per_unit_friction <= 0.0) return std::numeric_limits<double>::infinity();
  return effort / grip_per_unit_friction;
}

double axle_inertia(const RobotDescription& robot, std::size_t joint) {
  const JointDescription& axle = robot.joints.at(joint);
  const LinkDescription& link = robot.links.at(joint + 1);
  // The child link's frame is the joint's, so the axis is in the link frame, as is the COM.
  const Eigen::Vector3d axis = axle.axis.normalized();
  const Eigen::Matrix3d rotation = link.inertial_origin.linear();
  const Eigen::Matrix3d about_com = rotation * link.inertia * rotation.transpose();
  const Eigen::Vector3d com = link.inertial_origin.translation();
  const Eigen::Vector3d off_axis = com - com.dot(axis) * axis;
  return axis.dot(about_com * axis) + link.mass * off_axis.squaredNorm();  // parallel axes
}

}  // namespace wmr
