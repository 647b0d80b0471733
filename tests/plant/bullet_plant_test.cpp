#include "plant/bullet/bullet_plant.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/angles.hpp"
#include "model/robot_description.hpp"
#include "plant/open_loop.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

using std::numbers::pi;

using test::kShippedGeometry;

using test::Circle;
using test::drive;
using test::fit_circle;

TEST(BulletPlant, StartsAtRestOnTheGroundWherePlaced) {
  BulletPlant plant(test::shipped_robot(), PhysicsParams{}, kShippedGeometry);
  plant.reset({1.0, -2.0, 0.7});
  const Pose2 p = plant.pose();
  // After settling, R has not moved more than a millimetre and the chassis stands level,
  // with R at the wheel-axis height of 0.1 m (sphere wheels sink < 1 mm into the ground).
  EXPECT_NEAR(p.x, 1.0, 1e-3);
  EXPECT_NEAR(p.y, -2.0, 1e-3);
  EXPECT_NEAR(p.theta, 0.7, 1e-3);
  std::vector<double> extras(plant.extra_channel_names().size());
  plant.extra_channels(extras);
  EXPECT_NEAR(extras[0], 0.1, 1e-3);  // z
  EXPECT_NEAR(extras[1], 0.0, 1e-3);  // roll
  EXPECT_NEAR(extras[2], 0.0, 1e-3);  // pitch
  EXPECT_NEAR(extras[3], 0.0, 1e-3);  // omega_r_measured
}

// w_r = 5, w_l = 4 rad/s: v = r (wr + wl) / 2 = 0.45 m/s and a circle of radius
// (b/2)(wr + wl)/(wr - wl) = 1.35 m for wheels that hold their targets. The servos (gain k,
// physics.motor) hold each wheel at target - torque / k: in the steady turn the inner wheel
// drives and the outer one brakes against the rest of the robot, so the radius the logged
// torques predict, with the wheels rolling, is under 1.35 m (by 0.27 % at k = 15, as in the
// MuJoCo plant; measured 0.264 %). The fitted circle must be that one within 0.02 % from every
// start heading (measured: -0.0093 % at 0, 0.3, 0.7 and 1.2 rad at 1/240 s). A rounded rectangle
// (friction snapping to the world axes) would leave a residual of centimetres around the best
// circle.
TEST(BulletPlantOpenLoop, ConstantWheelSpeedsDriveACircle) {
  BulletPlant plant(test::shipped_robot(), PhysicsParams{}, kShippedGeometry);
  const double gain = servo_gain(test::shipped_robot(), PhysicsParams{}.motor);
  const std::vector<std::string> names = plant.extra_channel_names();
  const auto channel = [&](const std::string& name) {
    std::vector<double> values(names.size());
    plant.extra_channels(values);
    return values[static_cast<std::size_t>(std::find(names.begin(), names.end(), name) -
                                           names.begin())];
  };
  for (const double heading : {0.0, 0.3, 0.7, 1.2}) {
    plant.reset({0.0, 0.0, heading});
    const std::vector<Pose2> poses = drive(plant, {5.0, 4.0}, 22.0);    // more than one lap
    const std::vector<Pose2> settled(poses.begin() + 40, poses.end());  // after 2 s
    const double right = 5.0 - channel("torque_r") / gain;              // [rad/s]
    const double left = 4.0 - channel("torque_l") / gain;
    const double predicted = 0.5 * kShippedGeometry.track_width * (right + left) / (right - left);
    const Circle c = fit_circle(settled);
    EXPECT_NEAR(c.radius, predicted, 2e-4 * predicted) << "heading " << heading;
    EXPECT_LT(predicted, 1.35);
    EXPECT_GT(predicted, 1.35 * (1.0 - 0.004));
    EXPECT_LT(c.residual_rms, 1e-3) << "heading " << heading;
    double path = 0.0;
    for (std::size_t i = 1; i < settled.size(); ++i) {
      path += (settled[i].position() - settled[i - 1].position()).norm();
    }
    const double speed = path / (0.05 * static_cast<double>(settled.size() - 1));
    EXPECT_NEAR(speed, 0.45, 0.01 * 0.45) << "heading " << heading;
  }
}

