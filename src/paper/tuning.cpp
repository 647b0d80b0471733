#include "paper/tuning.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "core/format.hpp"
#include "experiment/parallel.hpp"
#include "paper/claims.hpp"
#include "paper/sampled_data.hpp"

namespace wmr {

namespace {

constexpr double kFailed = std::numeric_limits<double>::infinity();

// `x` rounded to `digits` significant digits, by an exact integer power of ten so that the
// result is the double nearest the decimal text.
double round_significant(double x, int digits) {
  if (x == 0.0 || !std::isfinite(x)) return x;
  const int exponent = static_cast<int>(std::floor(std::log10(std::abs(x)))) - (digits - 1);
  const double scale = std::pow(10.0, std::abs(exponent));
  return exponent < 0 ? std::round(x * scale) / scale : std::round(x / scale) * scale;
}

using Point = std::vector<int>;  // per axis, a ladder position in 1 / kRungUnits of a rung

// Every combination of per-axis positions, the last axis fastest.
std::vector<Point> combinations(const std::vector<std::vector<int>>& positions) {
  std::vector<Point> out{Point{}};
  for (const std::vector<int>& axis : positions) {
    std::vector<Point> next;
    for (const Point& p : out) {
      for (const int u : axis) {
        Point q = p;
        q.push_back(u);
        next.push_back(std::move(q));
      }
    }
    out = std::move(next);
  }
  return out;
}

// The integer rungs from `low` to `high` [units], both included.
std::vector<int> rungs(int low, int high) {
  std::vector<int> out;
  for (int u = low; u <= high; u += kRungUnits) out.push_back(u);
  return out;
}

class LadderSearch {
 public:
  LadderSearch(const std::vector<LadderAxis>& axes, std::size_t budget, const GainScore& score,
               const StopToken& stop)
      : axes_(axes), budget_(budget), score_(score), stop_(stop) {
    for (const LadderAxis& a : axes_) {
      if (a.count < 2 || a.ratio <= 1.0 || a.max_widening < 0 || a.keys.empty()) {
        throw std::logic_error("a ladder axis needs keys, count >= 2, ratio > 1, widening >= 0");
      }
      low_.push_back(0);
      high_.push_back((a.count - 1) * kRungUnits);
      bound_low_.push_back(-a.max_widening * kRungUnits);
      bound_high_.push_back(high_.back() + a.max_widening * kRungUnits);
    }
  }

  SearchResult run() {
    std::vector<std::vector<int>> initial;
    for (std::size_t a = 0; a < axes_.size(); ++a) initial.push_back(rungs(low_[a], high_[a]));
    const std::vector<Point> grid = combinations(initial);
    if (grid.size() > budget_) throw std::logic_error("the initial grid exceeds the budget");
    evaluate(grid);
    // Refining can move the best onto an end of the window; it then grows again, until a
    // round scores nothing new.
    for (std::size_t before = 0; order_.size() != before && order_.size() < budget_;) {
      before = order_.size();
      widen();
      refine();
    }
    return result();
  }

 private:
  std::vector<double> values(const Point& p) const {
    std::vector<double> v;
    for (std::size_t a = 0; a < axes_.size(); ++a) v.push_back(ladder_value(axes_[a], p[a]));
    return v;
  }

  // Scores the points not yet scored, in order, as many as the budget has left.
  void evaluate(const std::vector<Point>& candidates) {
    std::vector<Point> fresh;
    for (const Point& p : candidates) {
      if (order_.size() + fresh.size() >= budget_) break;
      if (!scores_.contains(p) && std::find(fresh.begin(), fresh.end(), p) == fresh.end()) {
        fresh.push_back(p);
      }
    }
    std::vector<double> scores(fresh.size(), kFailed);
    const int signal = parallel_for(fresh.size(), 0, [&](std::size_t i) {
      stop_.throw_if_stopped();
      const double s = score_(values(fresh[i]));
      scores[i] = std::isnan(s) ? kFailed : s;
    });
    if (signal) throw Interrupted(signal);
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      scores_[fresh[i]] = scores[i];
      order_.push_back(fresh[i]);
    }
  }

