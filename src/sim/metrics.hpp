#pragma once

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

/// Running RMS and maximum of |x|; both NaN before the first value.
class RmsAndMax {
 public:
  void add(double x);
  double rms() const;
  double max() const;

 private:
  double sum_sq_ = 0.0;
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

/// Per-row distance [m] from R to the reference path; checks `stop` between blocks of rows.
std::vector<double> cross_track_distances(const RunLog& log, const Polyline& path,
                                          const StopToken& stop = {});

/// The metrics of a run. `cross_track` holds one distance per row.
RunMetrics compute_metrics(const RunLog& log, const std::vector<double>& cross_track,
                           double duration, const MetricsParams& params,
                           const StopToken& stop = {});

}  // namespace wmr
