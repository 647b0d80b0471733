#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "control/controller_spec.hpp"
#include "core/stop.hpp"
#include "experiment/run.hpp"
#include "scenario/load.hpp"

namespace wmr {

// One procedure tunes every controller of a comparison, so that none is favoured: the same
// search with the same budget of evaluated gain sets, on a training scenario that is not in
// the comparison's tables, scored by one objective.
//
// The search walks a geometric ladder of values per gain (gains span decades, so a ratio is
// the natural step):
// 1. it evaluates the initial grid (every combination of each axis's `count` values);
// 2. while the best point lies at an end of an axis, it adds the next rung beyond that end
//    (one slab: that rung with every value of the other axes' grids), up to `max_widening`
//    rungs beyond the initial grid's end and as far as the budget allows;
// 3. it spends what is left of the budget refining around the best point: all its neighbours
//    half a rung away (every combination of -, 0, + per axis), then a quarter, and so on down
//    to 1 / kRungUnits of a rung, staying inside the evaluated window; should the best reach
//    an end of the window that may still grow, back to step 2.
// The best is the lowest score, ties going to the first evaluated. The finest step is fine
// enough that the budget is nearly always spent: every controller scores the same number of gain
// sets.

/// Positions on a ladder are counted in 1 / kRungUnits of a rung: refinement stops there
/// (2^(1/64) = 1.011, about what 3 significant digits still tell apart).
inline constexpr int kRungUnits = 64;

/// One axis of the search: value(u) = first * ratio^(u / kRungUnits), every value given to
/// all of `keys` at once (so k_x = k_y can be one axis).
struct LadderAxis {
  std::vector<std::string> keys;  // dotted scenario keys
  double first = 1.0;             // the initial grid's first value; its sign is every value's
  double ratio = 2.0;             // > 1: between the initial grid's neighbouring values
  int count = 5;                  // values of the initial grid, >= 2
  int max_widening = 3;           // rungs the search may add beyond either end, >= 0
};

/// The value at position `units` of `axis`, rounded to 3 significant digits (so that the
/// override's text and the value run are the same number).
double ladder_value(const LadderAxis& axis, int units);

/// The outcome of a search on the ladders.
struct SearchResult {
  std::vector<double> best;         // one value per axis
  double best_score = 0.0;          // the lowest score
  std::size_t evaluated = 0;        // gain sets scored; the budget unless refinement ran out
  std::vector<int> widened;         // per axis: rungs added beyond the initial grid
  std::vector<bool> at_edge;        // per axis: the best value is at an end of the window
  std::vector<bool> at_bound;       // ... at an end that the widening bound stopped
  std::vector<double> window_low;   // per axis: the smallest |value| evaluated, signed
  std::vector<double> window_high;  // per axis: the largest
};

/// Scores one gain set (one value per axis); lower is better, +infinity for a failure.
using GainScore = std::function<double(const std::vector<double>&)>;

/// The search above with at most `budget` evaluations of `score`, each batch on all cores.
/// Throws std::logic_error when the initial grid alone exceeds the budget.
SearchResult search_ladders(const std::vector<LadderAxis>& axes, std::size_t budget,
                            const GainScore& score, const StopToken& stop = {});

/// The score a run gets [m]: its RMS cross-track error after the transient (the distance from
/// R to the geometric path, rows at t >= transient). Not the distance to r(t): the carrot
/// controllers hold R rho behind the carrot, and point-offset IOL its point B b_offset ahead of
/// R, by design, and an objective on |R - r(t)| would charge them that offset. A failed run
/// scores +infinity.
double tuning_objective(const PlantRun& run);

/// Why a run's gains are unfit to be chosen, however small its error, or "" when they are
/// fit: after the transient the wheel-speed limit acted in more than half the rows (the law
/// is not what steers), or e_theta chattered (visible sign changes of its increment on
/// ClaimThresholds::chatter_run consecutive steps, the claims' definition); or, for carrot_iol,
/// k_theta or k_l lies past the held step's analytic limit (-2/dt + V/rho and -2/dt, V the run's
/// fastest carrot): a loop that alternates and is held by the wheel limit can score a few
/// millimetres.
std::string unfit_gains(const Scenario& scenario, const PlantRun& run);

/// One controller's tuning.
struct TuningResult {
  std::string type;             // the controller's name
  std::vector<Override> best;   // the winning settings (with controller.type first)
  double best_objective = 0.0;  // [m], the worst plant's
  SearchResult search;
  std::vector<LadderAxis> axes;  // the axes searched
  std::size_t unfit = 0;         // gain sets scored as failed by unfit_gains
};

/// Searches `axes` for `type` on the training scenario, each gain set run on every one of
/// `plants` and scored by the worst plant's objective (+infinity when unfit_gains says so on
/// any plant), within `budget` evaluations.
TuningResult tune_controller(const std::filesystem::path& training, const std::string& type,
                             const std::vector<LadderAxis>& axes,
                             const std::vector<std::string>& plants, std::size_t budget,
                             const StopToken& stop = {});

/// The settings of `type` with one value per axis, controller.type first.
std::vector<Override> ladder_settings(const std::string& type, const std::vector<LadderAxis>& axes,
                                      const std::vector<double>& values);

}  // namespace wmr
