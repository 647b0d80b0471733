#include "sim/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <limits>
#include <numbers>

#include "core/stop.hpp"
#include "sim/scoped_check_hook.hpp"
#include "trajectory/analytic.hpp"
#include "trajectory/path_fixtures.hpp"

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

// Errors past 1e154 m overflow their squares: the RMS was absent (infinite) where every value
// was finite. Its closed form: the RMS of {a, a, 2a} is a sqrt(2).
TEST(Metrics, TheRmsOfHugeErrorsIsFinite) {
  RmsAndMax huge;
  for (const double x : {1e307, -1e307, 2e307}) huge.add(x);
  EXPECT_DOUBLE_EQ(huge.rms(), 1e307 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(huge.max(), 2e307);
  RmsAndMax plain;  // and bit for bit the plain sum where it does not overflow
  for (const double x : {0.1, -0.3, 0.2}) plain.add(x);
  EXPECT_EQ(plain.rms(), std::sqrt((0.1 * 0.1 + 0.3 * 0.3 + 0.2 * 0.2) / 3.0));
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

// A robot that creeps from the centre of `laps` laps of a 2 m circle (a samples file's, that
// never quite close), one row per `per_row` vertices of the path, as the metric samples a
// run's path four times a row: the cross-track metric's worst case.
struct CentreOfLaps {
  RunLog log;
  Polyline path;
};
CentreOfLaps centre_of_laps(std::size_t rows, int laps) {
  RunLog log;
  log.plant = "kinematic";
  log.rows.resize(rows);
  for (std::size_t i = 0; i < rows; ++i) log.rows[i].pose = {1e-9 * static_cast<double>(i), 0, 0};
  return {std::move(log), test::laps_of_a_circle(4 * rows, laps)};
}

// The audit's case, scaled down: every row would test every one of the path's 12,000 segments
// (36 million tests; a million rows would take hours). Held to 512 tests a row (no floor),
// the work stops after the rows that budget proves, and the distances are absent rather than
// estimated. A row costs its 12,000 segments and up to 6,000 boxes (two per inner node of
// 1,500 leaves), so 1.5 million tests prove 85 to 128 rows.
TEST(CrossTrack, TheWorstCaseStopsAtItsBudgetWithTheDistancesAbsent) {
  const CentreOfLaps run = centre_of_laps(3000, 30);
  const CrossTrack track = cross_track_distances(run.log, run.path, {}, kCrossTrackTestsPerRow, 0);
  EXPECT_TRUE(track.absent);
  EXPECT_EQ(track.tests, kCrossTrackTestsPerRow * 3000);
  EXPECT_GE(track.proven_rows, 85u);
  EXPECT_LE(track.proven_rows, 128u);
  ASSERT_EQ(track.distances.size(), 3000u);
  for (const double d : track.distances) EXPECT_TRUE(std::isnan(d));
  // Without a budget the first 10 rows alone cost more than that budget of 10 rows would.
  CentreOfLaps few = centre_of_laps(3000, 30);
  few.log.rows.resize(10);
  const CrossTrack full =
      cross_track_distances(few.log, few.path, {}, std::numeric_limits<std::uint64_t>::max());
  EXPECT_FALSE(full.absent);
  EXPECT_EQ(full.proven_rows, 10u);
  EXPECT_GE(full.tests, 10u * 12'000u);
  EXPECT_DOUBLE_EQ(full.distances[9],
                   test::brute_force_distance(few.path, few.log.rows[9].pose.position()));
}

// A short run gets at least kCrossTrackMinTests in all: the same 3000 rows at the centre of 30
// laps (36 million tests) are all proven, and exact.
TEST(CrossTrack, AShortRunHasTheBudgetsFloor) {
  const CentreOfLaps run = centre_of_laps(3000, 30);
  const CrossTrack track = cross_track_distances(run.log, run.path);
  ASSERT_FALSE(track.absent);
  EXPECT_EQ(track.proven_rows, 3000u);
  EXPECT_GE(track.tests, 3000u * 12'000u);
  EXPECT_LE(track.tests, kCrossTrackMinTests);
  for (const std::size_t i : {0u, 1500u, 2999u}) {
    EXPECT_DOUBLE_EQ(track.distances[i],
                     test::brute_force_distance(run.path, run.log.rows[i].pose.position()))
        << i;
  }
}

// A robot that follows its path stays well inside the budget, and every distance is exact.
TEST(CrossTrack, AFollowedPathIsExactWellInsideTheBudget) {
  const auto sway = make_trajectory(SinusoidParams{{0.0, 0.0}, 1.0, 0.3, 0.2});
  const Polyline path = Polyline::sample(*sway, 40.0, 0.0125);
  RunLog log;
  for (int i = 0; i <= 800; ++i) {
    LogRow row;
    const Vec2 p = sway->at(0.05 * i).position + Vec2(0.01 * std::sin(0.1 * i), 0.02);
    row.pose = {p.x(), p.y(), 0.0};
    log.rows.push_back(row);
  }
  const CrossTrack track = cross_track_distances(log, path);
  EXPECT_FALSE(track.absent);
  EXPECT_LT(track.tests, 100u * log.rows.size());
  for (std::size_t i = 0; i < log.rows.size(); ++i) {
    EXPECT_DOUBLE_EQ(track.distances[i],
                     test::brute_force_distance(path, log.rows[i].pose.position()))
        << i;
  }
}

// An absent distance in any row makes the four cross-track metrics absent, not a figure over
// the other rows; the rest are as before.
TEST(Metrics, OneAbsentCrossTrackMakesTheCrossTrackMetricsAbsent) {
  const std::vector<double> track = {0.3, 0.4, std::nan(""), 0.0, 0.0};
  const RunMetrics m = compute_metrics(small_log(), track, 4.0, MetricsParams{2.0, 0.02});
  for (const double v : {m.rms_cross_track, m.max_cross_track, m.rms_cross_track_settled,
                         m.max_cross_track_settled}) {
    EXPECT_TRUE(std::isnan(v));
  }
  EXPECT_DOUBLE_EQ(m.max_abs_e_l, 0.3);
  EXPECT_DOUBLE_EQ(m.peak_wheel_speed, 8.0);
}

// Ctrl-C in this phase: a stop asked for before it stops it at once.
TEST(CrossTrack, StopsForAStopAskedBeforeIt) {
  const CentreOfLaps run = centre_of_laps(100, 2);
  StopSource source;
  source.request(SIGTERM);
  try {
    cross_track_distances(run.log, run.path, source.token());
    FAIL() << "the distances ran through the stop";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGTERM);
  }
}

// The stop checks of one run: (rows, tests) at each, and after how many checks to ask to stop.
std::vector<std::pair<std::size_t, std::uint64_t>> checks;
std::size_t stop_at_check = 0;
StopSource* hook_source = nullptr;

void record_check(std::size_t rows, std::uint64_t tests) {
  checks.emplace_back(rows, tests);
  if (checks.size() == stop_at_check) hook_source->request(SIGINT);
}

// Rows that each test every segment are checked for a stop by their tests, not only every
// 4096 rows: at most kCrossTrackTestsBetweenStopChecks and one row's tests apart. A stop asked
// for at a check is taken there, with no more work.
TEST(CrossTrack, ChecksForAStopEveryMillionTests) {
  const CentreOfLaps run = centre_of_laps(1000, 10);  // 4000 segments: 5000 tests a row
  StopSource source;
  hook_source = &source;
  const test::ScopedCheckHook hook(record_check);
  checks.clear();
  stop_at_check = 0;
  const CrossTrack track = cross_track_distances(run.log, run.path, source.token(),
                                                 std::numeric_limits<std::uint64_t>::max());
  ASSERT_FALSE(track.absent);
  ASSERT_GE(track.tests, 1000u * 4000u);
  ASSERT_GE(checks.size(), 4u);
  const std::uint64_t one_row = track.tests / 1000 + 1000;
  for (std::size_t k = 1; k < checks.size(); ++k) {
    EXPECT_LE(checks[k].second - checks[k - 1].second, kCrossTrackTestsBetweenStopChecks + one_row);
  }
  checks.clear();
  stop_at_check = 3;
  EXPECT_THROW(cross_track_distances(run.log, run.path, source.token(),
                                     std::numeric_limits<std::uint64_t>::max()),
               Interrupted);
  EXPECT_EQ(checks.size(), 3u);
}

}  // namespace
}  // namespace wmr
