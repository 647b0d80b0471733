#include "model/static_load.hpp"

#include <limits>
#include <stdexcept>

#include "model/standing_pose.hpp"

namespace wmr {

double static_drive_wheel_load(const RobotDescription& robot, double gravity) {
  const auto drive_link = [&](std::size_t link) {
    return link == robot.drive.left_joint + 1 || link == robot.drive.right_joint + 1;
  };
  const double axle_x = robot.drive.axle_midpoint.x();
  double moment = 0.0;  // [kg m], of the masses about the axle, positive behind it
  double caster_x = 0.0;
  double lowest = 0.0;
  bool found = false;
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const Eigen::Isometry3d pose = robot.rest_pose(i);
    const LinkDescription& link = robot.links[i];
    moment += link.mass * (axle_x - (pose * link.inertial_origin).translation().x());
    if (drive_link(i)) continue;
    for (const ShapeDescription& shape : link.collisions) {
      const Eigen::Isometry3d placed = pose * shape.origin;
      const double height = lowest_point(shape, placed);
      if (!found || height < lowest) {
        found = true;
        lowest = height;
        caster_x = placed.translation().x();
      }
    }
  }
  const double caster_arm = axle_x - caster_x;  // [m], behind the axle
  if (!found || caster_arm <= 0.0) {
    throw std::logic_error(robot.name + ": no contact behind the axle to share the weight");
  }
  const double caster_share = moment / caster_arm;  // [kg]
  return 0.5 * (robot.total_mass() - caster_share) * gravity;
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
