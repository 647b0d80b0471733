#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/stop.hpp"
#include "experiment/run.hpp"
#include "output/output_dir.hpp"
#include "plot/plots.hpp"
#include "render/frames.hpp"

namespace wmr {

/// What the scenario's outputs need besides the run, checked before any work: the frames
/// plugin when it renders, and ffmpeg on PATH for a video. Throws InputError naming what is
/// missing.
void require_output_tools(const Scenario& scenario);

/// The formats the scenario's plots are drawn in (its `plots` section).
PlotFormats plot_formats_of(const Scenario& scenario);

/// A run's output folder as `wmr run --out DIR` makes it, for the command line and the Python
/// module alike: staged beside DIR under output_dir.hpp's guards (only a folder that wmr wrote
/// is ever replaced), filled once the run is done, and put in place by commit().
class RunOutputs {
 public:
  /// Stages `dir`, and checks that the longest name a run writes fits there, before any work.
  /// Throws InputError as StagedDirectory does.
  RunOutputs(const std::filesystem::path& dir, const StopToken& stop);

  /// The run's files (CSVs, summary.json, scenario.resolved.yaml), its plots unless `plots` is
  /// false, and its frames when the scenario renders (`frames` reports their progress; it may
  /// be empty). Returns what kept the plots from being drawn ("" when nothing did): plots are
  /// optional, so a missing gnuplot is said, not thrown.
  std::string write(const Scenario& scenario, const ScenarioRun& run,
                    const std::vector<std::string>& plants, bool plots,
                    const FrameProgress& frames = {});

  /// Puts the folder in place; nothing is committed when a stop came while it was written.
  void commit();

 private:
  StagedDirectory staged_;
  StopToken stop_;
};

}  // namespace wmr
