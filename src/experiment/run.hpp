#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "plant/plant.hpp"
#include "scenario/scenario.hpp"
#include "sim/metrics.hpp"
#include "sim/run_log.hpp"

namespace wmr {

/// One plant's run of a scenario, with what the outputs need.
struct PlantRun {
  RunLog log;
  std::vector<double> cross_track;  // [m], one per row
  RunMetrics metrics;
  std::vector<ChannelSummary> channels;  // the plant's extra channels

  /// The summary of the extra channel called `name`, or null if the plant has none.
  const ChannelSummary* channel(std::string_view name) const;
};

/// The plants a run can use.
enum class PlantKind { kKinematic, kBullet };

/// The plant names accepted on the command line: kinematic, bullet, and both.
std::vector<std::string> plant_names();
/// The name a plant of that kind gives itself ("kinematic", "bullet").
const char* plant_name(PlantKind kind);

/// The plants a --plant value names, in a fixed order (kinematic first) without repeats.
std::vector<PlantKind> parse_plant_kinds(const std::vector<std::string>& names);

/// A fresh plant of that kind for the scenario's robot.
std::unique_ptr<Plant> make_plant(PlantKind kind, const Scenario& scenario);

/// Runs the scenario's closed loop on `plant` and computes its metrics. With
/// `record_snapshots` the log keeps the robot's configuration per row, for frames.
PlantRun run_plant(const Scenario& scenario, Plant& plant, bool record_snapshots = false);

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

/// Throws InputError when a run of the scenario on these plants would take more than
/// kMaxPhysicsSteps physics steps: refused before any work, however small physics.dt is.
void check_run_budget(const Scenario& scenario, const std::vector<PlantKind>& plants);

/// Runs the scenario on each plant (after check_run_budget).
ScenarioRun run_scenario(const Scenario& scenario, const std::vector<PlantKind>& plants,
                         bool record_snapshots = false);

/// Writes `<plant>.csv` per plant, `comparison.csv` when there are two plants, and
/// `summary.json` into `dir`, which must exist.
void write_run_files(const std::filesystem::path& dir, const Scenario& scenario,
                     const ScenarioRun& run);

/// The summary.json document.
std::string summary_json(const Scenario& scenario, const ScenarioRun& run);

}  // namespace wmr
