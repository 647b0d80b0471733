#include "experiment/scenario_checks.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "model/static_load.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

Scenario mixed(const std::vector<Override>& overrides = {}) {
  return load_scenario(test::source_dir() / "scenarios/mixed.yaml", overrides);
}

// The one warning of `s`, which must have exactly one.
std::string only_warning(const Scenario& s) {
  const std::vector<std::string> warnings = scenario_warnings(s);
  EXPECT_EQ(warnings.size(), 1u);
  return warnings.empty() ? std::string() : warnings.front();
}

TEST(ScenarioChecks, TheShippedScenariosHaveNone) {
  for (const char* name : {"mixed", "line", "circle", "sinusoid", "spiral", "abeam", "reversing",
                           "training", "mixed_rounded", "turtlebot3_circle"}) {
    const Scenario s =
        load_scenario(test::source_dir() / "scenarios" / (std::string(name) + ".yaml"));
    EXPECT_TRUE(scenario_warnings(s).empty()) << name << ": " << scenario_warnings(s).front();
  }
}

// The held step's heading limit at d = rho: -2/dt + V/rho = -40 + 0.25 / 0.05 = -35 on the mixed
// path; -34.9 is inside it, -35.1 past it.
TEST(ScenarioChecks, AGainPastTheHeldStepsLimitIsNamed) {
  EXPECT_TRUE(scenario_warnings(mixed({{"controller.k_theta", "-34.9"}})).empty());
  EXPECT_EQ(only_warning(mixed({{"controller.k_theta", "-35.1"}})),
            "controller.k_theta = -35.1 is past the held step's stability limit -35 (-2/dt + "
            "V/rho, at d = rho; dt = 0.05 s, V = 0.25 m/s): near the reference its error "
            "alternates in sign and grows");
  EXPECT_EQ(only_warning(mixed({{"controller.k_l", "-41"}})).substr(0, 54),
            "controller.k_l = -41 is past the held step's stability");
  // Another controller's gains, by its own rule: 2/dt = 40 for Barton's heading gain.
  EXPECT_EQ(only_warning(mixed({{"controller.type", "carrot_classic"},
                                {"controller.carrot_classic.k_heading", "41"}}))
                .substr(0, 41),
            "controller.carrot_classic.k_heading = 41 ");
}

// 0.25 m/s needs 2.5 rad/s of a 0.1 m wheel: a limit of 2 rad/s cannot follow.
TEST(ScenarioChecks, AReferenceFasterThanTheWheelLimitIsNamed) {
  EXPECT_TRUE(scenario_warnings(mixed({{"controller.max_wheel_speed", "2.5"}})).empty());
  EXPECT_EQ(only_warning(mixed({{"controller.max_wheel_speed", "2"}})),
            "the reference reaches 0.25 m/s, faster than controller.max_wheel_speed lets the "
            "robot drive (0.2 m/s straight ahead): it will fall behind");
}

TEST(ScenarioChecks, FewerThanTwentyStepsAndADegreeHeadingAreNamed) {
  EXPECT_TRUE(scenario_warnings(mixed({{"controller.dt", "2"}})).empty());  // 20 steps
  EXPECT_EQ(only_warning(mixed({{"controller.dt", "2.5"}})),
            "controller.dt = 2.5 s leaves 16 controller steps in the 40 s run (fewer than 20)");
  EXPECT_EQ(only_warning(mixed({{"initial_pose", "[0, -0.05, 90]"}})),
            "initial_pose's heading 90 is more than 2 pi: headings are in radians (degrees "
            "given?)");
  EXPECT_TRUE(scenario_warnings(mixed({{"initial_pose", "[0, -0.05, 6.2]"}})).empty());
}

// A controller period longer than the run is an error, not a run of one step.
// A DC line's slope acts explicitly at each step's start: on the shipped robot, whose free wheel
// has 0.0025 kg m^2 about its axle, the test's 0.5 N m / 8 rad/s line gives 1/240 s x 0.0625 /
// 0.0025 = 0.10 and no warning; a 5 N m / 1 rad/s line gives 8.3 (and 0.75 on a gripping wheel,
// 0.02775 kg m^2), named with its figures. MuJoCo's steps are shorter than Bullet's here.
TEST(ScenarioChecks, ADcLineTooSteepForTheStepIsNamed) {
  EXPECT_TRUE(scenario_warnings(mixed({{"physics.motor.stall_torque", "0.5"},
                                       {"physics.motor.no_load_speed", "8"}}))
                  .empty());
  const std::vector<std::string> steep = scenario_warnings(
      mixed({{"physics.motor.stall_torque", "5"}, {"physics.motor.no_load_speed", "1"}}));
  ASSERT_EQ(steep.size(), 1u);
  EXPECT_EQ(steep[0],
            "physics.motor's DC line (slope 5 N m s/rad) is taken at each 4.17 ms step's start: "
            "step x slope / J is 0.751 on a gripping wheel and 8.33 on a sliding one, where over 1 "
            "the torque alternates from step to step and over 2 it grows; a shorter step keeps it "
            "under 1");
}

TEST(ScenarioChecks, APeriodLongerThanTheRunIsRefused) {
  try {
    mixed({{"controller.dt", "50"}});
    FAIL() << "controller.dt = 50 s was accepted for a 40 s run";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "duration: is shorter than one controller period (controller.dt = 50 s)"),
              std::string::npos)
        << e.what();
  }
}

