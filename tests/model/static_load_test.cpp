#include "model/static_load.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

// ros2_control's diffbot stands on four points at one height: its wheels on the axle and two
// welded sphere casters 35 mm ahead of it and behind, its 1.1 kg centred over the axle. Rigid
// statics leave the shares open; on equal springs, by symmetry, each point carries a quarter.
TEST(StaticLoad, FourSupportsAtOneHeightShareAsEqualSprings) {
  const RobotDescription robot =
      load_robot_description(test::source_dir() / "tests/robots/diffbot.urdf");
  EXPECT_NEAR(static_drive_wheel_load(robot, 9.81), 0.25 * 1.1 * 9.81, 1e-9);
}

// Move the diffbot's front caster to 50 mm ahead and its chassis's centre 10 mm back. On equal
// springs of stiffness k the ground pushes k (p + q x) at each support x (ahead of the axle);
// the force and moment balances are two equations in p and q, solved here by Cramer's rule.
TEST(StaticLoad, FourSupportsOffCentreShareAsASinkingPlane) {
  RobotDescription robot = load_robot_description(test::source_dir() / "tests/robots/diffbot.urdf");
  const auto joint = [&](const std::string& name) -> JointDescription& {
    for (JointDescription& j : robot.joints) {
      if (j.name == name) return j;
    }
    throw std::logic_error(name);
  };
  joint("caster_frontal_wheel_joint").origin.translation().x() = 0.05;
  robot.links.front().inertial_origin.translation().x() = -0.01;
  const double weight = 1.1 * 9.81;                                       // [N]
  const double centre = (0.3 * -0.01 + 0.1 * 0.05 + 0.1 * -0.035) / 1.1;  // [m]
  const double xs[] = {0.0, 0.0, 0.05, -0.035};
  double sum = 0.0;
  double sum_squares = 0.0;
  for (double x : xs) {
    sum += x;
    sum_squares += x * x;
  }
  // 4 p + q sum = W / k and p sum + q sum_squares = W centre / k: a wheel carries k p.
  const double det = 4.0 * sum_squares - sum * sum;
  const double wheel = (weight * sum_squares - sum * weight * centre) / det;
  EXPECT_NEAR(static_drive_wheel_load(robot, 9.81), wheel, 1e-9);
}

// With its centre of mass ahead of the axle and no contact there, the shipped robot would tip
// forward: no prediction.
TEST(StaticLoad, ARobotThatWouldTipHasNoPrediction) {
  RobotDescription robot = load_robot_description(test::source_dir() / "models/diff_drive.urdf");
  robot.links.front().inertial_origin.translation().x() = 0.3;
  EXPECT_THROW(static_drive_wheel_load(robot, 9.81), std::logic_error);
}

// The grip limit of the shipped robot: 1 N m against the load above times the 0.1 m radius,
// 0.56; none without gravity.
TEST(StaticLoad, TheGripLimitIsTheTorqueOverTheGripPerUnitFriction) {
  const RobotDescription robot =
      load_robot_description(test::source_dir() / "models/diff_drive.urdf");
  const double caster_kg = (3.9 * 0.10 + 0.05 * 0.295 + 0.1 * 0.31) / 0.31;
  const double load = 0.5 * (5.05 - caster_kg) * 9.81;  // [N]
  EXPECT_NEAR(grip_limit_friction(robot, 9.81, 1.0), 1.0 / (load * 0.1), 1e-9);
  EXPECT_NEAR(grip_limit_friction(robot, 9.81, 1.0), 0.56, 0.005);
  EXPECT_NEAR(grip_limit_friction(robot, 9.81, 2.0), 2.0 / (load * 0.1), 1e-9);
  EXPECT_TRUE(std::isinf(grip_limit_friction(robot, 0.0, 1.0)));
}

// A 0.5 kg, 0.1 m cylinder wheel turning about its own axis: m r^2 / 2 = 0.0025 kg m^2, as the
// URDF's iyy says. Its inertial frame turned a quarter turn about x puts that moment on z,
// which the axis then picks up, and a centre of mass 0.02 m off the axis adds m d^2.
TEST(StaticLoad, AxleInertiaIsTheWheelsMomentAboutItsAxis) {
  RobotDescription robot = load_robot_description(test::source_dir() / "models/diff_drive.urdf");
  const std::size_t left = robot.drive.left_joint;
  EXPECT_NEAR(axle_inertia(robot, left), 0.5 * 0.5 * 0.1 * 0.1, 1e-7);
  LinkDescription& wheel = robot.links[left + 1];
  wheel.inertia = Eigen::Vector3d(0.0013167, 0.0013167, 0.0025).asDiagonal();
  wheel.inertial_origin =
      Eigen::Isometry3d(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(axle_inertia(robot, left), 0.0025, 1e-12);
  wheel.inertial_origin.translation() = Eigen::Vector3d(0.02, 0.01, 0.0);
  EXPECT_NEAR(axle_inertia(robot, left), 0.0025 + 0.5 * 0.02 * 0.02, 1e-12);
}

}  // namespace
}  // namespace wmr
