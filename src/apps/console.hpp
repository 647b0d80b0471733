#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

#include "core/progress.hpp"
#include "experiment/run.hpp"
#include "render/frames.hpp"

namespace wmr {

/// The progress of long work on `err`: a bar when stderr is a terminal, a line every few
/// seconds otherwise, nothing when quiet.
Progress work_progress(std::ostream& err, bool quiet);

/// The frames' progress: a bar on a terminal, a few plain lines otherwise, nothing when quiet.
FrameProgress progress_reporter(std::ostream& err, bool quiet);

/// The console summary of a run: its metrics per plant as a table, the gaps between plants,
/// whether the engines agree, any plant's failure, and where the outputs are.
void print_summary(std::ostream& out, const Scenario& scenario, const ScenarioRun& run,
                   const std::filesystem::path& dir);

/// The plants' physics warnings, one line each; `what` names the run ("" or "kanayama, ").
void print_warnings(std::ostream& err, const ScenarioRun& run, const std::string& what = "");

}  // namespace wmr
