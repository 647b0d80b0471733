#include "trajectory/mixed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/angles.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"
#include "trajectory/path_fixtures.hpp"

namespace wmr {
namespace {

using std::numbers::pi;

using test::direction;

TEST(MixedTrajectory, ShippedScenarioHasSharpCornersAtThePapersTimes) {
  const Scenario s = load_scenario(test::source_dir() / "scenarios/mixed.yaml");
  const MixedTrajectory mixed(std::get<MixedParams>(s.trajectory));
  const std::vector<double> expected = {5.0, 15.0, 25.0, 35.0};
  ASSERT_EQ(mixed.corner_times(), expected);
  for (const double corner : expected) {
    const ReferenceSample before = mixed.at(corner - 1e-9);
    const ReferenceSample after = mixed.at(corner);
    // The position is continuous; the direction of travel jumps by the corner's 90 degrees.
    EXPECT_NEAR((after.position - before.position).norm(), 0.0, 1e-9);
    EXPECT_NEAR(wrap_angle(direction(after.velocity) - direction(before.velocity)), pi / 2, 1e-8)
        << "corner at " << corner;
  }
  for (double t = 0.0; t <= 40.0; t += 0.5) EXPECT_NEAR(mixed.at(t).velocity.norm(), 0.25, 1e-15);
}

TEST(MixedTrajectory, ArcHasTheRadiusOfSpeedOverTurnRate) {
  // 0.5 m/s at 0.25 rad/s: a circle of radius 2 m, centred 2 m to the left of the start.
  MixedParams p;
  p.speed = 0.5;
  p.heading = pi / 2;
  p.start = {1.0, 0.0};
  p.segments = {{MixedSegment::Kind::kArc, 8.0, 0.25, 0.0}};
  const MixedTrajectory arc(p);
  const Vec2 centre{-1.0, 0.0};
  for (double t = 0.0; t <= 8.0; t += 0.5) {
    EXPECT_NEAR((arc.at(t).position - centre).norm(), 2.0, 1e-13);
  }
  // After 8 s the heading has turned 2 rad; past the end the carrot goes straight.
  const double end_heading = pi / 2 + 2.0;
  const Vec2 end = arc.at(8.0).position;
  EXPECT_NEAR(
      (arc.at(10.0).position - end - 1.0 * Vec2(std::cos(end_heading), std::sin(end_heading)))
          .norm(),
      0.0, 1e-13);
}

TEST(MixedTrajectory, StraightPiecesJoinEndToEnd) {
  MixedParams p;
  p.speed = 1.0;
  p.segments = {{MixedSegment::Kind::kStraight, 2.0, 0.0, 0.0},
                {MixedSegment::Kind::kCorner, 0.0, 0.0, pi / 2},
                {MixedSegment::Kind::kStraight, 3.0, 0.0, 0.0}};
  const MixedTrajectory path(p);
  EXPECT_NEAR((path.at(2.0).position - Vec2(2.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((path.at(5.0).position - Vec2(2.0, 3.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((path.at(1.0).velocity - Vec2(1.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((path.at(2.0).velocity - Vec2(0.0, 1.0)).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace wmr
