#include "plant/kinematic/kinematic_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plant/runaway.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

using test::kShippedGeometry;

TEST(KinematicPlant, ConstantWheelSpeedsDriveACircle) {
  // w_r = 5, w_l = 4 rad/s: v = 0.45 m/s, w = 1/3 rad/s, radius (b/2)(wr+wl)/(wr-wl) = 1.35 m
  // about (0, 1.35). A full turn takes 2 pi / w = 6 pi s.
  KinematicPlant plant(kShippedGeometry);
  plant.reset({0.0, 0.0, 0.0});
  plant.apply({5.0, 4.0});
  for (int i = 0; i < 100; ++i) {
    plant.advance(0.05);
    const Pose2 p = plant.pose();
    EXPECT_NEAR(std::hypot(p.x, p.y - 1.35), 1.35, 1e-12);
  }
  KinematicPlant lap(kShippedGeometry);
  lap.reset({0.0, 0.0, 0.0});
  lap.apply({5.0, 4.0});
  lap.advance(6.0 * std::numbers::pi);
  EXPECT_NEAR(lap.pose().x, 0.0, 1e-12);
  EXPECT_NEAR(lap.pose().y, 0.0, 1e-12);
}

TEST(KinematicPlant, ResetStopsTheWheels) {
  KinematicPlant plant(kShippedGeometry);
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
  KinematicPlant plant(kShippedGeometry);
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
  KinematicPlant plant(kShippedGeometry, nullptr, RunawayLimits{9.0, 60.0});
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

// A huge command is named in readable digits: fixed notation once ran out of room for 1e100
// and let garbage bytes into the message ("moves at 0.000").
TEST(KinematicPlant, NamesAHugeRunawaySpeedInScientificNotation) {
  KinematicPlant plant(kShippedGeometry, nullptr, RunawayLimits{9.0, 60.0});
  plant.reset({});
  plant.apply({1e101, 1e101});  // v = r w = 1e100 m/s
  ASSERT_TRUE(plant.fault());
  EXPECT_EQ(*plant.fault(),
            "the robot ran away: the chassis moves at 1.00e+100 m/s (limit 9 m/s; first seen "
            "at t = 0.000 s)");
}

// Every physics plant's words for a fault: the measured value always reads as past its limit.
TEST(PlantFaults, NameTheValueWithTheDigitsThatShowItPastTheLimit) {
  EXPECT_EQ(*runaway_fault({0.2500001, 60.0}, 0.25000012, 0.0, 1.0),
            "the robot ran away: the chassis moves at 0.25000012 m/s (limit 0.2500001 m/s; first "
            "seen at t = 1.000 s)");
  PhysicsParams physics;
  physics.max_tilt = 1e-9;
  EXPECT_EQ(*posture_fault(2e-9, 0.0, physics, 0.5),
            "the robot flipped: the chassis is tilted 1.15e-07 deg (limit 5.7295779513082324e-08 "
            "deg; first seen at t = 0.500 s)");
  physics = PhysicsParams{};
  physics.max_height_change = 1e-12;
  EXPECT_EQ(*posture_fault(0.0, -2e-12, physics, 0.0),
            "the robot sank into the ground: R is 2e-12 m below its resting height (limit 1e-12 m; "
            "first seen at t = 0.000 s)");
  EXPECT_FALSE(posture_fault(0.1, 0.01, PhysicsParams{}, 0.0));
}

// The lag's closed forms from rest toward a constant target c, over time t with tau:
// w(t) = c (1 - e^(-t/tau)), and its integral c (t - tau (1 - e^(-t/tau))).
double lagged_speed(double c, double t, double tau) { return c * -std::expm1(-t / tau); }
double lagged_angle(double c, double t, double tau) {
  return c * (t - tau * -std::expm1(-t / tau));
}

// A motor time constant as large as a double holds is valid (the wheels barely move); the
// mean over a sub-step once overflowed to infinity and made the pose NaN at the first step.
TEST(KinematicPlant, StaysFiniteWithTheLargestMotorTimeConstant) {
  KinematicPlant plant(kShippedGeometry, nullptr, std::nullopt, 1e308);
  plant.reset({});
  plant.apply({10.0, 10.0});
  plant.advance(0.05);
  const Pose2 pose = plant.pose();
  ASSERT_TRUE(std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.theta));
  // r * lagged_angle(10 rad/s, 0.05 s, 1e308 s) = r c t^2 / (2 tau): 1e-311 m.
  EXPECT_NEAR(pose.x, 0.1 * lagged_angle(10.0, 0.05, 1e308), 1e-15);
  EXPECT_LT(std::abs(pose.x), 1e-300);
}

TEST(KinematicPlant, LaggingWheelsFollowTheFirstOrderStepResponse) {
  constexpr double kTau = 0.2;  // [s]
  KinematicPlant plant(kShippedGeometry, nullptr, std::nullopt, kTau);
  plant.reset({0.0, 0.0, 0.0});
  plant.apply({4.0, 4.0});
  for (int k = 1; k <= 40; ++k) {
    plant.advance(0.05);
    const double t = 0.05 * k;
    EXPECT_NEAR(plant.wheel_speeds().right, lagged_speed(4.0, t, kTau), 1e-12);
    // Straight ahead, x = r times the wheel's angle.
    EXPECT_NEAR(plant.pose().x, 0.1 * lagged_angle(4.0, t, kTau), 1e-12) << "t = " << t;
    EXPECT_NEAR(plant.pose().y, 0.0, 1e-15);
  }
}

TEST(KinematicPlant, LaggingWheelsTurnInPlaceByTheIntegratedRate) {
  // theta = (r / b) (angle_r - angle_l), exact whatever the sub-steps.
  constexpr double kTau = 0.05;  // [s]
  KinematicPlant plant(kShippedGeometry, nullptr, std::nullopt, kTau);
  plant.reset({1.0, 2.0, 0.0});
  plant.apply({3.0, -3.0});
  plant.advance(0.3);
  const double expected = (0.1 / 0.3) * 2.0 * lagged_angle(3.0, 0.3, kTau);
  EXPECT_NEAR(plant.pose().theta, expected, 1e-12);
  EXPECT_NEAR(plant.pose().x, 1.0, 1e-12);
  EXPECT_NEAR(plant.pose().y, 2.0, 1e-12);
}

TEST(KinematicPlant, ALaggingArcConvergesToTheFineStepIntegral) {
  // Unequal wheels: no closed form for the position. Its sub-step integration must agree
  // with the same lag integrated in steps a hundred times finer.
  constexpr double kTau = 0.1;  // [s]
  KinematicPlant plant(kShippedGeometry, nullptr, std::nullopt, kTau);
  KinematicPlant fine(kShippedGeometry, nullptr, std::nullopt, kTau);
  plant.reset({});
  fine.reset({});
  plant.apply({5.0, 2.0});
  fine.apply({5.0, 2.0});
  plant.advance(1.0);
  for (int i = 0; i < 1000; ++i) fine.advance(1e-3);
  EXPECT_NEAR(plant.pose().x, fine.pose().x, 1e-5);
  EXPECT_NEAR(plant.pose().y, fine.pose().y, 1e-5);
  EXPECT_NEAR(plant.pose().theta, fine.pose().theta, 1e-12);
}

}  // namespace
}  // namespace wmr
