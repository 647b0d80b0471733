#include "core/angles.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace wmr {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(WrapAngle, KeepsAnglesInsideTheInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_angle(1.0), 1.0);
  EXPECT_DOUBLE_EQ(wrap_angle(-3.0), -3.0);
}

TEST(WrapAngle, MapsBothEndsOfTheCircleToPlusPi) {
  // The contract is (-pi, pi]: -pi itself and every odd multiple of pi land on +pi.
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(3.0 * kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-5.0 * kPi), kPi);
}

TEST(WrapAngle, RemovesWholeTurns) {
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - 2.0 * kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(-1.5 * kPi), 0.5 * kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(100.0 * kPi + 0.25), 0.25, 1e-12);
}

}  // namespace
}  // namespace wmr
