#include "trajectory/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wmr {
namespace {

// Each closed-form velocity must equal the central finite difference of the position, and
// each acceleration that of the velocity. With h = 1e-5 s the difference's truncation error
// is |p'''| h^2 / 6 < 1e-10 m/s for these paths, and its rounding error is about
// 1e-16 * |p| / h < 1e-10 m/s. The test times stay off the samples' knots and the mixed
// path's joints, where the acceleration jumps.
void expect_velocity_is_derivative(const TrajectoryParams& params, double t_end) {
  const auto trajectory = make_trajectory(params);
  constexpr double h = 1e-5;
  for (double t = 0.37; t < t_end; t += 1.13) {
    const Vec2 difference =
        (trajectory->at(t + h).position - trajectory->at(t - h).position) / (2 * h);
    const Vec2 velocity = trajectory->at(t).velocity;
    EXPECT_NEAR(velocity.x(), difference.x(), 1e-8) << trajectory_type_name(params) << " t=" << t;
    EXPECT_NEAR(velocity.y(), difference.y(), 1e-8) << trajectory_type_name(params) << " t=" << t;
    const Vec2 velocity_difference =
        (trajectory->at(t + h).velocity - trajectory->at(t - h).velocity) / (2 * h);
    const Vec2 acceleration = trajectory->at(t).acceleration;
    EXPECT_NEAR(acceleration.x(), velocity_difference.x(), 1e-8)
        << trajectory_type_name(params) << " t=" << t;
    EXPECT_NEAR(acceleration.y(), velocity_difference.y(), 1e-8)
        << trajectory_type_name(params) << " t=" << t;
  }
}

TEST(TrajectoryVelocity, LineMatchesFiniteDifference) {
  expect_velocity_is_derivative(LineParams{{0.5, -1.0}, {0.25, 0.1}}, 40.0);
}

TEST(TrajectoryVelocity, CircleMatchesFiniteDifference) {
  expect_velocity_is_derivative(CircleParams{{1.0, 2.0}, 2.0, -0.15, 0.4}, 40.0);
}

TEST(TrajectoryVelocity, SinusoidMatchesFiniteDifference) {
  expect_velocity_is_derivative(SinusoidParams{{0.0, 1.0}, 1.0, 0.3, 0.2}, 40.0);
}

TEST(TrajectoryVelocity, SpiralMatchesFiniteDifference) {
  expect_velocity_is_derivative(SpiralParams{0.5, 0.04, 0.3}, 40.0);
}

TEST(TrajectoryVelocity, MixedMatchesFiniteDifferenceAwayFromCorners) {
  MixedParams p;
  p.speed = 0.25;
  p.segments = {{MixedSegment::Kind::kStraight, 5.0, 0.0, 0.0},
                {MixedSegment::Kind::kArc, 10.0, -0.3, 0.0},
                {MixedSegment::Kind::kArc, 10.0, 0.2, 0.0}};
  expect_velocity_is_derivative(p, 30.0);
}

TEST(TrajectoryVelocity, SamplesMatchFiniteDifference) {
  SamplesParams p;
  for (int i = 0; i <= 40; ++i) {
    const double t = 1.0 * i;
    p.t.push_back(t);
    p.x.push_back(std::cos(0.2 * t));
    p.y.push_back(0.1 * t);
  }
  expect_velocity_is_derivative(p, 40.0);
}

TEST(TrajectoryShapes, CircleHasItsRadiusAndSpeed) {
  const auto circle = make_trajectory(CircleParams{{1.0, 2.0}, 2.0, -0.15, 0.4});
  for (double t = 0.0; t < 40.0; t += 3.0) {
    const ReferenceSample s = circle->at(t);
    EXPECT_NEAR((s.position - Vec2(1.0, 2.0)).norm(), 2.0, 1e-14);
    EXPECT_NEAR(s.velocity.norm(), 0.3, 1e-14);
  }
  EXPECT_NEAR(circle->at(0.0).position.x(), 1.0 + 2.0 * std::cos(0.4), 1e-15);
}

// The paper's sinusoid advances in y at a constant rate while it swings in x: from its
// positions alone, y(t) - y(0) = vy t and x(t) = x0 + A sin(w t), so x stays within A of x0
// and returns to x0 every pi / w.
TEST(TrajectoryShapes, SinusoidAdvancesInYAtAConstantRate) {
  const auto sinusoid = make_trajectory(SinusoidParams{{0.5, 1.0}, 1.5, 0.3, 0.2});
  const Vec2 start = sinusoid->at(0.0).position;
  EXPECT_EQ(start, Vec2(0.5, 1.0));
  double widest = 0.0;
  for (double t = 0.5; t < 40.0; t += 0.5) {
    const Vec2 p = sinusoid->at(t).position;
    EXPECT_NEAR((p.y() - start.y()) / t, 0.2, 1e-14) << t;
    widest = std::max(widest, std::abs(p.x() - start.x()));
  }
  EXPECT_LE(widest, 1.5);
  EXPECT_GT(widest, 1.49);  // it reaches the amplitude, at t = (k + 1/2) pi / w
  EXPECT_NEAR(sinusoid->at(std::numbers::pi / 0.3).position.x(), 0.5, 1e-14);
}

TEST(TrajectoryShapes, SpiralSpeedGrowsExponentially) {
  // |p'| = a e^(g t) sqrt(g^2 + w^2).
  const auto spiral = make_trajectory(SpiralParams{0.5, 0.04, 0.3});
  for (double t = 0.0; t < 40.0; t += 5.0) {
    EXPECT_NEAR(spiral->at(t).velocity.norm(), 0.5 * std::exp(0.04 * t) * std::hypot(0.04, 0.3),
                1e-14);
  }
}

}  // namespace
}  // namespace wmr
