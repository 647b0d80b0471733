#pragma once

#include <filesystem>
#include <string>

#include "core/stop.hpp"
#include "scenario/scenario.hpp"
#include "sim/plant_run.hpp"

namespace wmr {

/// Writes `<plant>.csv` per plant, `comparison.csv` when there are two plants, and
/// `summary.json` into `dir`, which must exist.
void write_run_files(const std::filesystem::path& dir, const Scenario& scenario,
                     const ScenarioRun& run, const StopToken& stop = {});

/// The summary.json document.
std::string summary_json(const Scenario& scenario, const ScenarioRun& run);

}  // namespace wmr