// A heavy chassis (30 kg) over the caster's contact, 0.31 m behind the axle: the caster then
// carries the chassis, and each drive wheel little more than its own 0.5 kg, 1.6 % of the whole.
TEST(ScenarioChecks, ADriveWheelThatCarriesAlmostNothingIsNamed) {
  Scenario s = mixed();
  RobotDescription robot = *s.model;
  robot.links.front().mass = 30.0;                                // [kg]
  robot.links.front().inertial_origin.translation().x() = -0.31;  // [m]
  s.model = std::make_shared<const RobotDescription>(robot);
  const double share = static_drive_wheel_load(robot, 9.81) / (robot.total_mass() * 9.81);
  ASSERT_LT(share, kLightestWheelShare);
  const std::string warning = only_warning(s);
  EXPECT_NE(warning.find("of the robot's weight at rest (less than 5 %)"), std::string::npos)
      << warning;
}

// ros2_control's diffbot stands on its wheels and two casters, one ahead of the axle and one
// behind: the balances leave the wheels' load open, and the check says so. The TurtleBot3s
// (a box skid; the Waffle's two casters side by side) and the shipped robot fix it.
TEST(ScenarioChecks, AnIndeterminateWheelLoadIsNamed) {
  const std::string diffbot = only_warning(
      load_scenario(test::source_dir() / "scenarios/turtlebot3_circle.yaml",
                    {{"robot.model", (test::source_dir() / "tests/robots/diffbot.urdf").string()},
                     {"controller.max_wheel_speed", "20"},
                     {"physics.wheel_effort", "0.2"}}));
  EXPECT_EQ(diffbot.rfind("robot.model stands on 4 points at one height, and the balance of "
                          "forces and moments does not fix how much of its weight the drive "
                          "wheels carry",
                          0),
            0u)
      << diffbot;
  for (const char* model : {"models/turtlebot3_burger.urdf", "tests/robots/turtlebot3_waffle.urdf",
                            "models/diff_drive.urdf"}) {
    const RobotDescription robot = load_robot_description(test::source_dir() / model);
    EXPECT_EQ(indeterminate_drive_supports(robot), 0u) << model;
  }
}

// ROS's limiter applies a braking limit only beside max_acceleration, and a reverse speed limit
// only beside max_velocity: given alone, each limits nothing, and the check says so.
TEST(ScenarioChecks, ALimitThatActsOnlyWithItsMaxIsNamedWhenAlone) {
  EXPECT_EQ(only_warning(mixed({{"controller.limits.linear.max_deceleration", "0.5"}})),
            "controller.limits.linear.max_deceleration acts only with max_acceleration, as in "
            "ROS's limiter, and limits nothing without it");
  EXPECT_EQ(only_warning(mixed({{"controller.limits.angular.min_velocity", "0"}})),
            "controller.limits.angular.min_velocity acts only with max_velocity, as in ROS's "
            "limiter, and limits nothing without it");
  EXPECT_TRUE(scenario_warnings(mixed({{"controller.limits.linear.max_deceleration", "0.5"},
                                       {"controller.limits.linear.max_acceleration", "1"}}))
                  .empty());
}

// The carrot law's errors decay as e' = k e: a run shorter than three of its slowest time
// constants, 1/|k|, ends in its transient. mixed.yaml's k_l = -1 gives 1 s; -0.05 gives 20 s,
// and the 30 s run is shorter than 60 s.
TEST(ScenarioChecks, ARunShorterThanThreeTimeConstantsIsNamed) {
  EXPECT_TRUE(scenario_warnings(mixed({{"duration", "3.1"}, {"controller.k_l", "-1"}})).empty());
  EXPECT_EQ(only_warning(mixed({{"duration", "30"}, {"controller.k_l", "-0.05"}})),
            "duration = 30 s is shorter than three time constants of controller.k_l (1/|gain| "
            "= 20 s): the run ends before its errors can settle");
  // A controller without a linear error loop (pure pursuit) declares none: no such check.
  for (const std::string& w :
       scenario_warnings(mixed({{"duration", "30"}, {"controller.type", "pure_pursuit"}}))) {
    EXPECT_EQ(w.find("time constants"), std::string::npos) << w;
  }
}

// A Burger whose meshes are not here is drawn as its collision shapes: said once, where frames
// are drawn, and not otherwise.
TEST(ScenarioChecks, MeshesDrawnAsCollisionShapesAreSaidWhereFramesAreDrawn) {
  ::unsetenv("ROS_PACKAGE_PATH");  // a machine with the TurtleBot3 packages would find them
  const auto burger = test::source_dir() / "scenarios/turtlebot3_circle.yaml";
  EXPECT_TRUE(scenario_warnings(load_scenario(burger)).empty());
  const std::string warning = only_warning(load_scenario(burger, {{"render.enabled", "true"}}));
  EXPECT_EQ(warning.find("4 visual meshes not found (the first: "
                         "package://turtlebot3_description/meshes/bases/burger_base.stl)"),
            0u)
      << warning;
  EXPECT_NE(warning.find("frames draw those links' collision shapes"), std::string::npos);
}

}  // namespace
}  // namespace wmr
