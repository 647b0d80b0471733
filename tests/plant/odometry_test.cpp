#include "plant/odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_support.hpp"

namespace wmr {
namespace {

using test::kShippedGeometry;

// Equal travel: a straight line of r * travel along the heading.
TEST(Odometry, EqualTravelGoesStraightAlongTheHeading) {
  Odometry odometry(kShippedGeometry);
  odometry.reset({1.0, 2.0, std::numbers::pi / 6});
  odometry.update(4.0, 4.0);  // 0.4 m
  EXPECT_NEAR(odometry.pose().x, 1.0 + 0.4 * std::cos(std::numbers::pi / 6), 1e-15);
  EXPECT_NEAR(odometry.pose().y, 2.0 + 0.4 * std::sin(std::numbers::pi / 6), 1e-15);
  EXPECT_NEAR(odometry.pose().theta, std::numbers::pi / 6, 1e-15);
}

// Opposite travel: a turn in place by r (right - left) / b.
TEST(Odometry, OppositeTravelTurnsInPlace) {
  Odometry odometry(kShippedGeometry);
  odometry.reset({});
  odometry.update(0.75, -0.75);  // 0.1 * 1.5 / 0.3 = 0.5 rad
  EXPECT_NEAR(odometry.pose().x, 0.0, 1e-15);
  EXPECT_NEAR(odometry.pose().y, 0.0, 1e-15);
  EXPECT_NEAR(odometry.pose().theta, 0.5, 1e-15);
}

// A steady ratio of travels is an arc of radius (b/2)(R + L)/(R - L) about (0, rho): after a
// turn phi the pose is (rho sin phi, rho (1 - cos phi), phi), however the travel is split.
TEST(Odometry, SteadyRatioFollowsTheClosedFormArc) {
  const double right = 5.0, left = 4.0;                                      // [rad] per update
  const double rho = 0.15 * (right + left) / (right - left);                 // 1.35 m
  const double turn = kShippedGeometry.wheel_radius * (right - left) / 0.3;  // [rad] per update
  for (const int updates : {1, 10, 1000}) {
    Odometry odometry(kShippedGeometry);
    odometry.reset({});
    for (int k = 0; k < updates; ++k) {
      odometry.update(right * 20.0 / updates, left * 20.0 / updates);
    }
    const double phi = 20.0 * turn;  // 6.67 rad, past a full turn
    EXPECT_NEAR(odometry.pose().x, rho * std::sin(phi), 1e-12) << updates;
    EXPECT_NEAR(odometry.pose().y, rho * (1.0 - std::cos(phi)), 1e-12) << updates;
    EXPECT_NEAR(std::remainder(odometry.pose().theta - phi, 2 * std::numbers::pi), 0.0, 1e-12);
  }
}

// A robot that believes its wheels 2 % larger reckons 2 % farther.
TEST(Odometry, ABelievedRadiusScalesTheDistance) {
  Odometry believed({0.102, 0.3});
  believed.reset({});
  believed.update(10.0, 10.0);
  EXPECT_NEAR(believed.pose().x, 1.02, 1e-12);
}

}  // namespace
}  // namespace wmr
