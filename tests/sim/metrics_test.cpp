#include "sim/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wmr {
namespace {

// A hand-made log: e_l = 0.1, -0.3, 0.05, 0.01, -0.01 at t = 0..4 s, e_theta = 2 e_l.
RunLog small_log() {
  RunLog log;
  log.plant = "kinematic";
  const double e_l[] = {0.1, -0.3, 0.05, 0.01, -0.01};
  for (int k = 0; k < 5; ++k) {
    LogRow row;
    row.t = k;
    row.command.errors.e_l = e_l[k];
    row.command.errors.e_theta = 2 * e_l[k];
    row.command.errors.distance = 0.05 + e_l[k];  // rho = 0.05
    row.command.wheels = {1.0 * k, -2.0 * k};
    row.command.limit_scale = k == 4 ? 0.5 : 1.0;
    row.command.guard_cos = k == 1;
    log.rows.push_back(row);
  }
  return log;
}

TEST(Metrics, MatchTheHandWorkedValues) {
  const RunLog log = small_log();
  const std::vector<double> track = {0.3, 0.4, 0.0, 0.0, 0.0};
  MetricsParams params;
  params.transient = 2.0;
  params.settle_band = 0.02;
  const RunMetrics m = compute_metrics(log, track, 4.0, params);
  // RMS of e_l: sqrt((0.01 + 0.09 + 0.0025 + 0.0001 + 0.0001) / 5).
  EXPECT_NEAR(m.rms_e_l, std::sqrt(0.1027 / 5), 1e-15);
  EXPECT_DOUBLE_EQ(m.max_abs_e_l, 0.3);
  EXPECT_DOUBLE_EQ(m.max_abs_e_theta, 0.6);
  // After t = 2 s: 0.05, 0.01, -0.01.
  EXPECT_NEAR(m.rms_e_l_settled, std::sqrt(0.0027 / 3), 1e-15);
  EXPECT_DOUBLE_EQ(m.max_abs_e_l_settled, 0.05);
  EXPECT_DOUBLE_EQ(m.final_e_l, -0.01);
  EXPECT_DOUBLE_EQ(m.final_e_theta, -0.02);
  // The last row outside the 2 cm band is t = 2, so e_l has settled from t = 3.
  EXPECT_DOUBLE_EQ(m.settling_time_e_l, 3.0);
  EXPECT_NEAR(m.rms_cross_track, std::sqrt(0.25 / 5), 1e-15);
  EXPECT_DOUBLE_EQ(m.max_cross_track, 0.4);
  EXPECT_DOUBLE_EQ(m.rms_cross_track_settled, 0.0);
  EXPECT_DOUBLE_EQ(m.peak_wheel_speed, 8.0);
  // Distances 0.15, -0.25 (a made-up negative, counted by its size), 0.1, 0.06, 0.04.
  EXPECT_NEAR(m.rms_distance, std::sqrt((0.0225 + 0.0625 + 0.01 + 0.0036 + 0.0016) / 5), 1e-15);
  EXPECT_NEAR(m.rms_distance_settled, std::sqrt((0.01 + 0.0036 + 0.0016) / 3), 1e-15);
  EXPECT_DOUBLE_EQ(m.limited_fraction, 0.2);
  EXPECT_DOUBLE_EQ(m.guarded_fraction, 0.2);
}

TEST(Metrics, EndingOutsideTheBandMeansNeverSettled) {
  RunLog log = small_log();
  log.rows.back().command.errors.e_l = 0.5;
  const RunMetrics m = compute_metrics(log, std::vector<double>(5, 0.0), 4.0, {});
  EXPECT_TRUE(std::isnan(m.settling_time_e_l));
}

TEST(Metrics, DefaultTransientIsAQuarterOfTheDuration) {
  const RunMetrics m = compute_metrics(small_log(), std::vector<double>(5, 0.0), 40.0, {});
  EXPECT_DOUBLE_EQ(m.transient, 10.0);
  EXPECT_TRUE(std::isnan(m.rms_e_l_settled));  // no row at or after 10 s
}

}  // namespace
}  // namespace wmr

namespace wmr {
namespace {

// A run that failed before its first row has no values: NaN (null in JSON), not zeros.
TEST(Metrics, AreAbsentForARunWithoutRows) {
  const RunLog empty;
  const RunMetrics m = compute_metrics(empty, {}, 40.0, MetricsParams{});
  EXPECT_DOUBLE_EQ(m.transient, 10.0);
  for (const MetricField& f : m.fields()) {
    if (f.name == "transient") continue;
    EXPECT_TRUE(std::isnan(f.value)) << f.name << " = " << f.value;
  }
}

}  // namespace
}  // namespace wmr
