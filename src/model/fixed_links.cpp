#include "model/fixed_links.hpp"

#include <utility>

namespace wmr {

namespace {

// A link's mass properties moved into another frame: the centre of mass placed, the inertia
// turned into that frame's axes.
void move_into(LinkDescription& whole, const LinkDescription& part,
               const Eigen::Isometry3d& whole_from_part) {
  const Eigen::Isometry3d com = whole_from_part * part.inertial_origin;
  whole.mass = part.mass;
  whole.inertial_origin = Eigen::Isometry3d::Identity();
  whole.inertial_origin.translation() = com.translation();
  whole.inertia = com.linear() * part.inertia * com.linear().transpose();
}

}  // namespace

void merge_fixed_links(RobotDescription& robot) {
  const std::size_t count = robot.links.size();
  // The link each one becomes part of, and its pose in that link's frame. Parents come first,
  // so a parent's answer is known before its children ask.
  std::vector<std::size_t> body(count, 0);
  std::vector<Eigen::Isometry3d> in_body(count, Eigen::Isometry3d::Identity());
  std::vector<double> body_mass(count, 0.0);  // [kg], of each body as merged so far
  body_mass[0] = robot.links[0].mass;
  bool any_merged = false;
  for (std::size_t i = 1; i < count; ++i) {
    const JointDescription& joint = robot.joints[i - 1];
    const std::size_t parent = robot.parent_of(i);
    const double mass = robot.links[i].mass;
    // Two bodies welded together stay two (each engine welds them, and each keeps its own
    // contact friction: a caster is not the chassis); a frame joins the body it is fixed to.
    if (joint.type != JointDescription::Type::kFixed ||
        (mass > 0.0 && body_mass[body[parent]] > 0.0)) {
      body[i] = i;
      body_mass[i] = mass;
      continue;
    }
    any_merged = true;
    body[i] = body[parent];
    body_mass[body[i]] += mass;
    in_body[i] = in_body[parent] * joint.origin;  // a URDF child frame is its joint's frame
  }
  if (!any_merged) return;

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
    // At most one side of a merge has mass: a massive part joins a frame.
    if (part.mass > 0.0) move_into(whole, part, in_body[i]);
  }
  robot.links = std::move(links);
  robot.joints = std::move(joints);
}

}  // namespace wmr
