#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/angles.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"
#include "trajectory/mixed.hpp"
#include "trajectory/path_fixtures.hpp"

namespace wmr {
namespace {

using std::numbers::pi;
constexpr double kCornerWindow = 0.7;  // T [s], the rounded turn centred on each corner time

MixedTrajectory shipped(const char* file) {
  const Scenario s = load_scenario(test::source_dir() / "scenarios" / file);
  return MixedTrajectory(std::get<MixedParams>(s.trajectory));
}

using test::direction;

// The reference's turn rate [rad/s]: (v x a) / |v|^2.
double turn_rate(const ReferenceSample& r) {
  const Vec2& v = r.velocity;
  const Vec2& a = r.acceleration;
  return (v.x() * a.y() - v.y() * a.x()) / v.squaredNorm();
}

// The turn must leave half the wheel-speed headroom to the feedback: (b/2)|w| <= (r omega_max -
// v) / 2, so |w| <= (r omega_max - v) / b, and both reference wheel speeds (v +- (b/2) w) / r
// stay within the limit.
TEST(MixedRounded, TurnRateStaysWithinHalfTheWheelSpeedHeadroom) {
  const Scenario s = load_scenario(test::source_dir() / "scenarios/mixed_rounded.yaml");
  const MixedTrajectory rounded(std::get<MixedParams>(s.trajectory));
  const double speed = std::get<MixedParams>(s.trajectory).speed;
  const double r = s.robot.wheel_radius;
  const double b = s.robot.track_width;
  const double omega_max = *s.controller.max_wheel_speed;
  const double max_turn_rate = (r * omega_max - speed) / b;  // 2.5 rad/s
  double largest = 0.0;
  for (double t = 0.0; t <= s.timing.duration; t += 0.001) {
    const ReferenceSample ref = rounded.at(t);
    EXPECT_NEAR(ref.velocity.norm(), speed, 1e-12);
    largest = std::max(largest, std::abs(turn_rate(ref)));
  }
  EXPECT_LE(largest, max_turn_rate);
  // The tightest turn is corner + left arc: pi / (2 T) + 0.157 rad/s.
  EXPECT_NEAR(largest, pi / (2 * kCornerWindow) + pi / 20, 1e-9);
  EXPECT_LE((speed + 0.5 * b * largest) / r, omega_max);
  // Its curvature bound: a radius of at least v / max_turn_rate = 0.1 m.
  EXPECT_GE(speed / largest, speed / max_turn_rate);
}

// Outside the windows the heading is the sharp path's: each window adds a turn of exactly pi/2.
// Inside, the heading differs from the sharp path's by at most pi/4, |w_c s| for s up to T/2 on
// either side of the corner, so one rounding moves the rest of the path by at most
// 2 int_0^{T/2} v 2 sin(w_c s / 2) ds = 8 (v / w_c) (1 - cos(pi / 8)), and the rounded reference
// at the k-th corner's time (k = 1, 2, ...) is within (k - 1/2) times that of the sharp corner.
TEST(MixedRounded, PassesTheSharpCornersAtTheirTimes) {
  const MixedTrajectory sharp = shipped("mixed.yaml");
  const MixedTrajectory rounded = shipped("mixed_rounded.yaml");
  EXPECT_TRUE(rounded.corner_times().empty());
  const double speed = sharp.at(0.0).velocity.norm();
  const double corner_rate = pi / (2 * kCornerWindow);                      // w_c [rad/s]
  const double shift = 8 * (speed / corner_rate) * (1 - std::cos(pi / 8));  // 0.068 m
  int k = 0;
  for (const double corner : sharp.corner_times()) {
    ++k;
    const double gap = (rounded.at(corner).position - sharp.at(corner).position).norm();
    EXPECT_LE(gap, (k - 0.5) * shift) << "corner at " << corner;
    for (const double side : {-1.0, 1.0}) {
      const double outside = corner + side * (0.5 * kCornerWindow + 1e-6);
      EXPECT_NEAR(wrap_angle(direction(rounded.at(outside).velocity) -
                             direction(sharp.at(outside).velocity)),
                  0.0, 1e-6)
          << "just " << (side < 0 ? "before" : "after") << " the window at " << corner;
    }
  }
  // Between two straights the reference at the corner's time is mid-turn, at
  // R_c (sin(pi/4) - pi/4, 1 - cos(pi/4)) from the sharp corner in the incoming frame, with
  // R_c = v / w_c: 0.303 R_c. The first corner follows a straight; the right arc after it
  // changes that by less than 1 mm.
  const double first = sharp.corner_times().front();
  const double corner_radius = speed / corner_rate;
  const double mid_turn =
      corner_radius * std::hypot(std::sin(pi / 4) - pi / 4, 1 - std::cos(pi / 4));
  EXPECT_NEAR((rounded.at(first).position - sharp.at(first).position).norm(), mid_turn, 1e-3);
}

}  // namespace
}  // namespace wmr
