#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/stop.hpp"
#include "experiment/sweep.hpp"
#include "output/output_dir.hpp"

namespace wmr {

/// A sweep's overlay plots (`sweep_<plant>.png`, one curve per run, read from the run folders
/// in `dir`) and its metric plots, as `wmr sweep` draws them: "" or why they were not drawn.
std::string draw_sweep_plots(const std::filesystem::path& dir,
                             const std::vector<SweepPoint>& points, const SweepOptions& options,
                             const SweepOutcome& outcome, const StopToken& stop);

/// An interrupted sweep keeps what finished: those runs' folders are whole, and sweep.csv (which
/// finish_sweep or run_sweep wrote into `staged`) marks the rest interrupted. Commits `staged`
/// unless that would replace a previous output, which is kept and the sweep removed instead.
/// Returns what became of it, for the message after "interrupted by SIGINT: ": "2 of 5 sweep
/// runs finished and were kept in DIR/; sweep.csv marks the rest interrupted".
std::string keep_interrupted_sweep(StagedDirectory& staged, const std::string& shown_dir,
                                   std::size_t finished, std::size_t runs, bool runs_cut_short);

}  // namespace wmr
