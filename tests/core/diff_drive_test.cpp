#include "core/diff_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_support.hpp"

namespace wmr {
namespace {

using std::numbers::pi;
using test::kShippedGeometry;

TEST(WheelsToTwist, MatchesEquationTwo) {
  // v = r (wr + wl) / 2 = 0.1 * 9 / 2 = 0.45 m/s; w = r (wr - wl) / b = 0.1 / 0.3 rad/s.
  const Twist twist = wheels_to_twist(kShippedGeometry, {5.0, 4.0});
  EXPECT_DOUBLE_EQ(twist.linear, 0.45);
  EXPECT_DOUBLE_EQ(twist.angular, 0.1 / 0.3);
}

TEST(WheelsToTwist, RoundTripsThroughTheInverse) {
  const WheelSpeeds wheels =
      twist_to_wheels(kShippedGeometry, wheels_to_twist(kShippedGeometry, {-3.5, 7.25}));
  EXPECT_NEAR(wheels.right, -3.5, 1e-14);
  EXPECT_NEAR(wheels.left, 7.25, 1e-14);
}

TEST(IntegrateUnicycle, StraightLineAlongTheHeading) {
  const Pose2 end = integrate_unicycle({1.0, 2.0, 0.3}, {0.5, 0.0}, 2.0);
  EXPECT_NEAR(end.x, 1.0 + std::cos(0.3), 1e-15);
  EXPECT_NEAR(end.y, 2.0 + std::sin(0.3), 1e-15);
  EXPECT_DOUBLE_EQ(end.theta, 0.3);
}

TEST(IntegrateUnicycle, SpinInPlaceOnlyTurns) {
  const Pose2 end = integrate_unicycle({1.0, -2.0, 0.1}, {0.0, 1.0}, 0.5);
  EXPECT_DOUBLE_EQ(end.x, 1.0);
  EXPECT_DOUBLE_EQ(end.y, -2.0);
  EXPECT_NEAR(end.theta, 0.6, 1e-15);
}

TEST(IntegrateUnicycle, QuarterCircleEndsWhereGeometrySays) {
  // v = 1 m/s, w = 0.5 rad/s: radius 2 m about (0, 2). A turn of pi/2 takes pi s and ends
  // at (2, 2) heading north.
  const Pose2 end = integrate_unicycle({0.0, 0.0, 0.0}, {1.0, 0.5}, pi);
  EXPECT_NEAR(end.x, 2.0, 1e-14);
  EXPECT_NEAR(end.y, 2.0, 1e-14);
  EXPECT_NEAR(end.theta, pi / 2.0, 1e-15);
}

TEST(IntegrateUnicycle, ManySmallStepsEqualOneBigArc) {
  // A constant twist is a circle, so splitting the step must not change the result.
  Pose2 stepped{0.5, 0.5, -1.0};
  for (int i = 0; i < 1000; ++i) stepped = integrate_unicycle(stepped, {0.3, -0.7}, 0.01);
  const Pose2 once = integrate_unicycle({0.5, 0.5, -1.0}, {0.3, -0.7}, 10.0);
  EXPECT_NEAR(stepped.x, once.x, 1e-12);
  EXPECT_NEAR(stepped.y, once.y, 1e-12);
  EXPECT_NEAR(stepped.theta, once.theta, 1e-12);
}

TEST(IntegrateUnicycle, TinyTurnRateIsContinuousWithTheStraightLine) {
  // The chord form has no 1/w: a turn of 1e-12 rad over the step moves the end by
  // ~ v dt * turn / 2 = 5e-13 m sideways from the straight line.
  const Pose2 straight = integrate_unicycle({0.0, 0.0, 0.2}, {1.0, 0.0}, 1.0);
  const Pose2 nearly = integrate_unicycle({0.0, 0.0, 0.2}, {1.0, 1e-12}, 1.0);
  EXPECT_NEAR(nearly.x, straight.x, 1e-12);
  EXPECT_NEAR(nearly.y, straight.y, 1e-12);
}

TEST(IntegrateUnicycle, SeriesAndSineAgreeAtTheirBoundary) {
  // The chord factor switches from its series to sin(u)/u at |u| = 0.1 (a turn of 0.2 rad);
  // both sides must give the closed-form arc endpoint R (sin(turn), 1 - cos(turn)).
  for (const double turn : {0.1999999999, 0.2, 0.2000000001, 0.05, 1.5}) {
    const Pose2 end = integrate_unicycle({0.0, 0.0, 0.0}, {1.0, turn}, 1.0);
    EXPECT_NEAR(end.x, std::sin(turn) / turn, 1e-15) << turn;
    EXPECT_NEAR(end.y, (1.0 - std::cos(turn)) / turn, 1e-15) << turn;
  }
}

}  // namespace
}  // namespace wmr
