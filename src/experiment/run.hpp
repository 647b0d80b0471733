#pragma once

#include <filesystem>
#include <memory>
#include <string>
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
};

/// The plants a run can use.
enum class PlantKind { kKinematic };

/// The plant names accepted on the command line, in order.
std::vector<std::string> plant_names();
PlantKind parse_plant_kind(const std::string& name);

/// A fresh plant of that kind for the scenario's robot.
std::unique_ptr<Plant> make_plant(PlantKind kind, const Scenario& scenario);

/// Runs the scenario's closed loop on `plant` and computes its metrics.
PlantRun run_plant(const Scenario& scenario, Plant& plant);

/// All the plants' runs of one scenario.
struct ScenarioRun {
  std::vector<PlantRun> plants;
  bool failed() const;
};

ScenarioRun run_scenario(const Scenario& scenario, const std::vector<PlantKind>& plants);

/// Writes `<plant>.csv` per plant and `summary.json` into `dir`, which must exist.
void write_run_files(const std::filesystem::path& dir, const Scenario& scenario,
                     const ScenarioRun& run);

/// The summary.json document.
std::string summary_json(const Scenario& scenario, const ScenarioRun& run);

}  // namespace wmr
