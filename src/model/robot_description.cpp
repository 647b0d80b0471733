#include "model/robot_description.hpp"

namespace wmr {

std::optional<std::size_t> RobotDescription::link_index(const std::string& link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return i;
  }
  return std::nullopt;
}

std::size_t RobotDescription::parent_of(std::size_t link) const {
  return *link_index(joints[link - 1].parent);
}

Eigen::Isometry3d RobotDescription::rest_pose(std::size_t link) const {
  if (link == 0) return Eigen::Isometry3d::Identity();
  return rest_pose(parent_of(link)) * joints[link - 1].origin;
}

std::vector<Eigen::Isometry3d> RobotDescription::link_poses(
    const Eigen::Isometry3d& root, const std::vector<double>& angles) const {
  std::vector<Eigen::Isometry3d> poses(links.size(), root);
  for (std::size_t i = 1; i < links.size(); ++i) {
    const JointDescription& joint = joints[i - 1];
    const double angle = angles.empty() ? 0.0 : angles[i - 1];
    // Links are ordered parents first, so the parent's pose is already known.
    poses[i] = poses[parent_of(i)] * joint.origin * Eigen::AngleAxisd(angle, joint.axis);
  }
  return poses;
}

double RobotDescription::total_mass() const {
  double mass = 0.0;
  for (const LinkDescription& l : links) mass += l.mass;
  return mass;
}

}  // namespace wmr