  // The first evaluated of the lowest scores.
  const Point& best() const {
    const Point* winner = &order_.front();
    for (const Point& p : order_) {
      if (scores_.at(p) < scores_.at(*winner)) winner = &p;
    }
    return *winner;
  }

  // The slab at `rung` on `axis`: the other axes' integer rungs, and the best's own position
  // on them when refinement put it between rungs.
  std::vector<Point> slab(std::size_t axis, int rung, const Point& b) const {
    std::vector<std::vector<int>> positions;
    for (std::size_t a = 0; a < axes_.size(); ++a) {
      if (a == axis) {
        positions.push_back({rung});
        continue;
      }
      std::vector<int> values = rungs(low_[a], high_[a]);
      if (b[a] % kRungUnits != 0)
        values.insert(std::upper_bound(values.begin(), values.end(), b[a]), b[a]);
      positions.push_back(values);
    }
    return combinations(positions);
  }

  // Whether `b` lies at an end of the window that the bound lets grow, by a slab that the
  // budget still holds.
  bool can_widen(const Point& b) const {
    for (std::size_t a = 0; a < axes_.size(); ++a) {
      const bool at_high = b[a] == high_[a] && high_[a] < bound_high_[a];
      const bool at_low = b[a] == low_[a] && low_[a] > bound_low_[a];
      if (!at_high && !at_low) continue;
      const int rung = at_high ? high_[a] + kRungUnits : low_[a] - kRungUnits;
      if (order_.size() + slab(a, rung, b).size() <= budget_) return true;
    }
    return false;
  }

  // Step 2: one rung beyond the end where the best lies, while the bound and budget allow.
  void widen() {
    for (bool grew = true; grew;) {
      grew = false;
      const Point b = best();
      for (std::size_t a = 0; a < axes_.size() && !grew; ++a) {
        const bool at_high = b[a] == high_[a] && high_[a] < bound_high_[a];
        const bool at_low = b[a] == low_[a] && low_[a] > bound_low_[a];
        if (!at_high && !at_low) continue;
        const int rung = at_high ? high_[a] + kRungUnits : low_[a] - kRungUnits;
        const std::vector<Point> extra = slab(a, rung, b);
        if (order_.size() + extra.size() > budget_) continue;  // a partial slab would bias it
        evaluate(extra);
        (at_high ? high_[a] : low_[a]) = rung;
        grew = true;
      }
    }
  }

  // Step 3: the neighbours of the best at `step` units, inside the window, until the budget
  // is spent, the finest step finds nothing better, or the best reaches an end of the window
  // that may grow (back to step 2).
  void refine() {
    for (int step = kRungUnits / 2; step >= 1 && order_.size() < budget_;) {
      const Point b = best();
      std::vector<std::vector<int>> positions;
      for (std::size_t a = 0; a < axes_.size(); ++a) {
        std::vector<int> near;
        for (const int u : {b[a] - step, b[a], b[a] + step}) {
          if (u >= low_[a] && u <= high_[a]) near.push_back(u);
        }
        positions.push_back(near);
      }
      evaluate(combinations(positions));
      if (can_widen(best())) return;
      if (best() == b) step /= 2;
    }
  }

  SearchResult result() const {
    SearchResult r;
    const Point& b = best();
    r.best = values(b);
    r.best_score = scores_.at(b);
    r.evaluated = order_.size();
    for (std::size_t a = 0; a < axes_.size(); ++a) {
      r.widened.push_back((high_[a] - (axes_[a].count - 1) * kRungUnits - low_[a]) / kRungUnits);
      const bool edge = b[a] == low_[a] || b[a] == high_[a];
      r.at_edge.push_back(edge);
      r.at_bound.push_back(edge && (b[a] == bound_low_[a] || b[a] == bound_high_[a]));
      r.window_low.push_back(ladder_value(axes_[a], low_[a]));
      r.window_high.push_back(ladder_value(axes_[a], high_[a]));
    }
    return r;
  }

