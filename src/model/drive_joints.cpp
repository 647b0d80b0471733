#include "model/drive_joints.hpp"

#include <algorithm>
#include <cmath>

#include "core/format.hpp"
#include "core/text.hpp"
#include "model/model_error.hpp"

namespace wmr {

namespace {

constexpr double kAxisTolerance = 1e-6;  // of a unit axis's y component from 1
constexpr const char* kLeftName = "left_wheel_joint";
constexpr const char* kRightName = "right_wheel_joint";

const LinkDescription& child_of(const RobotDescription& robot, const JointDescription& joint) {
  return robot.links[*robot.link_index(joint.child)];
}

bool turns_about_chassis_y(const JointDescription& joint) {
  return std::abs(std::abs((joint.origin.linear() * joint.axis).y()) - 1.0) <= kAxisTolerance;
}

// A sphere, or a cylinder about the joint axis, as the wheel's first collision shape.
bool round_about_axis(const LinkDescription& wheel, const JointDescription& joint) {
  if (wheel.collisions.empty()) return false;
  const ShapeDescription& shape = wheel.collisions.front();
  if (shape.kind == ShapeDescription::Kind::kSphere) return true;
  if (shape.kind != ShapeDescription::Kind::kCylinder) return false;
  const Eigen::Vector3d cylinder_axis = shape.origin.linear() * Eigen::Vector3d::UnitZ();
  return std::abs(std::abs(cylinder_axis.dot(joint.axis)) - 1.0) <= kAxisTolerance;
}

bool has_children(const RobotDescription& robot, const LinkDescription& link) {
  return std::any_of(robot.joints.begin(), robot.joints.end(),
                     [&](const JointDescription& j) { return j.parent == link.name; });
}

// The joints that can only be drive wheels: on the chassis, about its y axis, round, leaves.
std::vector<std::size_t> wheel_candidates(const RobotDescription& robot) {
  std::vector<std::size_t> found;
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    const JointDescription& joint = robot.joints[j];
    if (joint.type == JointDescription::Type::kFixed) continue;
    if (joint.parent != robot.links.front().name || !turns_about_chassis_y(joint)) continue;
    const LinkDescription& wheel = child_of(robot, joint);
    if (round_about_axis(wheel, joint) && !has_children(robot, wheel)) found.push_back(j);
  }
  return found;
}

std::string joint_list(const RobotDescription& robot, const std::vector<std::size_t>& joints) {
  std::string text;
  for (const std::size_t j : joints) {
    text += (text.empty() ? "\"" : ", \"") + shown(robot.joints[j].name) + "\"";
  }
  return text;
}

std::pair<std::size_t, std::size_t> found_by_place(const RobotDescription& robot,
                                                   const std::vector<std::size_t>& found) {
  const std::string keys = "name them with robot.left_wheel_joint and robot.right_wheel_joint";
  if (found.size() < 2) {
    refuse(robot, "found " + std::to_string(found.size()) +
                      " of the two drive wheels: joints on the chassis \"" +
                      shown(robot.links.front().name) +
                      "\" (with the frames merged into it) that turn about its y axis, with a "
                      "sphere or a "
                      "cylinder about the axle as collision shape" +
                      (found.empty() ? "" : " (" + joint_list(robot, found) + ")") + "; " + keys);
  }
  if (found.size() > 2) {
    refuse(robot, std::to_string(found.size()) + " joints could be the two drive wheels (" +
                      joint_list(robot, found) + "); " + keys);
  }
  const double y0 = robot.joints[found[0]].origin.translation().y();
  const double y1 = robot.joints[found[1]].origin.translation().y();
  return y0 > y1 ? std::pair{found[0], found[1]} : std::pair{found[1], found[0]};
}

std::size_t named_wheel(const RobotDescription& robot, const std::string& name, const char* side) {
  const auto it = std::find_if(robot.joints.begin(), robot.joints.end(),
                               [&](const JointDescription& j) { return j.name == name; });
  if (it == robot.joints.end()) {
    refuse(robot, std::string("no ") + side + " wheel joint \"" + shown(name) +
                      "\" (name it with robot." + side + "_wheel_joint)");
  }
  return static_cast<std::size_t>(it - robot.joints.begin());
}

void check_wheel(const RobotDescription& robot, const JointDescription& j) {
  if (j.type == JointDescription::Type::kFixed) {
    refuse(robot, "joint", j.name, j.line, "a driven wheel must be a continuous or revolute joint");
  }
  if (j.parent != robot.links.front().name) {
    refuse(robot, "joint", j.name, j.line,
           "a driven wheel must hang from the chassis \"" + shown(robot.links.front().name) +
               "\" (with the frames merged into it), not from \"" + shown(j.parent) + "\"");
  }
  if (!turns_about_chassis_y(j)) {
    refuse(robot, "joint", j.name, j.line, "a driven wheel must turn about the chassis y axis");
  }
  const LinkDescription& wheel = child_of(robot, j);
  if (wheel.collisions.empty()) {
    refuse(robot, "link", wheel.name, wheel.line, "a driven wheel needs a collision shape");
  }
  const ShapeDescription::Kind kind = wheel.collisions.front().kind;
  if (kind != ShapeDescription::Kind::kSphere && kind != ShapeDescription::Kind::kCylinder) {
    refuse(robot, "link", wheel.name, wheel.line,
           "a driven wheel's collision shape must be a sphere or a cylinder");
  }
  if (!round_about_axis(wheel, j)) {
    refuse(robot, "link", wheel.name, wheel.line,
           "the wheel cylinder's axis is not the joint axis");
  }
}

}  // namespace

