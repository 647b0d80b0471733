#include "model/fixed_links.hpp"

#include <utility>

namespace wmr {

namespace {

// A body's mass properties in one frame: mass [kg], centre of mass [m] and the inertia about
// it [kg m^2], all in that frame.
struct MassProperties {
  double mass = 0.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

MassProperties in_frame(const LinkDescription& link, const Eigen::Isometry3d& frame_from_link) {
  const Eigen::Isometry3d com = frame_from_link * link.inertial_origin;
  return {link.mass, com.translation(), com.linear() * link.inertia * com.linear().transpose()};
}

// The two bodies as one, by the parallel axis theorem.
MassProperties combined(const MassProperties& a, const MassProperties& b) {
  MassProperties sum;
  sum.mass = a.mass + b.mass;
  sum.centre = (a.mass * a.centre + b.mass * b.centre) / sum.mass;
  sum.inertia = a.inertia + b.inertia;
  for (const MassProperties* part : {&a, &b}) {
    const Eigen::Vector3d d = part->centre - sum.centre;
    sum.inertia += part->mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return sum;
}

}  // namespace

void merge_fixed_links(RobotDescription& robot) {
  const std::size_t count = robot.links.size();
  // The link each one becomes part of, and its pose in that link's frame. Parents come first,
  // so a parent's answer is known before its children ask.
  std::vector<std::size_t> body(count, 0);
  std::vector<Eigen::Isometry3d> in_body(count, Eigen::Isometry3d::Identity());
  bool any_fixed = false;
  for (std::size_t i = 1; i < count; ++i) {
    const JointDescription& joint = robot.joints[i - 1];
    if (joint.type != JointDescription::Type::kFixed) {
      body[i] = i;
      continue;
    }
    any_fixed = true;
    const std::size_t parent = robot.parent_of(i);
    body[i] = body[parent];
    in_body[i] = in_body[parent] * joint.origin;  // a URDF child frame is its joint's frame
  }
  if (!any_fixed) return;

  std::vector<LinkDescription> links;
  std::vector<JointDescription> joints;
  std::vector<std::size_t> new_index(count, 0);
  for (std::size_t i = 0; i < count; ++i) {
    if (body[i] != i) continue;
    new_index[i] = links.size();
    links.push_back(robot.links[i]);
    if (i > 0) {
      JointDescription joint = robot.joints[i - 1];
      const std::size_t parent = robot.parent_of(i);
      joint.parent = robot.links[body[parent]].name;
      joint.origin = in_body[parent] * joint.origin;
      joints.push_back(std::move(joint));
    }
  }
  for (std::size_t i = 1; i < count; ++i) {
    if (body[i] == i) continue;
    const LinkDescription& part = robot.links[i];
    LinkDescription& whole = links[new_index[body[i]]];
    robot.merged.push_back({part.name, whole.name, part.mass});
    for (ShapeDescription shape : part.visuals) {
      shape.origin = in_body[i] * shape.origin;
      whole.visuals.push_back(std::move(shape));
    }
    for (ShapeDescription shape : part.collisions) {
      shape.origin = in_body[i] * shape.origin;
      whole.collisions.push_back(std::move(shape));
    }
    if (part.mass > 0.0) {
      const MassProperties sum =
          whole.mass > 0.0
              ? combined(in_frame(whole, Eigen::Isometry3d::Identity()), in_frame(part, in_body[i]))
              : in_frame(part, in_body[i]);
      whole.mass = sum.mass;
      whole.inertial_origin = Eigen::Isometry3d::Identity();
      whole.inertial_origin.translation() = sum.centre;
      whole.inertia = sum.inertia;
    }
  }
  robot.links = std::move(links);
  robot.joints = std::move(joints);
}

}  // namespace wmr
