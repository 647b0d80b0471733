#include "sim/physics_warnings.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/format.hpp"

namespace wmr {

namespace {

std::string percent(double share) { return format_decimal(100 * share, 0) + " %"; }

struct Slide {
  double start = 0.0;     // [s]
  double duration = 0.0;  // [s]
  double peak = 0.0;      // [m/s], the largest slip in it
};

// The slides of the wheel whose slip is in column `column`: runs of rows over `threshold`
// [m/s]. A row stands for the time to the next row (the last one for as long as the one before).
std::vector<Slide> slides(const RunLog& log, std::size_t column, double threshold) {
  std::vector<Slide> out;
  const std::size_t rows = log.rows.size();
  bool sliding = false;
  for (std::size_t i = 0; i < rows; ++i) {
    const double slip = std::abs(log.extras_of(i)[column]);
    if (!(slip > threshold)) {
      sliding = false;
      continue;
    }
    const double t = log.rows[i].t;
    const double span =
        i + 1 < rows ? log.rows[i + 1].t - t : (i > 0 ? t - log.rows[i - 1].t : 0.0);
    if (!sliding) out.push_back({t, 0.0, 0.0});
    sliding = true;
    out.back().duration += span;
    out.back().peak = std::max(out.back().peak, slip);
  }
  return out;
}

// One warning for the slides of both drive wheels that last slide_time or longer.
void warn_slides(const RunLog& log, std::size_t slip_r, std::size_t slip_l,
                 const PhysicsWarningThresholds& thresholds, std::vector<std::string>& out) {
  const Slide* longest = nullptr;
  const char* wheel = "";
  std::size_t count = 0;
  double total = 0.0;  // [s]
  const std::vector<Slide> right = slides(log, slip_r, thresholds.slide_speed);
  const std::vector<Slide> left = slides(log, slip_l, thresholds.slide_speed);
  for (const auto& [side, list] : {std::pair{"right", &right}, std::pair{"left", &left}}) {
    for (const Slide& s : *list) {
      // A small tolerance, so that rows exactly slide_time long count despite rounding.
      if (s.duration < thresholds.slide_time - 1e-9) continue;
      ++count;
      total += s.duration;
      if (!longest || s.duration > longest->duration) {
        longest = &s;
        wheel = side;
      }
    }
  }
  if (!longest) return;
  out.push_back("the " + std::string(wheel) + " wheel slid faster than " +
                format_number(thresholds.slide_speed) + " m/s for " +
                format_decimal(longest->duration, 2) +
                " s from t = " + format_decimal(longest->start, 2) + " s, up to " +
                format_decimal(longest->peak, 3) + " m/s" +
                (count > 1 ? " (the longest of " + std::to_string(count) +
                                 " such slides of the two wheels, " + format_decimal(total, 2) +
                                 " s in all, added over both)"
                           : std::string()) +
                "; the controller assumes rolling without slip");
}

}  // namespace

std::vector<std::string> physics_warnings(const PlantRun& run,
                                          const PhysicsWarningThresholds& thresholds) {
  std::vector<std::string> warnings;
  const RunLog& log = run.log;
  const std::size_t width = log.extra_names.size();
  const std::size_t slip_r = log.extra_column("slip_r");
  const std::size_t slip_l = log.extra_column("slip_l");
  const std::size_t speed = log.extra_column("chassis_speed");
  const std::size_t saturation = log.extra_column("torque_saturation");
  const std::size_t rows = log.rows.size();
  if (rows > 0 && slip_r < width && slip_l < width && speed < width) {
    double slip_sum = 0.0;
    double speed_sum = 0.0;
    for (std::size_t i = 0; i < rows; ++i) {
      const auto extras = log.extras_of(i);
      slip_sum += std::max(std::abs(extras[slip_r]), std::abs(extras[slip_l]));
      speed_sum += std::abs(extras[speed]);
    }
    const double mean_slip = slip_sum / static_cast<double>(rows);
    const double mean_speed = std::max(kSlipSpeedFloor, speed_sum / static_cast<double>(rows));
    if (mean_slip > thresholds.slip_share * mean_speed) {
      warnings.push_back("the wheels slip: mean slip " + format_decimal(mean_slip, 3) + " m/s is " +
                         percent(mean_slip / mean_speed) + " of the mean chassis speed " +
                         format_decimal(mean_speed, 3) + " m/s (over " +
                         percent(thresholds.slip_share) +
                         "); the controller assumes rolling without slip");
    }
  }
  if (rows > 0 && slip_r < width && slip_l < width) {
    warn_slides(log, slip_r, slip_l, thresholds, warnings);
  }
  if (rows > 0 && saturation < width) {
    double sum = 0.0;
    for (std::size_t i = 0; i < rows; ++i) sum += log.extras_of(i)[saturation];
    const double share = sum / static_cast<double>(rows);
    if (share > thresholds.saturation_share) {
      warnings.push_back("a motor was at its torque limit in " + percent(share) +
                         " of the physics steps (over " + percent(thresholds.saturation_share) +
                         "); the wheels did not get the speeds asked for");
    }
  }
  const double off_path = run.metrics.max_cross_track_settled;
  if (std::isfinite(off_path) && off_path > thresholds.off_path) {
    warnings.push_back("the robot was up to " + format_decimal(off_path, 2) +
                       " m off the path after the transient (over " +
                       format_number(thresholds.off_path) + " m)");
  }
  return warnings;
}

}  // namespace wmr