void describe_drive(RobotDescription& robot, const DriveJointNames& names) {
  DriveDescription& drive = robot.drive;
  const std::vector<std::size_t> candidates = wheel_candidates(robot);
  const auto has_joint = [&](const char* name) {
    return std::any_of(robot.joints.begin(), robot.joints.end(),
                       [&](const JointDescription& j) { return j.name == name; });
  };
  if (!names.left && !names.right && candidates.size() != 2 && has_joint(kLeftName) &&
      has_joint(kRightName)) {
    // No two wheels by their place, but the shipped robot's names: taken as named, so that
    // the fault in one of them is named.
    drive.left_joint = named_wheel(robot, kLeftName, "left");
    drive.right_joint = named_wheel(robot, kRightName, "right");
  } else if (!names.left && !names.right) {
    std::tie(drive.left_joint, drive.right_joint) = found_by_place(robot, candidates);
    const std::string& left_name = robot.joints[drive.left_joint].name;
    if (left_name.find("right") != std::string::npos) {
      robot.notes.push_back("the joint \"" + shown(left_name) +
                            "\" is on the chassis's left (+y, forward being +x), so it drives "
                            "the left wheel, whatever its name says");
    }
  } else {
    if (!names.left || !names.right) {
      refuse(robot, std::string("robot.") + (names.left ? "right" : "left") +
                        "_wheel_joint is not given: name both drive wheels, or neither to have "
                        "them found by their place");
    }
    drive.left_joint = named_wheel(robot, *names.left, "left");
    drive.right_joint = named_wheel(robot, *names.right, "right");
  }
  const JointDescription& left = robot.joints[drive.left_joint];
  const JointDescription& right = robot.joints[drive.right_joint];
  check_wheel(robot, left);
  check_wheel(robot, right);
  if (drive.left_joint == drive.right_joint) {
    refuse(robot, "the left and right wheel joints are the same");
  }
  const Eigen::Vector3d left_centre = left.origin.translation();
  const Eigen::Vector3d right_centre = right.origin.translation();
  if (!(left_centre.y() > right_centre.y())) {
    refuse(robot, "joint", left.name, left.line,
           "the left wheel must be on the +y side of the right one");
  }
  if (std::abs(left_centre.x() - right_centre.x()) > 1e-6 ||
      std::abs(left_centre.z() - right_centre.z()) > 1e-6) {
    refuse(robot, "joint", left.name, left.line,
           "the two wheel centres must lie on one axle along y");
  }
  const double r_left = child_of(robot, left).collisions.front().radius;
  const double r_right = child_of(robot, right).collisions.front().radius;
  if (std::abs(r_left - r_right) > 1e-9 * r_left) {
    refuse(robot, "link", left.child, child_of(robot, left).line,
           "the two driven wheels must have the same radius");
  }
  for (const JointDescription* wheel : {&left, &right}) {
    if (wheel->damping > 0.0 || wheel->friction > 0.0) {
      robot.notes.push_back("joint \"" + shown(wheel->name) + "\": its damping (" +
                            format_number(wheel->damping) + " N m s/rad) and friction (" +
                            format_number(wheel->friction) +
                            " N m) are not simulated on a driven wheel: its motor holds the "
                            "commanded speed, as a velocity-controlled drive does");
    }
  }
  drive.wheel_radius = r_left;
  drive.track_width = left_centre.y() - right_centre.y();
  drive.axle_midpoint = 0.5 * (left_centre + right_centre);
}

}  // namespace wmr
