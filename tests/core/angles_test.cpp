#include "core/angles.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace wmr {
namespace {

using std::numbers::pi;

TEST(WrapAngle, KeepsAnglesInsideTheInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_angle(1.0), 1.0);
  EXPECT_DOUBLE_EQ(wrap_angle(-3.0), -3.0);
}

TEST(WrapAngle, MapsBothEndsOfTheCircleToPlusPi) {
  // The contract is (-pi, pi]: -pi itself and every odd multiple of pi land on +pi.
  EXPECT_DOUBLE_EQ(wrap_angle(pi), pi);
  EXPECT_DOUBLE_EQ(wrap_angle(-pi), pi);
  EXPECT_DOUBLE_EQ(wrap_angle(3.0 * pi), pi);
  EXPECT_DOUBLE_EQ(wrap_angle(-5.0 * pi), pi);
}

TEST(WrapAngle, RemovesWholeTurns) {
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - 2.0 * pi, 1e-15);
  EXPECT_NEAR(wrap_angle(-1.5 * pi), 0.5 * pi, 1e-15);
  EXPECT_NEAR(wrap_angle(100.0 * pi + 0.25), 0.25, 1e-12);
}

}  // namespace
}  // namespace wmr
