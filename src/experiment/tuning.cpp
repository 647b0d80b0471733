#include "experiment/tuning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/stop.hpp"
#include "experiment/parallel.hpp"

namespace wmr {

double tuning_objective(const PlantRun& run) {
  if (run.log.failure || run.log.rows.empty()) return std::numeric_limits<double>::infinity();
  const double score = run.metrics.rms_cross_track + run.metrics.rms_distance;
  return std::isfinite(score) ? score : std::numeric_limits<double>::infinity();
}

TuningResult tune_controller(const std::filesystem::path& training, const std::string& type,
                             const std::vector<GridAxis>& grid,
                             const std::vector<std::string>& plants, const StopToken& stop) {
  // Every grid point's index per axis, last axis fastest.
  std::vector<std::vector<std::size_t>> points;
  for (std::vector<std::size_t> index(grid.size(), 0);;) {
    points.push_back(index);
    std::size_t a = grid.size();
    while (a > 0 && ++index[a - 1] == grid[a - 1].values.size()) index[--a] = 0;
    if (a == 0) break;
  }
  const auto settings = [&](const std::vector<std::size_t>& index) {
    std::vector<Override> candidate{{"controller.type", type}};
    for (std::size_t a = 0; a < grid.size(); ++a) {
      for (const std::string& key : grid[a].keys) {
        candidate.push_back({key, grid[a].values[index[a]]});
      }
    }
    return candidate;
  };

  std::vector<double> scores(points.size());
  const int signal = parallel_for(points.size(), 0, [&](std::size_t i) {
    const ScenarioRun run =
        run_scenario(load_scenario(training, settings(points[i])), plants, false, stop);
    double worst = 0.0;
    for (const PlantRun& p : run.plants) worst = std::max(worst, tuning_objective(p));
    scores[i] = worst;
  });
  if (signal) throw Interrupted(signal);

  TuningResult result;
  result.type = type;
  result.candidates = points.size();
  // The first lowest score: a strict comparison keeps ties in grid order.
  const std::size_t best =
      static_cast<std::size_t>(std::min_element(scores.begin(), scores.end()) - scores.begin());
  result.best = settings(points[best]);
  result.best_objective = scores[best];
  for (std::size_t a = 0; a < grid.size(); ++a) {
    const std::size_t last = grid[a].values.size() - 1;
    if (last > 0 && (points[best][a] == 0 || points[best][a] == last)) {
      for (const std::string& key : grid[a].keys) result.edges.push_back(key);
    }
  }
  return result;
}

}  // namespace wmr
