#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/metrics.hpp"
#include "sim/run_log.hpp"

namespace wmr {

/// One plant's run of a scenario, with what the outputs need.
struct PlantRun {
  std::string engine;  // the physics engine and its version ("Bullet 3.24"); empty for none
  RunLog log;
  std::vector<double> cross_track;  // [m], one per row
  RunMetrics metrics;
  std::vector<ChannelSummary> channels;  // the plant's extra channels

  /// The summary of the extra channel called `name`, or null if the plant has none.
  const ChannelSummary* channel(std::string_view name) const;
};

/// How far two plants' runs of one scenario are apart, row by row (at equal t_k).
struct PlantGap {
  std::vector<double> t;         // [s]
  std::vector<double> position;  // [m], distance between the two poses of R
  std::vector<double> heading;   // [rad], wrapped difference of the headings
  double transient = 0.0;        // [s], rows before it are left out of the *_settled figures
  std::vector<MetricField> fields() const;
};

/// The gap of `b` from `a` over their common rows.
PlantGap compare_runs(const PlantRun& a, const PlantRun& b, double transient);

/// All the plants' runs of one scenario; with two plants, their gap.
struct ScenarioRun {
  std::vector<PlantRun> plants;
  std::optional<PlantGap> gap;
  bool failed() const;
};

}  // namespace wmr
