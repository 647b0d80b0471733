#include "sim/physics_warnings.hpp"

#include <algorithm>
#include <cmath>

#include "core/format.hpp"

namespace wmr {

namespace {

// The column of the extra channel `name`, or extra_names.size() when absent.
std::size_t channel_index(const RunLog& log, const std::string& name) {
  return static_cast<std::size_t>(std::find(log.extra_names.begin(), log.extra_names.end(), name) -
                                  log.extra_names.begin());
}

std::string percent(double share) { return format_decimal(100 * share, 0) + " %"; }

}  // namespace

std::vector<std::string> physics_warnings(const PlantRun& run,
                                          const PhysicsWarningThresholds& thresholds) {
  std::vector<std::string> warnings;
  const RunLog& log = run.log;
  const std::size_t width = log.extra_names.size();
  const std::size_t slip_r = channel_index(log, "slip_r");
  const std::size_t slip_l = channel_index(log, "slip_l");
  const std::size_t speed = channel_index(log, "chassis_speed");
  const std::size_t saturation = channel_index(log, "torque_saturation");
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
