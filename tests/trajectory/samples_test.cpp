#include "trajectory/samples.hpp"

#include <gtest/gtest.h>

namespace wmr {
namespace {

// The cubic Hermite curve with parabola tangents reproduces quadratic motion exactly, even on
// uneven sample times, so position and velocity can be checked against the closed form.
Vec2 quadratic_position(double t) { return {1.0 + 2.0 * t + 0.5 * t * t, 3.0 * t - t * t}; }
Vec2 quadratic_velocity(double t) { return {2.0 + t, 3.0 - 2.0 * t}; }

TEST(SamplesTrajectory, ReproducesQuadraticMotionOnUnevenTimes) {
  SamplesParams p;
  for (const double t : {0.0, 0.3, 1.0, 1.2, 2.5, 2.6, 4.0}) {
    p.t.push_back(t);
    p.x.push_back(quadratic_position(t).x());
    p.y.push_back(quadratic_position(t).y());
  }
  const SamplesTrajectory samples(p);
  for (double t = 0.0; t <= 4.0; t += 0.05) {
    const ReferenceSample s = samples.at(t);
    EXPECT_NEAR((s.position - quadratic_position(t)).norm(), 0.0, 1e-12) << "t=" << t;
    EXPECT_NEAR((s.velocity - quadratic_velocity(t)).norm(), 0.0, 1e-12) << "t=" << t;
  }
}

TEST(SamplesTrajectory, TwoSamplesAreAStraightLine) {
  const SamplesTrajectory samples(SamplesParams{.t = {1.0, 3.0}, .x = {0.0, 4.0}, .y = {0.0, 2.0}});
  EXPECT_NEAR((samples.at(2.0).position - Vec2(2.0, 1.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((samples.at(2.0).velocity - Vec2(2.0, 1.0)).norm(), 0.0, 1e-15);
}

TEST(SamplesTrajectory, RestsAtTheEndSamplesOutsideTheirTimes) {
  const SamplesTrajectory samples(SamplesParams{.t = {1.0, 3.0}, .x = {0.0, 4.0}, .y = {0.0, 2.0}});
  EXPECT_EQ(samples.at(3.0).velocity, Vec2(2.0, 1.0));  // the last sample itself still moves
  EXPECT_EQ(samples.at(0.0).position, Vec2(0.0, 0.0));
  EXPECT_EQ(samples.at(0.0).velocity, Vec2(0.0, 0.0));
  EXPECT_EQ(samples.at(10.0).position, Vec2(4.0, 2.0));
  EXPECT_EQ(samples.at(10.0).velocity, Vec2(0.0, 0.0));
}

}  // namespace
}  // namespace wmr
