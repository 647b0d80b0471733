#include "model/static_load.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace wmr {
namespace {

// The shipped robot, by hand from its URDF: 5.05 kg; about the axle, the chassis (3.9 kg,
// 0.10 m behind), the caster fork (0.05 kg, 0.295 m) and wheel (0.1 kg, 0.31 m), whose
// contact is 0.31 m behind. The caster carries (0.39 + 0.01475 + 0.031) / 0.31 kg and each
// drive wheel half of the rest.
TEST(StaticLoad, TheShippedRobotsWheelsCarryWhatTheMomentsGive) {
  const RobotDescription robot =
      load_robot_description(test::source_dir() / "models/diff_drive.urdf");
  const double caster_kg = (3.9 * 0.10 + 0.05 * 0.295 + 0.1 * 0.31) / 0.31;
  EXPECT_NEAR(static_drive_wheel_load(robot, 9.81), 0.5 * (5.05 - caster_kg) * 9.81, 1e-9);
}

// Moving the chassis's mass onto the axle puts all of it on the wheels; the load scales with
// gravity.
TEST(StaticLoad, MassOverTheAxleIsAllOnTheWheels) {
  RobotDescription robot = load_robot_description(test::source_dir() / "models/diff_drive.urdf");
  for (LinkDescription& link : robot.links) {
    if (link.name.rfind("caster", 0) == 0) link.mass = 1e-9;
  }
  robot.links.front().inertial_origin = Eigen::Isometry3d::Identity();
  const double total = robot.total_mass();
  EXPECT_NEAR(static_drive_wheel_load(robot, 9.81), 0.5 * total * 9.81, 1e-6);
  EXPECT_NEAR(static_drive_wheel_load(robot, 1.62), 0.5 * total * 1.62, 1e-6);
}

}  // namespace
}  // namespace wmr
