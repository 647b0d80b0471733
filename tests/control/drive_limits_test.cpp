#include "control/drive_limits.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wmr {
namespace {

constexpr double kLimiterStep = 0.1;  // [s]
constexpr std::optional<double> kNone;

AxisLimits axis(std::optional<double> velocity, std::optional<double> acceleration,
                std::optional<double> deceleration, std::optional<double> jerk) {
  return {velocity, acceleration, deceleration, jerk};
}

TEST(AxisLimiter, WithoutLimitsPassesTheCommandThrough) {
  AxisLimiter limiter{AxisLimits{}};
  EXPECT_EQ(limiter.limit(3.0, kLimiterStep), 3.0);
  EXPECT_EQ(limiter.limit(-7.0, kLimiterStep), -7.0);
}

TEST(AxisLimiter, ClampsTheVelocityEitherWay) {
  AxisLimiter limiter{axis(0.5, kNone, kNone, kNone)};
  EXPECT_EQ(limiter.limit(2.0, kLimiterStep), 0.5);
  EXPECT_EQ(limiter.limit(-2.0, kLimiterStep), -0.5);
}

TEST(AxisLimiter, AStepFromRestRampsAtTheAcceleration) {
  // 0.5 m/s^2 at 0.1 s a step: v_k = 0.05 k until it reaches the asked 1 m/s at k = 20.
  AxisLimiter limiter{axis(kNone, 0.5, kNone, kNone)};
  for (int k = 1; k <= 25; ++k) {
    EXPECT_NEAR(limiter.limit(1.0, kLimiterStep), std::min(0.05 * k, 1.0), 1e-12) << "step " << k;
  }
}

TEST(AxisLimiter, BrakingUsesTheDecelerationNotTheAcceleration) {
  AxisLimiter limiter{axis(kNone, 0.5, 2.0, kNone)};
  for (int k = 0; k < 30; ++k) limiter.limit(1.0, kLimiterStep);  // at 1 m/s
  // 2 m/s^2: 0.2 m/s a step down to rest.
  for (int k = 1; k <= 6; ++k) {
    EXPECT_NEAR(limiter.limit(0.0, kLimiterStep), std::max(1.0 - 0.2 * k, 0.0), 1e-12)
        << "step " << k;
  }
}

TEST(AxisLimiter, TheJerkRampsTheAccelerationWhileSpeedingUp) {
  // Jerk 1 m/s^3: a_k = 0.1 k m/s^2 until the 0.5 m/s^2 limit at k = 5, so
  // v_k = sum of a_i dt = 0.005 k (k + 1) for k <= 5, then 0.15 + 0.05 (k - 5). No factor 2.
  AxisLimiter limiter{axis(kNone, 0.5, kNone, 1.0)};
  for (int k = 1; k <= 10; ++k) {
    const double expected = k <= 5 ? 0.005 * k * (k + 1) : 0.15 + 0.05 * (k - 5);
    EXPECT_NEAR(limiter.limit(10.0, kLimiterStep), expected, 1e-12) << "step " << k;
  }
}

TEST(AxisLimiter, TheJerkNeverHoldsBackBraking) {
  AxisLimiter limiter{axis(kNone, kNone, 2.0, 1e-3)};
  double v = 0.0;
  for (int k = 0; k < 2000 && v < 1.0; ++k) v = limiter.limit(1.0, kLimiterStep);
  ASSERT_NEAR(v, 1.0, 1e-9);
  EXPECT_NEAR(limiter.limit(0.0, kLimiterStep), 0.8, 1e-9);  // the full deceleration at once
}

TEST(AxisLimiter, AReversalBrakesToZeroThenSpeedsUpForTheRestOfThePeriod) {
  // From +0.5 m/s toward -0.5 at 10 m/s^2 braking and 2 m/s^2 speeding up, 0.1 s a period:
  // 0.05 s to stop, then 0.05 s at 2 m/s^2 reach -0.1; the next period adds -0.2.
  AxisLimiter limiter{axis(kNone, 2.0, 10.0, kNone)};
  for (int k = 0; k < 10; ++k) limiter.limit(0.5, kLimiterStep);
  EXPECT_NEAR(limiter.limit(-0.5, kLimiterStep), -0.1, 1e-12);
  EXPECT_NEAR(limiter.limit(-0.5, kLimiterStep), -0.3, 1e-12);
  // A reversal the limits allow within one period is not cut at all.
  AxisLimiter roomy{axis(kNone, 100.0, 100.0, kNone)};
  roomy.limit(0.5, kLimiterStep);
  EXPECT_EQ(roomy.limit(-0.5, kLimiterStep), -0.5);
}

TEST(AxisLimiter, AfterAReversalTheJerkRampStartsFromRest) {
  // Jerk 1 m/s^3 and 2 m/s^2 braking at 0.1 s: from +1 m/s it brakes 0.2 m/s a step to zero,
  // then speeds up backwards as from rest, v_k = -0.005 k (k + 1), the braking not counted.
  AxisLimiter limiter{axis(kNone, kNone, 2.0, 1.0)};
  double v = 0.0;
  for (int k = 0; k < 100 && v < 1.0; ++k) v = limiter.limit(1.0, kLimiterStep);
  ASSERT_NEAR(v, 1.0, 1e-12);
  for (const double expected : {0.8, 0.6, 0.4, 0.2, 0.0}) {
    EXPECT_NEAR(limiter.limit(-1.0, kLimiterStep), expected, 1e-12);
  }
  for (int k = 1; k <= 5; ++k) {
    EXPECT_NEAR(limiter.limit(-1.0, kLimiterStep), -0.005 * k * (k + 1), 1e-12) << "step " << k;
  }
}

TEST(AxisLimiter, ResetForgetsThePreviousCommands) {
  AxisLimiter limiter{axis(kNone, 0.5, kNone, kNone)};
  for (int k = 0; k < 5; ++k) limiter.limit(1.0, kLimiterStep);
  limiter.reset();
  EXPECT_NEAR(limiter.limit(1.0, kLimiterStep), 0.05, 1e-12);
}

}  // namespace
}  // namespace wmr
