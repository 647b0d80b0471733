#include "trajectory/polyline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "trajectory/path_fixtures.hpp"

namespace wmr {
namespace {

TEST(Polyline, DistanceToSegmentsAndVertices) {
  const Polyline square({{0, 0}, {2, 0}, {2, 2}});
  EXPECT_DOUBLE_EQ(square.distance({1.0, 0.5}), 0.5);    // above the first segment
  EXPECT_DOUBLE_EQ(square.distance({3.0, 1.0}), 1.0);    // right of the second
  EXPECT_DOUBLE_EQ(square.distance({-3.0, -4.0}), 5.0);  // nearest is the first vertex
  EXPECT_DOUBLE_EQ(square.distance({2.0, 2.0}), 0.0);
}

TEST(Polyline, SampledCircleGivesRadialDistance) {
  // Chords of a 2 m circle sampled every 0.0125 rad sag by R (1 - cos(0.00625)) = 3.9e-5 m.
  const auto circle = make_trajectory(CircleParams{{0, 0}, 2.0, 0.25, 0.0});
  const Polyline path = Polyline::sample(*circle, 8 * std::atan(1.0) / 0.25, 0.05);
  EXPECT_NEAR(path.distance({0.5, 0.5}), 2.0 - std::hypot(0.5, 0.5), 4e-5);
  EXPECT_NEAR(path.distance({3.0, 0.0}), 1.0, 4e-5);
}

TEST(Polyline, PrunedSearchEqualsBruteForce) {
  // The block pruning must never change the answer: compare with a plain scan of every
  // segment on a long, self-crossing path (a spiral over several turns).
  const auto spiral = make_trajectory(SpiralParams{0.5, 0.04, 0.9});
  const Polyline path = Polyline::sample(*spiral, 40.0, 0.0125);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(-4.0, 4.0);
  for (int i = 0; i < 500; ++i) {
    const Vec2 p{coordinate(rng), coordinate(rng)};
    EXPECT_DOUBLE_EQ(path.distance(p), test::brute_force_distance(path, p));
  }
}

// The tree search from a hint (the previous query's leaf) gives the brute-force answer for
// any hint, including stale and out-of-range ones, along a walk that stays near the path and
// one that jumps across it.
TEST(Polyline, HintedSearchEqualsBruteForce) {
  const auto spiral = make_trajectory(SpiralParams{0.5, 0.04, 0.9});
  const Polyline path = Polyline::sample(*spiral, 40.0, 0.0125);
  const auto brute = [&](const Vec2& p) { return test::brute_force_distance(path, p); };
  std::mt19937_64 rng(11);
  std::normal_distribution<double> offset(0.0, 0.05);
  std::uniform_real_distribution<double> anywhere(-4.0, 4.0);
  std::size_t hint = 12345678;  // out of range on purpose
  for (int i = 0; i < 400; ++i) {
    const Vec2 near = spiral->at(0.1 * i).position + Vec2(offset(rng), offset(rng));
    EXPECT_DOUBLE_EQ(path.distance(near, hint), brute(near)) << i;
    const Vec2 far{anywhere(rng), anywhere(rng)};
    std::size_t stale = hint;
    EXPECT_DOUBLE_EQ(path.distance(far, stale), brute(far)) << i;
  }
}

TEST(Polyline, OneVertexAndOneSegment) {
  EXPECT_DOUBLE_EQ(Polyline({{1.0, 1.0}}).distance({4.0, 5.0}), 5.0);
  const Polyline segment({{0.0, 0.0}, {1.0, 0.0}});
  std::size_t hint = 3;
  EXPECT_DOUBLE_EQ(segment.distance({0.5, -2.0}, hint), 2.0);
  EXPECT_EQ(hint, 0u);
}

// A circle (and a sinusoid without y drift) repeats its path after 2 pi / |w|: at(t + period)
// is at(t), and the sampled path of a run of many laps is one lap, whose distances equal
// those of the path sampled over every lap.
TEST(Polyline, RepeatingPathsAreSampledOverOnePeriod) {
  const auto circle = make_trajectory(CircleParams{{1.0, -2.0}, 2.0, -0.15, 0.3});
  ASSERT_TRUE(circle->period());
  const double period = *circle->period();
  EXPECT_DOUBLE_EQ(period, 2.0 * std::numbers::pi / 0.15);
  for (const double t : {0.0, 3.7, 40.0}) {
    EXPECT_LT((circle->at(t + period).position - circle->at(t).position).norm(), 1e-12);
  }
  const Polyline laps = Polyline::sample(*circle, 50.0 * period, 0.0125);
  EXPECT_EQ(laps.vertices().size(), static_cast<std::size_t>(std::ceil(period / 0.0125)) + 1);
  // The same distances as three laps sampled in full, to the chords' sag (R (1 - cos) < 1e-6).
  std::vector<Vec2> full;
  for (double t = 0.0; t <= 3.0 * period; t += 0.0125) full.push_back(circle->at(t).position);
  const Polyline three(full);
  for (const Vec2& p : {Vec2{0.0, 0.0}, Vec2{3.5, -2.0}, Vec2{-4.0, 1.0}}) {
    EXPECT_NEAR(laps.distance(p), three.distance(p), 1e-6);
  }
  const auto sway = make_trajectory(SinusoidParams{{0.0, 0.0}, 1.0, 0.3, 0.0});
  ASSERT_TRUE(sway->period());
  EXPECT_DOUBLE_EQ(*sway->period(), 2.0 * std::numbers::pi / 0.3);
  EXPECT_FALSE(make_trajectory(SinusoidParams{{0.0, 0.0}, 1.0, 0.3, 0.2})->period());
  EXPECT_FALSE(make_trajectory(LineParams{})->period());
}

// A budgeted query gives the exact distance when its budget covers the tests it needs, and
// nothing (with the budget spent) when it is one test short: never an estimate.
TEST(Polyline, ABudgetedQueryIsExactOrAbsent) {
  const auto spiral = make_trajectory(SpiralParams{0.5, 0.04, 0.9});
  const Polyline path = Polyline::sample(*spiral, 40.0, 0.0125);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-4.0, 4.0);
  for (int i = 0; i < 200; ++i) {
    const Vec2 p{coordinate(rng), coordinate(rng)};
    std::size_t hint = 0;
    constexpr std::uint64_t kPlenty = 1'000'000;
    std::uint64_t budget = kPlenty;
    const std::optional<double> d = path.distance(p, hint, budget);
    ASSERT_TRUE(d);
    EXPECT_DOUBLE_EQ(*d, test::brute_force_distance(path, p));
    const std::uint64_t used = kPlenty - budget;
    EXPECT_GE(used, 8u);  // the first leaf's segments at least
    hint = 0;
    budget = used;
    EXPECT_EQ(path.distance(p, hint, budget), d);
    EXPECT_EQ(budget, 0u);
    hint = 0;
    budget = used - 1;
    EXPECT_FALSE(path.distance(p, hint, budget));
    EXPECT_EQ(budget, 0u);
  }
}

// The worst case: from the centre of many laps every box is nearer than the 2 m to the
// nearest chord, so a query tests every segment of every lap.
TEST(Polyline, AtTheCentreOfManyLapsAQueryTestsEverySegment) {
  const Polyline laps = test::laps_of_a_circle(20'000, 20.0);
  std::size_t hint = 0;
  std::uint64_t budget = std::numeric_limits<std::uint64_t>::max();
  const Vec2 centre{1e-7, 0.0};
  const std::optional<double> d = laps.distance(centre, hint, budget);
  ASSERT_TRUE(d);
  EXPECT_DOUBLE_EQ(*d, test::brute_force_distance(laps, centre));
  EXPECT_GE(std::numeric_limits<std::uint64_t>::max() - budget, 20'000u);
  // Beside the path, the same path takes a leaf per lap and the boxes down to it.
  budget = std::numeric_limits<std::uint64_t>::max();
  EXPECT_TRUE(laps.distance({2.001, 0.0}, hint, budget));
  EXPECT_LE(std::numeric_limits<std::uint64_t>::max() - budget, 20u * 40u);
}

}  // namespace
}  // namespace wmr
