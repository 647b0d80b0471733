#include "paper/attraction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wmr {
namespace {

using std::numbers::pi;

TEST(Attraction, GridSitsAtCellMidpointsInOrder) {
  const std::vector<AttractionStart> grid = attraction_grid({0.1, 0.2}, 4);
  ASSERT_EQ(grid.size(), 32u);
  EXPECT_DOUBLE_EQ(grid[0].e_theta0, -3.0 * pi / 4.0);
  EXPECT_DOUBLE_EQ(grid[0].hitch0, -3.0 * pi / 4.0);
  EXPECT_DOUBLE_EQ(grid[1].hitch0, -pi / 4.0);
  EXPECT_DOUBLE_EQ(grid[4].e_theta0, -pi / 4.0);
  EXPECT_DOUBLE_EQ(grid[15].e_theta0, 3.0 * pi / 4.0);
  EXPECT_DOUBLE_EQ(grid[16].e_l0, 0.2);
}

// A small disturbance of the pulled equilibrium converges inside the held step's limit and not
// past it (-2/dt + V/rho = -35 1/s at dt = 0.05 s, V = 0.25 m/s), where the wheel limit holds
// the alternation.
TEST(Attraction, ConvergesInsideTheLimitOnly) {
  AttractionSetup setup;
  setup.params.k_l = -1.0;
  setup.max_wheel_speed = 30.0;
  const AttractionStart start{0.05, 0.2, 0.1};
  setup.params.k_theta = -30.0;
  EXPECT_TRUE(converges(setup, start));
  setup.params.k_theta = -40.0;
  EXPECT_FALSE(converges(setup, start));
}

// Just past the limit (-35 1/s) a tiny start stays within the size bounds for the whole run
// while its alternation grows: at -35.2 the held step's largest root is 1.0112 in magnitude, so
// 300 steps grow 1e-5 rad about 28 times, to under 0.3 mrad. It does not converge. Just
// inside, it does.
TEST(Attraction, AnAlternationThatGrowsInvisiblySmallIsNotConvergence) {
  AttractionSetup setup;
  setup.params.k_l = -1.0;
  const AttractionStart start{0.0, 1e-5, 0.0};
  setup.params.k_theta = -35.2;
  EXPECT_FALSE(converges(setup, start));
  setup.params.k_theta = -34.8;
  EXPECT_TRUE(converges(setup, start));
}

// In continuous time abs(e_theta) < pi/2 is invariant and phi decays while pulled; at a small
// gain step (1 + k_theta dt = 0.9) every start facing the carrot converges, and the threads'
// answers are the single calls'.
TEST(Attraction, StartsFacingTheCarrotConvergeAndThreadsAgree) {
  AttractionSetup setup;
  setup.params.k_l = -1.0;
  setup.params.k_theta = -2.0;
  setup.max_wheel_speed = 30.0;
  const std::vector<AttractionStart> grid = attraction_grid({0.1}, 8);
  const std::vector<bool> converged = converged_starts(setup, grid, 2);
  ASSERT_EQ(converged.size(), grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    EXPECT_EQ(converged[i], converges(setup, grid[i])) << i;
    if (std::abs(grid[i].e_theta0) < pi / 2.0) {
      EXPECT_TRUE(converged[i]) << i;
    }
  }
}

}  // namespace
}  // namespace wmr
