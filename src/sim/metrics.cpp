#include "sim/metrics.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

#include "core/stop.hpp"

namespace wmr {

namespace {

// Long runs' metrics take seconds; Ctrl-C is honoured between blocks of rows, and within the
// cross-track distances also between blocks of tests (kCrossTrackTestsBetweenStopChecks).
constexpr std::size_t kRowsBetweenInterruptChecks = 4096;
constexpr std::uint64_t kMaxTests = std::numeric_limits<std::uint64_t>::max();

double e_l_of(const LogRow& row) { return row.command.errors.e_l; }

std::atomic<CrossTrackCheckHook> check_hook{nullptr};

}  // namespace

void RmsAndMax::add(double x) {
  sum_sq_ += x * x;
  const double magnitude = std::abs(x);
  if (magnitude > max_abs_) {
    scaled_sum_sq_ = 1.0 + scaled_sum_sq_ * (max_abs_ / magnitude) * (max_abs_ / magnitude);
    max_abs_ = magnitude;
  } else if (magnitude > 0.0) {
    scaled_sum_sq_ += (magnitude / max_abs_) * (magnitude / max_abs_);
  }
  ++count_;
}

double RmsAndMax::rms() const {
  if (!count_) return kAbsent;
  const auto count = static_cast<double>(count_);
  // The plain sum, bit for bit as it always was, unless its squares overflowed (errors past
  // 1e154 m): then the same mean from squares scaled by the largest.
  if (std::isfinite(sum_sq_) || !std::isfinite(max_abs_)) return std::sqrt(sum_sq_ / count);
  return max_abs_ * std::sqrt(scaled_sum_sq_ / count);
}

double RmsAndMax::max() const { return count_ ? max_abs_ : kAbsent; }

double settling_time(const RunLog& log, double band, double (*value)(const LogRow&)) {
  // Scanning backwards finds the last row outside the band.
  for (std::size_t i = log.rows.size(); i-- > 0;) {
    if (std::abs(value(log.rows[i])) > band) {
      return i + 1 < log.rows.size() ? log.rows[i + 1].t : kAbsent;
    }
  }
  return 0.0;
}

std::vector<MetricField> RunMetrics::fields() const {
  return {
      {"transient", "s", transient},
      {"rms_e_l", "m", rms_e_l},
      {"max_abs_e_l", "m", max_abs_e_l},
      {"rms_e_theta", "rad", rms_e_theta},
      {"max_abs_e_theta", "rad", max_abs_e_theta},
      {"rms_e_l_settled", "m", rms_e_l_settled},
      {"max_abs_e_l_settled", "m", max_abs_e_l_settled},
      {"rms_e_theta_settled", "rad", rms_e_theta_settled},
      {"max_abs_e_theta_settled", "rad", max_abs_e_theta_settled},
      {"final_e_l", "m", final_e_l},
      {"final_e_theta", "rad", final_e_theta},
      {"settling_time_e_l", "s", settling_time_e_l},
      {"rms_cross_track", "m", rms_cross_track},
      {"max_cross_track", "m", max_cross_track},
      {"rms_cross_track_settled", "m", rms_cross_track_settled},
      {"max_cross_track_settled", "m", max_cross_track_settled},
      {"rms_distance", "m", rms_distance},
      {"rms_distance_settled", "m", rms_distance_settled},
      {"peak_wheel_speed", "rad/s", peak_wheel_speed},
      {"limited_fraction", "", limited_fraction},
      {"drive_limited_fraction", "", drive_limited_fraction},
      {"guarded_fraction", "", guarded_fraction},
  };
}

std::vector<ChannelSummary> summarise_channels(const RunLog& log) {
  std::vector<ChannelSummary> out;
  const std::size_t rows = log.rows.size();
  for (std::size_t c = 0; c < log.extra_names.size(); ++c) {
    ChannelSummary s{log.extra_names[c], kAbsent, kAbsent, kAbsent};
    if (rows > 0) {
      double sum = 0.0;
      s.max_abs = 0.0;
      for (std::size_t i = 0; i < rows; ++i) {
        const double v = log.extras_of(i)[c];
        sum += v;
        s.max_abs = std::max(s.max_abs, std::abs(v));
      }
      s.mean = sum / static_cast<double>(rows);
      s.final = log.extras_of(rows - 1)[c];
    }
    out.push_back(s);
  }
  return out;
}

CrossTrack cross_track_distances(const RunLog& log, const Polyline& path, const StopToken& stop,
                                 std::uint64_t tests_per_row, std::uint64_t min_tests) {
  CrossTrack track;
  const std::size_t rows = log.rows.size();
  // Saturates rather than wraps for an absurd tests_per_row.
  const std::uint64_t budget = std::max(
      min_tests, rows == 0 || tests_per_row <= kMaxTests / rows ? tests_per_row * rows : kMaxTests);
  std::uint64_t left = budget;
  std::uint64_t next_check = 0;  // the tests made when `stop` is next checked
  track.distances.reserve(rows);
  std::size_t hint = 0;  // successive positions are near one another: start where the last was
  for (std::size_t i = 0; i < rows; ++i) {
    // A row can cost up to every box and segment, so the checks come by tests as well as rows.
    if (i % kRowsBetweenInterruptChecks == 0 || budget - left >= next_check) {
      if (const CrossTrackCheckHook hook = check_hook.load()) hook(i, budget - left);
      stop.throw_if_stopped();
      next_check = budget - left + kCrossTrackTestsBetweenStopChecks;
    }
    const std::optional<double> d = path.distance(log.rows[i].pose.position(), hint, left);
    if (!d) {
      track.proven_rows = i;
      track.distances.assign(rows, kAbsent);
      track.tests = budget;
      track.absent = true;
      return track;
    }
    track.distances.push_back(*d);
  }
  track.tests = budget - left;
  track.proven_rows = rows;
  return track;
}

void set_cross_track_check_hook(CrossTrackCheckHook hook) { check_hook.store(hook); }

std::string cross_track_absent_warning(const RunLog& log) {
  return "the cross-track distances are absent (null in summary.json, nan in " + log.plant +
         ".csv): proving which part of the path is nearest took more than the budget of " +
         std::to_string(kCrossTrackTestsPerRow) + " box and segment tests a row (and at least " +
         std::to_string(kCrossTrackMinTests) +
         " in all), as when the robot stays about as far from long stretches of the path (near "
         "the centre of a circle of many laps)";
}

RunMetrics compute_metrics(const RunLog& log, const std::vector<double>& cross_track,
                           double duration, const MetricsParams& params, const StopToken& stop) {
  RunMetrics m;
  m.transient = params.transient.value_or(0.25 * duration);
  RmsAndMax e_l, e_theta, e_l_settled, e_theta_settled, track, track_settled, distance,
      distance_settled;
  std::size_t limited = 0;
  std::size_t drive_limited = 0;
  std::size_t guarded = 0;
  bool track_absent = false;
  m.settling_time_e_l = settling_time(log, params.settle_band, e_l_of);

  for (std::size_t i = 0; i < log.rows.size(); ++i) {
    if (i % kRowsBetweenInterruptChecks == 0) stop.throw_if_stopped();
    const LogRow& row = log.rows[i];
    const ControlCommand& c = row.command;
    e_l.add(c.errors.e_l);
    e_theta.add(c.errors.e_theta);
    // A figure over some of the rows would pass for one over all of them.
    track_absent = track_absent || std::isnan(cross_track[i]);
    track.add(cross_track[i]);
    distance.add(c.errors.distance);
    if (row.t >= m.transient) {
      distance_settled.add(c.errors.distance);
      e_l_settled.add(c.errors.e_l);
      e_theta_settled.add(c.errors.e_theta);
      track_settled.add(cross_track[i]);
    }
    m.peak_wheel_speed =
        std::max({m.peak_wheel_speed, std::abs(c.wheels.right), std::abs(c.wheels.left)});
    limited += c.limited();
    drive_limited += c.drive_limited;
    guarded += c.guard_cos || c.guard_distance;
  }
  m.rms_e_l = e_l.rms();
  m.max_abs_e_l = e_l.max();
  m.rms_e_theta = e_theta.rms();
  m.max_abs_e_theta = e_theta.max();
  m.rms_e_l_settled = e_l_settled.rms();
  m.max_abs_e_l_settled = e_l_settled.max();
  m.rms_e_theta_settled = e_theta_settled.rms();
  m.max_abs_e_theta_settled = e_theta_settled.max();
  m.rms_cross_track = track.rms();
  m.max_cross_track = track.max();
  m.rms_cross_track_settled = track_settled.rms();
  m.max_cross_track_settled = track_settled.max();
  if (track_absent) {
    m.rms_cross_track = m.max_cross_track = kAbsent;
    m.rms_cross_track_settled = m.max_cross_track_settled = kAbsent;
  }
  m.rms_distance = distance.rms();
  m.rms_distance_settled = distance_settled.rms();
  if (log.rows.empty()) {
    // A run that failed before its first row has no values, not zeros.
    m.final_e_l = m.final_e_theta = m.settling_time_e_l = kAbsent;
    m.peak_wheel_speed = m.limited_fraction = m.guarded_fraction = kAbsent;
    m.drive_limited_fraction = kAbsent;
    return m;
  }
  const auto rows = static_cast<double>(log.rows.size());
  m.limited_fraction = static_cast<double>(limited) / rows;
  m.drive_limited_fraction = static_cast<double>(drive_limited) / rows;
  m.guarded_fraction = static_cast<double>(guarded) / rows;
  m.final_e_l = log.rows.back().command.errors.e_l;
  m.final_e_theta = log.rows.back().command.errors.e_theta;
  return m;
}

}  // namespace wmr
