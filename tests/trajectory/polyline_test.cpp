#include "trajectory/polyline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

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
  const auto& v = path.vertices();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(-4.0, 4.0);
  for (int i = 0; i < 500; ++i) {
    const Vec2 p{coordinate(rng), coordinate(rng)};
    double brute = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < v.size(); ++k) {
      const Vec2 ab = v[k + 1] - v[k];
      const double along = std::clamp((p - v[k]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      brute = std::min(brute, (p - v[k] - along * ab).norm());
    }
    EXPECT_DOUBLE_EQ(path.distance(p), brute);
  }
}

}  // namespace
}  // namespace wmr
