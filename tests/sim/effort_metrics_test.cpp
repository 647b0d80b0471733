#include "sim/effort_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wmr {
namespace {

constexpr double kSampleStep = 0.05;  // [s]
constexpr double kFrequency = 0.25;   // f [Hz]
constexpr double kAmplitude = 4.0;    // A [rad/s]
constexpr double kPhase = 0.3;        // [rad], keeps the zero crossings off the sample times
constexpr int kPeriods = 2;           // M
constexpr double kLeftSpeed = 3.0;    // [rad/s], constant
constexpr double kWarmUp = 1.0;       // [s] of rows before the window, with a wild wheel

// omega_r = A sin(2 pi f t + phase) over M whole periods from t = kWarmUp, omega_l constant,
// the wheel-speed limit acting on every fourth row; before kWarmUp the right wheel jumps
// between +-100 rad/s, which the window must leave out.
RunLog sinusoid_log() {
  RunLog log;
  const int warm_rows = static_cast<int>(std::lround(kWarmUp / kSampleStep));
  const int rows = static_cast<int>(std::lround(kPeriods / (kFrequency * kSampleStep))) + 1;
  for (int k = -warm_rows; k < rows; ++k) {
    LogRow row;
    row.t = kWarmUp + k * kSampleStep;
    const double phase = 2 * std::numbers::pi * kFrequency * (row.t - kWarmUp) + kPhase;
    row.command.wheels = {k < 0 ? (k % 2 ? 100.0 : -100.0) : kAmplitude * std::sin(phase),
                          kLeftSpeed};
    row.command.limit_scale = k >= 0 && k % 4 == 0 ? 0.5 : 1.0;
    log.rows.push_back(row);
  }
  return log;
}

TEST(EffortMetrics, MatchTheClosedFormsOfASinusoidalWheel) {
  const EffortMetrics m = effort_metrics(sinusoid_log(), kWarmUp);
  // The difference of A sin(a k + c) is 2 A sin(a / 2) cos(a (k + 1/2) + c), a = 2 pi f dt;
  // over whole periods its square averages 2 A^2 sin^2(a / 2). The left wheel's rate is 0,
  // so the RMS over both wheels is A sin(pi f dt) / dt.
  const double expected =
      kAmplitude * std::sin(std::numbers::pi * kFrequency * kSampleStep) / kSampleStep;
  EXPECT_NEAR(m.rms_wheel_acceleration, expected, 1e-9 * expected);
  // A sine crosses zero twice a period; the constant left wheel never.
  EXPECT_EQ(m.wheel_reversals, 2u * kPeriods);
  // Rows k = 0, 4, ..., 160 of 161.
  EXPECT_DOUBLE_EQ(m.saturation_share, 41.0 / 161.0);
}

TEST(EffortMetrics, ASpeedThatRestsAtZeroIsNoReversal) {
  RunLog log;
  for (const double speed : {1.0, 0.0, 0.0, 1.0, 0.0, -1.0}) {
    LogRow row;
    row.t = static_cast<double>(log.rows.size());
    row.command.wheels = {speed, speed};
    log.rows.push_back(row);
  }
  const EffortMetrics m = effort_metrics(log, 0.0);
  EXPECT_EQ(m.wheel_reversals, 2u);  // 1 -> -1 once per wheel; the stops in between are not
  EXPECT_DOUBLE_EQ(m.saturation_share, 0.0);
}

TEST(EffortMetrics, AnEmptyWindowHasNoValues) {
  const EffortMetrics m = effort_metrics(sinusoid_log(), 1e3);
  EXPECT_TRUE(std::isnan(m.rms_wheel_acceleration));
  EXPECT_TRUE(std::isnan(m.saturation_share));
  EXPECT_EQ(m.wheel_reversals, 0u);
}

}  // namespace
}  // namespace wmr
