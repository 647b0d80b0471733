#include "control/command_stage.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/diff_drive.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

constexpr double kCommandStep = 0.1;  // [s]
using test::kShippedGeometry;

// A carrot 1 m ahead of R at the origin, at rest.
const ReferenceSample kAhead{{1.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};

ControlDecision asking(const Twist& twist) { return {.request = twist}; }

TEST(LimitWheelSpeeds, ScalesBothWheelsByOneFactor) {
  WheelSpeeds wheels{40.0, -10.0};
  EXPECT_DOUBLE_EQ(limit_wheel_speeds(wheels, 20.0), 0.5);
  EXPECT_DOUBLE_EQ(wheels.right, 20.0);
  EXPECT_DOUBLE_EQ(wheels.left, -5.0);
  WheelSpeeds slow{3.0, 2.0};
  EXPECT_DOUBLE_EQ(limit_wheel_speeds(slow, 20.0), 1.0);
  EXPECT_DOUBLE_EQ(slow.right, 3.0);
}

TEST(CommandStage, WithoutLimitsPassesTheTwistAndLogsThePapersErrors) {
  CommandStage stage({kShippedGeometry, 0.25, std::nullopt, {}}, kCommandStep);
  const Pose2 pose{0.0, 0.0, 0.5};
  const ControlCommand c = stage.command(asking({0.3, 0.4}), pose, kAhead);
  EXPECT_EQ(c.twist.linear, 0.3);
  EXPECT_EQ(c.twist.angular, 0.4);
  // w_r,l = (v +- omega b / 2) / r.
  EXPECT_NEAR(c.wheels.right, (0.3 + 0.4 * 0.15) / 0.1, 1e-12);
  EXPECT_NEAR(c.wheels.left, (0.3 - 0.4 * 0.15) / 0.1, 1e-12);
  EXPECT_FALSE(c.limited() || c.drive_limited);
  // The carrot 1 m away at bearing 0, R heading 0.5 rad: e_l = 1 - rho, e_theta = -0.5.
  EXPECT_NEAR(c.errors.e_l, 0.75, 1e-15);
  EXPECT_NEAR(c.errors.e_theta, -0.5, 1e-15);
}

TEST(CommandStage, CarriesTheControllersGuardFlags) {
  CommandStage stage({kShippedGeometry, 0.05, std::nullopt, {}}, kCommandStep);
  ControlDecision decision = asking({0.1, 0.0});
  decision.guard_cos = true;
  const ControlCommand c = stage.command(decision, {}, kAhead);
  EXPECT_TRUE(c.guard_cos);
  EXPECT_FALSE(c.guard_distance);
}

TEST(CommandStage, WheelSpeedsGoThroughTheSameLimitAndGiveTheirTwist) {
  CommandStage stage({kShippedGeometry, 0.05, 10.0, {}}, kCommandStep);
  const ControlCommand c = stage.command({.request = WheelSpeeds{20.0, 5.0}}, {}, kAhead);
  EXPECT_DOUBLE_EQ(c.limit_scale, 0.5);
  EXPECT_DOUBLE_EQ(c.wheels.right, 10.0);
  EXPECT_DOUBLE_EQ(c.wheels.left, 2.5);
  // v = r (w_r + w_l) / 2, omega = r (w_r - w_l) / b, of the limited wheels.
  EXPECT_NEAR(c.twist.linear, 0.1 * 12.5 / 2, 1e-12);
  EXPECT_NEAR(c.twist.angular, 0.1 * 7.5 / 0.3, 1e-12);
}

TEST(CommandStage, DriveLimitsRampBothAxesAndSaySo) {
  DriveLimits limits;
  limits.linear.max_acceleration = 1.0;   // 0.1 m/s a step
  limits.angular.max_acceleration = 2.0;  // 0.2 rad/s a step
  CommandStage stage({kShippedGeometry, 0.05, std::nullopt, limits}, kCommandStep);
  const ControlCommand first = stage.command(asking({0.3, 0.4}), {}, kAhead);
  EXPECT_TRUE(first.drive_limited);
  EXPECT_NEAR(first.twist.linear, 0.1, 1e-12);
  EXPECT_NEAR(first.twist.angular, 0.2, 1e-12);
  // The wheels follow the limited twist: v = r (w_r + w_l) / 2, omega = r (w_r - w_l) / b.
  EXPECT_NEAR(0.1 * (first.wheels.right + first.wheels.left) / 2, 0.1, 1e-12);
  EXPECT_NEAR(0.1 * (first.wheels.right - first.wheels.left) / 0.3, 0.2, 1e-12);
  const ControlCommand second = stage.command(asking({0.3, 0.4}), {}, kAhead);
  EXPECT_TRUE(second.drive_limited);  // the linear axis still ramps; the angular one arrives
  EXPECT_NEAR(second.twist.linear, 0.2, 1e-12);
  EXPECT_NEAR(second.twist.angular, 0.4, 1e-12);
  const ControlCommand third = stage.command(asking({0.3, 0.4}), {}, kAhead);
  EXPECT_FALSE(third.drive_limited);  // 0.3 m/s is one step's ramp away: nothing is cut
  EXPECT_NEAR(third.twist.linear, 0.3, 1e-12);
}

TEST(CommandStage, DriveLimitsActOnWhatTheWheelLimitLetThrough) {
  // The wheel limit halves (2, 0) m/s-rad/s to (1, 0); the speed limit then cuts that to
  // 0.5, and the scale logged is the product of the two.
  DriveLimits limits;
  limits.linear.max_velocity = 0.5;  // [m/s]
  CommandStage stage({kShippedGeometry, 0.05, 10.0, limits}, kCommandStep);
  const ControlCommand c = stage.command(asking({2.0, 0.0}), {}, kAhead);
  EXPECT_TRUE(c.drive_limited);
  EXPECT_NEAR(c.twist.linear, 0.5, 1e-12);
  EXPECT_NEAR(c.wheels.right, 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.limit_scale, 0.5);
}

}  // namespace
}  // namespace wmr
