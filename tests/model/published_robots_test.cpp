// Robot descriptions as their makers publish them (tests/robots/README.md): they load unedited,
// with r and b as their URDFs give them.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "model/robot_description.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

RobotDescription published(const char* path) {
  return load_robot_description(test::source_dir() / path);
}

bool merged(const RobotDescription& robot, const std::string& link) {
  return std::any_of(robot.merged.begin(), robot.merged.end(),
                     [&](const MergedLink& m) { return m.name == link; });
}

// The Burger's frames join base_footprint, its root, and base_link with them; its wheels are found
// by their place (wheel_left_joint at +0.08 m, wheel_right_joint at -0.08 m, both about z turned by
// rpy -1.57 about x), r = 0.033 m and b = 0.160 m as the URDF gives them.
TEST(PublishedRobots, TurtleBot3BurgerLoadsAsPublished) {
  const RobotDescription robot = published("models/turtlebot3_burger.urdf");
  EXPECT_EQ(robot.links.front().name, "base_footprint");
  // The chassis, its wheels, and its two welded parts with masses of their own.
  ASSERT_EQ(robot.links.size(), 5u);
  for (const char* link : {"base_link", "imu_link"}) EXPECT_TRUE(merged(robot, link)) << link;
  for (const char* link : {"caster_back_link", "base_scan"}) {
    EXPECT_FALSE(merged(robot, link)) << link;
    EXPECT_EQ(robot.joints[*robot.link_index(link) - 1].parent, "base_footprint") << link;
  }
  EXPECT_EQ(robot.joints[robot.drive.left_joint].name, "wheel_left_joint");
  EXPECT_EQ(robot.joints[robot.drive.right_joint].name, "wheel_right_joint");
  EXPECT_DOUBLE_EQ(robot.drive.wheel_radius, 0.033);
  EXPECT_NEAR(robot.drive.track_width, 0.160, 1e-12);
  // Merging keeps every kilogram: the URDF's masses summed by hand.
  EXPECT_NEAR(robot.total_mass(), 0.82573504 + 2 * 0.02849894 + 0.005 + 0.114, 1e-12);
  // The wheel centres in the root frame: 0.010 m (base_joint) + 0.023 m up.
  EXPECT_NEAR(robot.drive.axle_midpoint.z(), 0.033, 1e-12);
  // Its visuals are meshes that are not here: noted, drawn as collision shapes.
  const bool noted = std::any_of(
      robot.drawing_notes.begin(), robot.drawing_notes.end(),
      [](const auto& n) { return n.find("visual meshes not found") != std::string::npos; });
  EXPECT_TRUE(noted);
}

TEST(PublishedRobots, TurtleBot3WaffleLoadsAsPublished) {
  const RobotDescription robot = published("tests/robots/turtlebot3_waffle.urdf");
  EXPECT_EQ(robot.links.front().name, "base_footprint");
  EXPECT_TRUE(merged(robot, "camera_link"));  // no <inertial> at all: a frame
  EXPECT_DOUBLE_EQ(robot.drive.wheel_radius, 0.033);
  EXPECT_NEAR(robot.drive.track_width, 0.288, 1e-12);
}

