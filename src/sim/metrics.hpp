#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/stop.hpp"
#include "sim/run_log.hpp"
#include "trajectory/polyline.hpp"

namespace wmr {

/// How the metrics read a run.
struct MetricsParams {
  // Rows before this time [s] are the start-up transient, left out of the `*_settled` metrics.
  // Absent, a quarter of the duration.
  std::optional<double> transient;
  // e_l has settled once it stays within this band [m] until the end.
  double settle_band = 0.02;

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.transient, {.name = "transient",
                          .unit = "s",
                          .doc = "start-up window left out of the *_settled metrics; a quarter "
                                 "of the duration when absent",
                          .range = non_negative()});
    v.field(s.settle_band, {.name = "settle_band",
                            .unit = "m",
                            .doc = "e_l has settled once it stays inside this band",
                            .range = positive()});
  }
};

/// The value of a metric that has none (no rows, a run that ended early): NaN, written as
/// null in JSON and empty in CSV.
inline constexpr double kAbsent = std::numeric_limits<double>::quiet_NaN();

/// Running RMS and maximum of |x|; both NaN before the first value.
class RmsAndMax {
 public:
  void add(double x);
  double rms() const;
  double max() const;

 private:
  double sum_sq_ = 0.0;
  double scaled_sum_sq_ = 0.0;  // the squares over max_abs_'s, for values whose squares overflow
  double max_abs_ = 0.0;
  std::size_t count_ = 0;
};

/// The time [s] of the first row after which |value(row)| stays within `band` to the end:
/// 0 if it always did, NaN if the last row is outside.
double settling_time(const RunLog& log, double band, double (*value)(const LogRow&));

/// One named metric; NaN when absent.
struct MetricField {
  std::string name;
  std::string unit;  // "m", "rad", "s", "rad/s" or "" for a fraction
  double value = 0.0;
};

/// The figures that summarise one plant's run. Absent values (an e_l that never settles, a
/// window with no rows) are NaN and written as null / empty.
struct RunMetrics {
  double transient = 0.0;                // [s], the window actually used
  double rms_e_l = 0.0;                  // [m]
  double max_abs_e_l = 0.0;              // [m]
  double rms_e_theta = 0.0;              // [rad]
  double max_abs_e_theta = 0.0;          // [rad]
  double rms_e_l_settled = 0.0;          // [m], t >= transient
  double max_abs_e_l_settled = 0.0;      // [m]
  double rms_e_theta_settled = 0.0;      // [rad]
  double max_abs_e_theta_settled = 0.0;  // [rad]
  double final_e_l = 0.0;                // [m]
  double final_e_theta = 0.0;            // [rad]
  double settling_time_e_l = 0.0;        // [s], NaN if |e_l| ends outside the band
  double rms_cross_track = 0.0;          // [m], distance from R to the geometric reference path
  double max_cross_track = 0.0;          // [m]
  double rms_cross_track_settled = 0.0;  // [m]
  double max_cross_track_settled = 0.0;  // [m]: the whole run's maximum is often the start offset
  double rms_distance = 0.0;             // [m], from R to r(t): how well it keeps the schedule
  double rms_distance_settled = 0.0;     // [m]
  double peak_wheel_speed = 0.0;         // [rad/s], largest |omega| applied
  double limited_fraction = 0.0;         // share of steps where the wheel-speed limit acted
  double drive_limited_fraction = 0.0;   // share of steps where the drive limits acted
  double guarded_fraction = 0.0;         // share of steps where a singularity guard acted

  /// Every metric with its name and unit, in a fixed order, for tables and JSON.
  std::vector<MetricField> fields() const;
};

/// Summary of one plant-specific log channel: max |x|, mean and final value.
struct ChannelSummary {
  std::string name;
  double max_abs = 0.0;
  double mean = 0.0;
  double final = 0.0;
};

/// One summary per extra channel of the log, in channel order.
std::vector<ChannelSummary> summarise_channels(const RunLog& log);

/// The most box and segment tests (Polyline::distance) the cross-track distances of a run may
/// make, per row of its log, spent over the whole run; a run gets at least
/// kCrossTrackMinTests in all. Measured on the shipped scenarios, a robot that follows its
/// path needs 25 to 40 a row and 90 at most (a leaf of 8 segments and the boxes down to it); a
/// start 3 m off the path 60 a row, one at the centre of a circle 100, a 400 s spiral 200; each
/// pass of the path over the same ground adds about 30, so a path of many laps (a samples file
/// of a robot's recorded laps) needs that many times more. A robot that stays about as far
/// from long stretches of the path (near the centre of a circle of many laps) needs nearly
/// every box and segment a row: a million such rows once took hours. The budget bounds that at
/// 512 tests a row, 5 to 15 ns each: under 10 s for the longest run a scenario may ask for
/// (bench/kinematic_bench.cpp, BM_CrossTrackCentreOfLaps).
inline constexpr std::uint64_t kCrossTrackTestsPerRow = 512;

/// The budget of a short run: 2^26 tests, 0.3 to 1 s, so that a path of a hundred laps
/// tracked closely keeps its metric over thousands of rows (8,000 rows of 95 laps need 23
/// million).
inline constexpr std::uint64_t kCrossTrackMinTests = std::uint64_t{1} << 26;

/// Between two checks of the stop token the cross-track distances make at most this many tests
/// and one row's more (about 5 ms at most, and 30 ms for the row of a million-row run's path).
inline constexpr std::uint64_t kCrossTrackTestsBetweenStopChecks = 1u << 20;

/// Every row's distance [m] from R to the reference path, exact or absent.
struct CrossTrack {
  std::vector<double> distances;  // one per row; all NaN when absent
  std::uint64_t tests = 0;        // the box and segment tests made
  std::size_t proven_rows = 0;    // the rows whose distance was proven before any ran out
  bool absent = false;            // the budget ran out before every distance was proven
};

/// The cross-track distances of `log`'s rows within a budget of `tests_per_row` times its rows,
/// or `min_tests` if that is more (there is no approximate answer: they are all absent when it
/// runs out); checks `stop` between blocks of rows and of tests.
CrossTrack cross_track_distances(const RunLog& log, const Polyline& path,
                                 const StopToken& stop = {},
                                 std::uint64_t tests_per_row = kCrossTrackTestsPerRow,
                                 std::uint64_t min_tests = kCrossTrackMinTests);

/// Called where cross_track_distances checks its stop token, just before the check, with the
/// rows and tests done so far; none by default. It lets a test raise a stop, or count the
/// checks, at a known point of this phase, which a signal sent from outside could not hit.
using CrossTrackCheckHook = void (*)(std::size_t rows, std::uint64_t tests);
void set_cross_track_check_hook(CrossTrackCheckHook hook);

/// The warning of a run whose cross-track distances are absent, for PlantRun::warnings.
std::string cross_track_absent_warning(const RunLog& log);

/// The metrics of a run. `cross_track` holds one distance per row; the cross-track metrics are
/// absent (NaN) if any of them is.
RunMetrics compute_metrics(const RunLog& log, const std::vector<double>& cross_track,
                           double duration, const MetricsParams& params,
                           const StopToken& stop = {});

}  // namespace wmr
