#include "paper/tuning.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>

#include "test_support.hpp"

namespace wmr {
namespace {

// A synthetic objective with its minimum at `optimum`: the squared distance in log space,
// which the ladders' geometric steps see as a bowl.
GainScore log_bowl(std::vector<double> optimum, std::atomic<int>& calls) {
  return [optimum = std::move(optimum), &calls](const std::vector<double>& values) {
    ++calls;
    double sum = 0.0;
    for (std::size_t a = 0; a < values.size(); ++a) {
      const double d = std::log(values[a] / optimum[a]);
      sum += d * d;
    }
    return sum;
  };
}

// Initial grids {1, 2, 4} and {-1, -2, -4}, widening up to 3 rungs: from 1/8 to 32.
std::vector<LadderAxis> two_axes() { return {{{"a"}, 1.0, 2.0, 3, 3}, {{"b"}, -1.0, 2.0, 3, 3}}; }

TEST(LadderSearch, WidensToAnOptimumOutsideTheInitialGrid) {
  std::atomic<int> calls = 0;
  const SearchResult r = search_ladders(two_axes(), 60, log_bowl({16.0, -0.5}, calls));
  EXPECT_DOUBLE_EQ(r.best[0], 16.0);
  EXPECT_DOUBLE_EQ(r.best[1], -0.5);
  // 8, 16 and 32 above 4; -0.5 and -0.25 below -1: one rung past each optimum shows it is one.
  EXPECT_EQ(r.widened, (std::vector<int>{3, 2}));
  EXPECT_EQ(r.at_edge, (std::vector<bool>{false, false}));
  EXPECT_EQ(r.window_high[0], 32.0);
  EXPECT_EQ(r.window_low[1], -0.25);
  EXPECT_EQ(static_cast<int>(r.evaluated), calls.load());
  EXPECT_LE(r.evaluated, 60u);
}

TEST(LadderSearch, ReportsAnOptimumBeyondTheWideningBound) {
  std::atomic<int> calls = 0;
  const SearchResult r = search_ladders(two_axes(), 100, log_bowl({1000.0, -2.0}, calls));
  EXPECT_DOUBLE_EQ(r.best[0], 32.0);  // the bound: 4 * 2^3
  EXPECT_DOUBLE_EQ(r.best[1], -2.0);
  EXPECT_EQ(r.at_edge, (std::vector<bool>{true, false}));
  EXPECT_EQ(r.at_bound, (std::vector<bool>{true, false}));
  EXPECT_EQ(r.widened[0], 3);
}

TEST(LadderSearch, ABudgetThatStopsTheWideningLeavesTheEdgeFlaggedButNotAtTheBound) {
  std::atomic<int> calls = 0;
  // The 9 of the grid and one slab of 3: the next slab does not fit into 13.
  const SearchResult r = search_ladders(two_axes(), 13, log_bowl({1000.0, -2.0}, calls));
  EXPECT_DOUBLE_EQ(r.best[0], 8.0);
  EXPECT_EQ(r.at_edge[0], true);
  EXPECT_EQ(r.at_bound[0], false);
  EXPECT_EQ(r.evaluated, 13u);  // the last one spent on refinement
}

TEST(LadderSearch, RefinesBetweenRungsToAQuarterRung) {
  std::atomic<int> calls = 0;
  // 2^1.25 = 2.378 and 2^1.5 = 2.83 lie between the rungs 2 and 4.
  const SearchResult r =
      search_ladders(two_axes(), 60, log_bowl({std::pow(2.0, 1.25), -std::pow(2.0, 1.5)}, calls));
  EXPECT_DOUBLE_EQ(r.best[0], 2.38);  // rounded to 3 digits
  EXPECT_DOUBLE_EQ(r.best[1], -2.83);
  EXPECT_EQ(r.at_edge, (std::vector<bool>{false, false}));
}

TEST(LadderSearch, RefusesAnInitialGridLargerThanTheBudget) {
  std::atomic<int> calls = 0;
  EXPECT_THROW(search_ladders(two_axes(), 8, log_bowl({1.0, -1.0}, calls)), std::logic_error);
}

// The search must return the candidate that direct runs of the scenario score lowest.
TEST(Tuning, PicksTheLowestScoringCandidateByDirectRuns) {
  test::TempDir tmp;
  test::write_text(tmp / "t.yaml",
                   "duration: 8\ninitial_pose: [0, 0.3, 0]\nmetrics: { transient: 2 }\n"
                   "trajectory: { type: circle, radius: 1.0, angular_speed: 0.3 }\n");
  const std::vector<LadderAxis> axes = {{{"controller.pure_pursuit.lookahead"}, 0.2, 2.0, 2, 0},
                                        {{"controller.pure_pursuit.k_speed"}, 0.5, 4.0, 2, 0}};
  // A budget of the grid alone: no widening (max_widening 0), no refinement.
  const TuningResult result =
      tune_controller(tmp / "t.yaml", "pure_pursuit", axes, {"kinematic"}, 4);
  EXPECT_EQ(result.search.evaluated, 4u);

  double best = std::numeric_limits<double>::infinity();
  std::vector<Override> best_settings;
  for (const char* lookahead : {"0.2", "0.4"}) {
    for (const char* k_speed : {"0.5", "2"}) {
      const std::vector<Override> settings = {{"controller.type", "pure_pursuit"},
                                              {"controller.pure_pursuit.lookahead", lookahead},
                                              {"controller.pure_pursuit.k_speed", k_speed}};
      const Scenario scenario = load_scenario(tmp / "t.yaml", settings);
      const ScenarioRun run = run_scenario(scenario, {"kinematic"});
      const double score = unfit_gains(scenario, run.plants.front()).empty()
                               ? tuning_objective(run.plants.front())
                               : std::numeric_limits<double>::infinity();
      if (score < best) {
        best = score;
        best_settings = settings;
      }
    }
  }
  EXPECT_EQ(result.best_objective, best);
  ASSERT_EQ(result.best.size(), best_settings.size());
  for (std::size_t i = 0; i < best_settings.size(); ++i) {
    EXPECT_EQ(result.best[i].key, best_settings[i].key);
    EXPECT_EQ(result.best[i].value, best_settings[i].value);
  }
}

TEST(Tuning, ScoresTheSettledCrossTrackNotTheDistanceToTheCarrot) {
  PlantRun run;
  run.log.rows.resize(3);
  run.metrics.rms_cross_track_settled = 0.002;
  run.metrics.rms_distance_settled = 0.05;  // rho behind the carrot, by design
  run.metrics.rms_cross_track = 0.3;        // the start-up transient
  EXPECT_EQ(tuning_objective(run), 0.002);
}

TEST(Tuning, AFailedRunScoresInfinity) {
  PlantRun failed;
  failed.log.rows.resize(3);
  failed.log.failure = "the plant's pose became non-finite at step 3";
  EXPECT_EQ(tuning_objective(failed), std::numeric_limits<double>::infinity());
}

// The tuner's guard against gains that score well for the wrong reason, on the mixed path:
// the paper's gains are fit; k_theta = -40 lies past the held step's limit -2/dt + V/rho = -35
// (its loop alternates, held by the wheel limit); a wheel limit of 2 rad/s holds every gain
// set's command (v = 0.25 m/s needs 2.5 rad/s before any turn); the paper's form at
// k_l = -1 chatters from 4.3 s on and is held by the wheel limit in most rows.
TEST(Tuning, GainsPastTheLimitOrHeldByTheWheelLimitAreUnfit) {
  const auto unfit = [](const std::vector<Override>& o) {
    const Scenario s = load_scenario(test::source_dir() / "scenarios/mixed.yaml", o);
    return unfit_gains(s, run_scenario(s, {"kinematic"}).plants.front());
  };
  EXPECT_EQ(unfit({}), "");
  EXPECT_EQ(unfit({{"controller.k_theta", "-40"}}), "k_theta is past the held step's limit");
  EXPECT_EQ(unfit({{"controller.k_theta", "-34"}}), "");
  EXPECT_NE(unfit({{"controller.max_wheel_speed", "2"}}).find("the wheel limit acts"),
            std::string::npos);
  EXPECT_NE(unfit({{"controller.derivative_form", "paper"}, {"controller.k_l", "-1.0"}}), "");
}

}  // namespace
}  // namespace wmr
