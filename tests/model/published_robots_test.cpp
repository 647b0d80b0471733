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

// The Burger's frames and welded parts join base_footprint, its root; its wheels are found by
// their place (wheel_left_joint at +0.08 m, wheel_right_joint at -0.08 m, both about z turned
// by rpy -1.57 about x), r = 0.033 m and b = 0.160 m as the URDF gives them.
TEST(PublishedRobots, TurtleBot3BurgerLoadsAsPublished) {
  const RobotDescription robot = published("models/turtlebot3_burger.urdf");
  EXPECT_EQ(robot.links.front().name, "base_footprint");
  ASSERT_EQ(robot.links.size(), 3u);  // the chassis and two wheels
  for (const char* link : {"base_link", "caster_back_link", "imu_link", "base_scan"}) {
    EXPECT_TRUE(merged(robot, link)) << link;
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

// Two 1 kg point-like cubes welded 0.5 m either side of a frame root: one body of 2 kg whose
// yaw inertia is each cube's own (1/6 kg m^2 for 1 m edges) plus 2 m d^2 = 0.5 kg m^2.
TEST(PublishedRobots, FixedLinksMergeByTheParallelAxisTheorem) {
  const auto cube = [](const char* name, const char* x) {
    return std::string("<link name=\"") + name +
           "\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1666666666666667\" ixy=\"0\" "
           "ixz=\"0\" iyy=\"0.1666666666666667\" iyz=\"0\" izz=\"0.1666666666666667\"/>"
           "</inertial></link><joint name=\"" +
           name + "_weld\" type=\"fixed\"><parent link=\"frame\"/><child link=\"" + name +
           "\"/><origin xyz=\"" + x + " 0 0\"/></joint>";
  };
  const std::string wheel =
      "<link name=\"w_SIDE\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" ixy=\"0\" "
      "ixz=\"0\" iyy=\"2e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial><collision><geometry>"
      "<sphere radius=\"0.1\"/></geometry></collision></link><joint name=\"j_SIDE\" "
      "type=\"continuous\"><parent link=\"a\"/><child link=\"w_SIDE\"/><origin xyz=\"0 Y 0\"/>"
      "<axis xyz=\"0 1 0\"/></joint>";
  auto side = [&](const char* name, const char* y) {
    std::string text = wheel;
    for (std::size_t at; (at = text.find("SIDE")) != std::string::npos;) text.replace(at, 4, name);
    text.replace(text.find("0 Y 0"), 5, std::string("0 ") + y + " 0");
    return text;
  };
  const RobotDescription robot = parse_robot_description(
      "<robot name=\"r\"><link name=\"frame\"/>" + cube("a", "0.5") + cube("b", "-0.5") +
          side("l", "0.2") + side("r", "-0.2") + "</robot>",
      "welded.urdf");
  ASSERT_EQ(robot.links.size(), 3u);
  const LinkDescription& chassis = robot.links.front();
  EXPECT_EQ(chassis.name, "frame");
  EXPECT_DOUBLE_EQ(chassis.mass, 2.0);
  EXPECT_NEAR(chassis.inertial_origin.translation().norm(), 0.0, 1e-15);
  EXPECT_NEAR(chassis.inertia(2, 2), 2.0 / 6.0 + 2.0 * 0.25, 1e-12);
  EXPECT_NEAR(chassis.inertia(0, 0), 2.0 / 6.0, 1e-12);  // the offset is along x
  // The wheels hung from "a": now from the chassis, 0.5 m ahead.
  EXPECT_NEAR(robot.drive.axle_midpoint.x(), 0.5, 1e-15);
  EXPECT_NEAR(robot.drive.track_width, 0.4, 1e-15);
}

}  // namespace
}  // namespace wmr