// The diffbot calls its -y wheel left_wheel_joint (its casters put forward at +x); the wheels
// are taken by their place, and the notes say so.
TEST(PublishedRobots, DiffbotWheelsAreTakenByTheirPlace) {
  const RobotDescription robot = published("tests/robots/diffbot.urdf");
  EXPECT_EQ(robot.joints[robot.drive.left_joint].name, "right_wheel_joint");
  EXPECT_EQ(robot.joints[robot.drive.right_joint].name, "left_wheel_joint");
  EXPECT_DOUBLE_EQ(robot.drive.wheel_radius, 0.015);
  EXPECT_NEAR(robot.drive.track_width, 0.1, 1e-12);
  EXPECT_EQ(robot.joints[robot.drive.left_joint].damping, 0.2);
  const auto noted = [&](const std::string& text) {
    return std::any_of(robot.notes.begin(), robot.notes.end(),
                       [&](const std::string& n) { return n.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(noted("\"right_wheel_joint\" is on the chassis's left"));
  EXPECT_TRUE(noted("joint \"left_wheel_joint\": its damping (0.2 N m s/rad)"));
}

// A massless root "frame" with the chassis "a" fixed 0.5 m ahead, 0.1 m up and turned a
// quarter turn about z: "a" merges into the frame. Its centre of mass, 0.1 m along its own x,
// lands at (0.5, 0.1, 0.1); its inertia diag(1, 2, 3) turns into diag(2, 1, 3). The wheels hang
// from "a" about its x axis at x = +-0.2: in the frame, about y at y = +-0.2. The caster "c",
// with a mass of its own and welded to "a", stays a link of its own, now hanging from "frame".
TEST(PublishedRobots, AFrameRootTakesItsChassisTurnedIntoItsAxes) {
  const auto wheel = [](const char* name, const char* x) {
    return std::string("<link name=\"") + name +
           "\"><inertial><mass value=\"0.1\"/><inertia ixx=\"2e-4\" ixy=\"0\" ixz=\"0\" "
           "iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial><collision><geometry><sphere "
           "radius=\"0.1\"/></geometry></collision></link><joint name=\"" +
           name + "_joint\" type=\"continuous\"><parent link=\"a\"/><child link=\"" + name +
           "\"/><origin xyz=\"" + x + " 0 0\"/><axis xyz=\"1 0 0\"/></joint>";
  };
  const std::string urdf =
      "<robot name=\"r\"><link name=\"frame\"/>"
      "<link name=\"a\"><inertial><origin xyz=\"0.1 0 0\"/><mass value=\"1\"/><inertia "
      "ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"2\" iyz=\"0\" izz=\"3\"/></inertial></link>"
      "<joint name=\"weld\" type=\"fixed\"><parent link=\"frame\"/><child link=\"a\"/>"
      "<origin xyz=\"0.5 0 0.1\" rpy=\"0 0 1.5707963267948966\"/></joint>"
      "<link name=\"c\"><inertial><mass value=\"0.05\"/><inertia ixx=\"1e-5\" ixy=\"0\" "
      "ixz=\"0\" iyy=\"1e-5\" iyz=\"0\" izz=\"1e-5\"/></inertial><collision><geometry>"
      "<sphere radius=\"0.05\"/></geometry></collision></link><joint name=\"caster\" "
      "type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/><origin xyz=\"0.3 0 -0.05\"/>"
      "</joint>" +
      wheel("left", "0.2") + wheel("right", "-0.2") + "</robot>";
  const RobotDescription robot = parse_robot_description(urdf, "welded.urdf");
  ASSERT_EQ(robot.links.size(), 4u);  // frame (with a), c, left, right
  ASSERT_EQ(robot.merged.size(), 1u);
  EXPECT_EQ(robot.merged[0].name, "a");
  const LinkDescription& chassis = robot.links.front();
  EXPECT_EQ(chassis.name, "frame");
  EXPECT_DOUBLE_EQ(chassis.mass, 1.0);
  EXPECT_TRUE(
      chassis.inertial_origin.translation().isApprox(Eigen::Vector3d(0.5, 0.1, 0.1), 1e-12));
  EXPECT_TRUE(
      chassis.inertia.isApprox(Eigen::Vector3d(2, 1, 3).asDiagonal().toDenseMatrix(), 1e-12))
      << chassis.inertia;
  // The caster keeps its mass and hangs from the frame, 0.3 m along a's x: (0.5, 0.3, 0.05).
  const std::size_t caster = *robot.link_index("c");
  EXPECT_DOUBLE_EQ(robot.links[caster].mass, 0.05);
  EXPECT_EQ(robot.joints[caster - 1].parent, "frame");
  EXPECT_TRUE(robot.joints[caster - 1].origin.translation().isApprox(
      Eigen::Vector3d(0.5, 0.3, 0.05), 1e-12));
  EXPECT_EQ(robot.joints[robot.drive.left_joint].name, "left_joint");
  EXPECT_NEAR(robot.drive.track_width, 0.4, 1e-12);
  EXPECT_TRUE(robot.drive.axle_midpoint.isApprox(Eigen::Vector3d(0.5, 0, 0.1), 1e-12));
  EXPECT_NEAR(robot.total_mass(), 1.25, 1e-12);
}

}  // namespace
}  // namespace wmr