  const std::vector<LadderAxis>& axes_;
  std::size_t budget_;
  const GainScore& score_;
  const StopToken& stop_;
  std::vector<int> low_, high_;              // the evaluated window per axis [units]
  std::vector<int> bound_low_, bound_high_;  // how far widening may go [units]
  std::map<Point, double> scores_;
  std::vector<Point> order_;  // the points in the order they were scored
};

}  // namespace

double ladder_value(const LadderAxis& axis, int units) {
  return round_significant(
      axis.first * std::pow(axis.ratio, static_cast<double>(units) / kRungUnits), 3);
}

SearchResult search_ladders(const std::vector<LadderAxis>& axes, std::size_t budget,
                            const GainScore& score, const StopToken& stop) {
  return LadderSearch(axes, budget, score, stop).run();
}

double tuning_objective(const PlantRun& run) {
  if (run.log.failure || run.log.rows.empty()) return kFailed;
  const double score = run.metrics.rms_cross_track_settled;
  return std::isfinite(score) ? score : kFailed;
}

std::string unfit_gains(const Scenario& scenario, const PlantRun& run) {
  const RunLog& log = run.log;
  const double from = run.metrics.transient;
  std::size_t rows = 0, limited = 0;
  double fastest = 0.0;  // [m/s], the carrot's
  for (const LogRow& row : log.rows) {
    fastest = std::max(fastest, row.reference.velocity.norm());
    if (row.t < from) continue;
    ++rows;
    limited += row.command.limited() ? 1 : 0;
  }
  if (scenario.controller.type == CarrotIolParams::kName) {
    const CarrotIolParams& k = scenario.controller.get<CarrotIolParams>();
    const GainBounds bounds = held_step_gain_bounds(fastest, k.rho, scenario.timing.dt);
    if (k.k_theta <= bounds.k_theta_lower) return "k_theta is past the held step's limit";
    if (k.k_l <= bounds.k_l_lower) return "k_l is past the held step's limit";
  }
  if (rows > 0 && 2 * limited > rows) {
    return "the wheel limit acts in " +
           format_fixed(100.0 * static_cast<double>(limited) / static_cast<double>(rows), 0) +
           " % of the rows";
  }
  const ClaimThresholds th;
  if (longest_alternation(log, from, th.visible_e_theta) >= th.chatter_run) {
    return "e_theta chatters";
  }
  return "";
}

std::vector<Override> ladder_settings(const std::string& type, const std::vector<LadderAxis>& axes,
                                      const std::vector<double>& values) {
  std::vector<Override> settings{{"controller.type", type}};
  for (std::size_t a = 0; a < axes.size(); ++a) {
    for (const std::string& key : axes[a].keys) settings.push_back({key, format_number(values[a])});
  }
  return settings;
}

TuningResult tune_controller(const std::filesystem::path& training, const std::string& type,
                             const std::vector<LadderAxis>& axes,
                             const std::vector<std::string>& plants, std::size_t budget,
                             const StopToken& stop) {
  std::atomic<std::size_t> unfit = 0;
  const GainScore score = [&](const std::vector<double>& values) {
    const Scenario s = load_scenario(training, ladder_settings(type, axes, values));
    const ScenarioRun run = run_scenario(s, plants, false, stop);
    double worst = 0.0;
    for (const PlantRun& p : run.plants) {
      if (!unfit_gains(s, p).empty()) {
        ++unfit;
        return kFailed;
      }
      worst = std::max(worst, tuning_objective(p));
    }
    return worst;
  };
  TuningResult result;
  result.type = type;
  result.axes = axes;
  result.search = search_ladders(axes, budget, score, stop);
  result.best = ladder_settings(type, axes, result.search.best);
  result.best_objective = result.search.best_score;
  result.unfit = unfit;
  return result;
}

}  // namespace wmr
