#include "plant/kinematic_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plant/runaway.hpp"

namespace wmr {
namespace {

const DiffDriveGeometry kPaperRobot{0.1, 0.3};

TEST(KinematicPlant, ConstantWheelSpeedsDriveACircle) {
  // w_r = 5, w_l = 4 rad/s: v = 0.45 m/s, w = 1/3 rad/s, radius (b/2)(wr+wl)/(wr-wl) = 1.35 m
  // about (0, 1.35). A full turn takes 2 pi / w = 6 pi s.
  KinematicPlant plant(kPaperRobot);
  plant.reset({0.0, 0.0, 0.0});
  plant.apply({5.0, 4.0});
  for (int i = 0; i < 100; ++i) {
    plant.advance(0.05);
    const Pose2 p = plant.pose();
    EXPECT_NEAR(std::hypot(p.x, p.y - 1.35), 1.35, 1e-12);
  }
  KinematicPlant lap(kPaperRobot);
  lap.reset({0.0, 0.0, 0.0});
  lap.apply({5.0, 4.0});
  lap.advance(6.0 * std::numbers::pi);
  EXPECT_NEAR(lap.pose().x, 0.0, 1e-12);
  EXPECT_NEAR(lap.pose().y, 0.0, 1e-12);
}

TEST(KinematicPlant, ResetStopsTheWheels) {
  KinematicPlant plant(kPaperRobot);
  plant.reset({0.0, 0.0, 0.0});
  plant.apply({5.0, 5.0});
  plant.reset({1.0, 2.0, 0.5});
  plant.advance(1.0);
  EXPECT_DOUBLE_EQ(plant.pose().x, 1.0);
  EXPECT_DOUBLE_EQ(plant.pose().y, 2.0);
  EXPECT_DOUBLE_EQ(plant.pose().theta, 0.5);
}

TEST(KinematicPlant, OppositeWheelsSpinInPlace) {
  // w = r (wr - wl) / b = 0.1 * 4 / 0.3 rad/s.
  KinematicPlant plant(kPaperRobot);
  plant.reset({0.5, 0.5, 0.0});
  plant.apply({2.0, -2.0});
  plant.advance(0.75);
  EXPECT_DOUBLE_EQ(plant.pose().x, 0.5);
  EXPECT_DOUBLE_EQ(plant.pose().y, 0.5);
  EXPECT_NEAR(plant.pose().theta, 0.1 * 4.0 / 0.3 * 0.75, 1e-14);
}

}  // namespace
}  // namespace wmr

namespace wmr {
namespace {

// The runaway fault of the physics plants, on the ideal one: a command past the limit is
// reported once, with the time it was applied, and the first report is kept.
TEST(KinematicPlant, ReportsARunawayCommandAsTheFirstFault) {
  KinematicPlant plant(kPaperRobot, nullptr, RunawayLimits{9.0, 60.0});
  plant.reset({});
  plant.apply({50.0, 50.0});  // v = r w = 5 m/s, under 9
  plant.advance(0.05);
  EXPECT_FALSE(plant.fault());
  plant.apply({100.0, 80.0});  // v = 9 m/s exactly, w = 0.1 * 20 / 0.3 = 6.7 rad/s: on the limit
  plant.advance(0.05);
  EXPECT_FALSE(plant.fault());
  plant.apply({100.0, -100.0});  // v = 0, w = 0.1 * 200 / 0.3 = 66.67 rad/s > 60
  ASSERT_TRUE(plant.fault());
  EXPECT_EQ(*plant.fault(),
            "the robot ran away: the chassis turns at 66.67 rad/s (limit 60 rad/s; first seen "
            "at t = 0.100 s)");
  plant.apply({200.0, 200.0});
  EXPECT_NE(plant.fault()->find("turns at 66.67"), std::string::npos);
  plant.reset({});
  EXPECT_FALSE(plant.fault());
}

}  // namespace
}  // namespace wmr
