#include "experiment/sweep_outputs.hpp"

#include <cmath>

#include "core/text.hpp"
#include "experiment/run_outputs.hpp"
#include "plot/plots.hpp"

namespace fs = std::filesystem;

namespace wmr {

namespace {

// The metric's value on every plant over the product of the axes, for the metric plots; the
// runs of other shards are absent (NaN).
MetricGrid metric_grid(const SweepOptions& options, const SweepOutcome& outcome) {
  const SweepMetric metric = parse_sweep_metric(options);
  MetricGrid grid;
  grid.metric = metric.name;
  grid.unit = metric.unit == "m" ? "mm" : metric.unit;
  const double scale = metric.unit == "m" ? 1e3 : 1.0;
  std::size_t total = 1;
  for (const SweepAxis& axis : options.axes) {
    grid.axes.push_back({leaf_key(axis.param), axis.values});
    total *= axis.values.size();
  }
  grid.plants = options.plants;
  grid.values.assign(options.plants.size(), std::vector<double>(total, std::nan("")));
  for (const SweepRow& row : outcome.rows) {
    if (row.status != "ok") continue;
    for (std::size_t p = 0; p < row.metric.size(); ++p) {
      grid.values[p][row.index] = scale * row.metric[p];
    }
  }
  return grid;
}

}  // namespace

std::string draw_sweep_plots(const fs::path& dir, const std::vector<SweepPoint>& points,
                             const SweepOptions& options, const SweepOutcome& outcome,
                             const StopToken& stop) {
  std::vector<SweepCurve> curves;
  curves.reserve(points.size());
  for (const SweepPoint& p : points) curves.push_back({p.label(options), p.folder});
  std::string keys;
  for (const SweepAxis& axis : options.axes) keys += (keys.empty() ? "" : " x ") + axis.param;
  std::string problem =
      write_sweep_plots(dir, points.front().scenario.name, keys, curves, options.plants, stop,
                        plot_formats_of(points.front().scenario));
  if (!problem.empty()) return problem;
  return write_metric_plots(dir, points.front().scenario.name, metric_grid(options, outcome), stop,
                            plot_formats_of(points.front().scenario));
}

std::string keep_interrupted_sweep(StagedDirectory& staged, const std::string& shown_dir,
                                   std::size_t finished, std::size_t runs, bool runs_cut_short) {
  std::string note =
      std::to_string(finished) + " of " + std::to_string(runs) + " sweep runs finished";
  if (staged.would_replace()) {
    return note + "; the previous output in " + shown_dir +
           "/ was kept and the unfinished sweep was removed";
  }
  staged.commit(true);
  return note + " and were kept in " + shown_dir + "/; " +
         (runs_cut_short ? "sweep.csv marks the rest interrupted"
                         : "the plots not drawn before the signal are missing");
}

}  // namespace wmr
