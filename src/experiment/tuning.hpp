#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "control/controller_spec.hpp"
#include "experiment/run.hpp"
#include "scenario/load.hpp"

namespace wmr {

// One procedure tunes every controller of a comparison, so that none is favoured: a grid
// search on a training scenario that is not in the comparison's table, on the ideal plant,
// scored by one objective. The grid's values are set in the same --set syntax as a sweep.

/// One axis of a grid: every value is given to all of `keys` at once (so k_x = k_y can be
/// one axis).
struct GridAxis {
  std::vector<std::string> keys;  // dotted scenario keys
  std::vector<std::string> values;
};

/// The score a run gets [m]: RMS cross-track error plus RMS distance from R to r(t), both
/// over the whole run. The first term asks for the path; the second for the schedule, which
/// every controller is given; a failed run scores +infinity.
double tuning_objective(const PlantRun& run);

/// The outcome of a grid search.
struct TuningResult {
  std::string type;                // the controller's name
  std::vector<Override> best;      // the winning candidate's settings (with controller.type)
  double best_objective = 0.0;     // [m], the worst plant's
  std::size_t candidates = 0;      // grid points tried
  std::vector<std::string> edges;  // keys whose best value is at the end of their axis
};

/// Runs every candidate of `grid` (row-major: the last axis varies fastest) on each of
/// `plants`, scores it by its worst plant's objective, and keeps the first with the lowest
/// score. Candidates run on all cores; the result does not depend on their order.
TuningResult tune_controller(const std::filesystem::path& training, const std::string& type,
                             const std::vector<GridAxis>& grid,
                             const std::vector<std::string>& plants, const StopToken& stop = {});

}  // namespace wmr
