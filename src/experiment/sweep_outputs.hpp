#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/stop.hpp"
#include "experiment/sweep.hpp"

namespace wmr {

/// A sweep's overlay plots (`sweep_<plant>.png`, one curve per run, read from the run folders
/// in `dir`) and its metric plots, as `wmr sweep` draws them: "" or why they were not drawn.
std::string draw_sweep_plots(const std::filesystem::path& dir,
                             const std::vector<SweepPoint>& points, const SweepOptions& options,
                             const SweepOutcome& outcome, const StopToken& stop);

}  // namespace wmr