// Equal wheel speeds: 5 rad/s is 0.5 m/s, so 20 s cover 10 m along the initial heading.
TEST(BulletPlantOpenLoop, EqualWheelSpeedsDriveStraight) {
  BulletPlant plant(test::shipped_robot(), PhysicsParams{}, kShippedGeometry);
  plant.reset({0.0, 0.0, 0.3});
  const std::vector<Pose2> poses = drive(plant, {5.0, 5.0}, 20.0);
  const Vec2 heading{std::cos(0.3), std::sin(0.3)};
  double max_lateral = 0.0;
  for (const Pose2& p : poses) {
    max_lateral = std::max(max_lateral, std::abs(heading.x() * p.y - heading.y() * p.x));
  }
  EXPECT_GT(poses.back().position().dot(heading), 9.8);
  EXPECT_LT(max_lateral, 0.01);
}

// Opposite wheel speeds of 3 rad/s: w = r (wr - wl) / b = 0.1 * 6 / 0.3 = 2 rad/s in place.
TEST(BulletPlantOpenLoop, OppositeWheelSpeedsSpinInPlace) {
  BulletPlant plant(test::shipped_robot(), PhysicsParams{}, kShippedGeometry);
  plant.reset({0.5, 0.5, 0.0});
  const std::vector<Pose2> poses = drive(plant, {3.0, -3.0}, 6.0);
  // The yaw rate after a 1 s spin-up, from the unwrapped heading.
  double turned = 0.0;
  for (std::size_t i = 21; i < poses.size(); ++i) {
    turned += wrap_angle(poses[i].theta - poses[i - 1].theta);
  }
  const double rate = turned / (0.05 * static_cast<double>(poses.size() - 21));
  EXPECT_NEAR(rate, 2.0, 0.03 * 2.0);
  double drift = 0.0;
  for (const Pose2& p : poses) drift = std::max(drift, std::hypot(p.x - 0.5, p.y - 0.5));
  EXPECT_LT(drift, 0.02);
}

// The artifact that physics.contact_frame: wheel removes, kept selectable and tested so that
// the comparison stays real: when the wheels slide (here a 2 N m motor, over the tyres' ~1.8
// N m grip, spins them at a step start), Bullet 3.24's own friction rows follow the world x
// and y axes, and its row-by-row friction update clips them together, so the same start that
// keeps straight at heading 0 veers off at 0.3 rad (measured: 0.1 mm and 279 mm over 10 m).
// (The Coulomb block, physics.friction_solve: coulomb, does not depend on the rows' basis.)
TEST(BulletPlantOpenLoop, WorldFrameSlidingWheelsDependOnTheWorldHeading) {
  PhysicsParams strong;
  strong.wheel_effort = 2.0;
  strong.contact_frame = ContactFrame::kWorld;
  strong.friction_solve = FrictionSolve::kRows;
  auto lateral_drift = [&](double heading) {
    BulletPlant plant(test::shipped_robot(), strong, kShippedGeometry);
    plant.reset({0.0, 0.0, heading});
    const Pose2 end = drive(plant, {5.0, 5.0}, 10.0).back();
    return std::abs(std::cos(heading) * end.y - std::sin(heading) * end.x);
  };
  EXPECT_LT(lateral_drift(0.0), 0.01);
  EXPECT_GT(lateral_drift(0.3), 0.05);
}

TEST(BulletPlant, TwoRunsAreIdentical) {
  auto run = [] {
    BulletPlant plant(test::shipped_robot(), PhysicsParams{}, kShippedGeometry);
    plant.reset({0.0, 0.0, 0.0});
    return drive(plant, {4.0, 2.0}, 2.0);
  };
  const auto a = run();
  const auto b = run();
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    EXPECT_EQ(a[i].theta, b[i].theta);
  }
}

}  // namespace
}  // namespace wmr
