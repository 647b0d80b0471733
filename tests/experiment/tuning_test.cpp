#include "experiment/tuning.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_support.hpp"

namespace wmr {
namespace {

// The search must return the candidate that a direct run of every candidate scores lowest,
// and flag a value at the end of its axis.
TEST(Tuning, PicksTheLowestScoringCandidateByDirectRuns) {
  test::TempDir tmp;
  test::write_text(tmp / "t.yaml",
                   "duration: 8\ninitial_pose: [0, 0.3, 0]\n"
                   "trajectory: { type: circle, radius: 1.0, angular_speed: 0.3 }\n");
  const std::vector<GridAxis> grid = {
      {{"controller.pure_pursuit.lookahead"}, {"0.8", "0.3", "0.5"}},
      {{"controller.pure_pursuit.k_speed"}, {"0.5", "2"}}};
  const TuningResult result = tune_controller(tmp / "t.yaml", "pure_pursuit", grid, {"kinematic"});
  EXPECT_EQ(result.candidates, 6u);

  double best = std::numeric_limits<double>::infinity();
  std::vector<Override> best_settings;
  for (const std::string& lookahead : grid[0].values) {
    for (const std::string& k_speed : grid[1].values) {
      const std::vector<Override> settings = {{"controller.type", "pure_pursuit"},
                                              {"controller.pure_pursuit.lookahead", lookahead},
                                              {"controller.pure_pursuit.k_speed", k_speed}};
      const ScenarioRun run = run_scenario(load_scenario(tmp / "t.yaml", settings), {"kinematic"});
      const double score = tuning_objective(run.plants.front());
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
  // The k_speed axis has two values, so its winner is always at an end.
  EXPECT_NE(std::find(result.edges.begin(), result.edges.end(), "controller.pure_pursuit.k_speed"),
            result.edges.end());
}

TEST(Tuning, AFailedRunScoresInfinity) {
  PlantRun failed;
  failed.log.rows.resize(3);
  failed.log.failure = "the plant's pose became non-finite at step 3";
  EXPECT_EQ(tuning_objective(failed), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace wmr
