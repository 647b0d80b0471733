#include "model/standing_pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wmr {

double lowest_point(const ShapeDescription& shape, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d centre = pose.translation();
  switch (shape.kind) {
    case ShapeDescription::Kind::kSphere:
      return centre.z() - shape.radius;
    case ShapeDescription::Kind::kCylinder: {
      const double axis_z = std::abs((pose.linear() * Eigen::Vector3d::UnitZ()).z());
      return centre.z() - 0.5 * shape.length * axis_z -
             shape.radius * std::sqrt(std::max(0.0, 1.0 - axis_z * axis_z));
    }
    case ShapeDescription::Kind::kBox: {
      double low = centre.z();
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d offset{(corner & 1 ? 0.5 : -0.5) * shape.box_size.x(),
                                     (corner & 2 ? 0.5 : -0.5) * shape.box_size.y(),
                                     (corner & 4 ? 0.5 : -0.5) * shape.box_size.z()};
        low = std::min(low, (pose * offset).z());
      }
      return low;
    }
    case ShapeDescription::Kind::kMesh:  // visuals only: the loader keeps no collision mesh
      break;
  }
  return centre.z();
}

Eigen::Isometry3d standing_pose(const RobotDescription& robot, const Pose2& pose) {
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    for (const ShapeDescription& s : robot.links[i].collisions) {
      lowest = std::min(lowest, lowest_point(s, robot.rest_pose(i) * s.origin));
    }
  }
  const Eigen::Vector3d axle = robot.drive.axle_midpoint;
  return Eigen::Translation3d(pose.x, pose.y, -lowest) *
         Eigen::AngleAxisd(pose.theta, Eigen::Vector3d::UnitZ()) *
         Eigen::Translation3d(-axle.x(), -axle.y(), 0.0);
}

}  // namespace wmr
