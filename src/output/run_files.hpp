#pragma once

#include <filesystem>
#include <string>

#include "core/stop.hpp"
#include "scenario/scenario.hpp"
#include "sim/plant_run.hpp"

namespace wmr {

/// Writes `<plant>.csv` per plant, the gap of every pair of plants, and `summary.json` into
/// `dir`, which must exist. With two plants their gap is `comparison.csv`; with more, each
/// pair's is `comparison_<a>_<b>.csv` and `comparison.csv` is the first pair's again.
void write_run_files(const std::filesystem::path& dir, const Scenario& scenario,
                     const ScenarioRun& run, const StopToken& stop = {});

/// The file a pair's gap is written to: `comparison.csv` when it is the run's only pair,
/// else `comparison_<a>_<b>.csv`.
std::string comparison_file(const ScenarioRun& run, const PlantPair& pair);

/// The summary.json document.
std::string summary_json(const Scenario& scenario, const ScenarioRun& run);

}  // namespace wmr
