// The sensor models between a plant and its controller, against closed forms.
#include "plant/sensed_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "control/controllers/carrot_iol.hpp"
#include "core/angles.hpp"
#include "core/diff_drive.hpp"
#include "plant/kinematic/kinematic_plant.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"
#include "trajectory/analytic.hpp"

namespace wmr {
namespace {

using test::kShippedGeometry;
constexpr double kControlStep = 0.05;  // [s], the controller period

std::unique_ptr<SensedPlant> sensed(const SensorParams& sensors, bool read_encoders,
                                    const DiffDriveGeometry& believed = kShippedGeometry) {
  return std::make_unique<SensedPlant>(std::make_unique<KinematicPlant>(kShippedGeometry), sensors,
                                       believed, read_encoders);
}

SensorParams with_latency(int samples) {
  SensorParams sensors;
  sensors.latency = samples;
  return sensors;
}

// Latency n hands the controller the true pose of n steps before, bit for bit, and the
// starting pose until there are n steps; with none, the pose itself.
TEST(SensedPlant, LatencyGivesThePoseOfNStepsEarlier) {
  const Pose2 start{0.5, -0.2, 0.3};
  for (const int latency : {0, 1, 2, kMaxLatencySamples}) {
    const auto plant = sensed(with_latency(latency), false);
    plant->reset(start);
    std::vector<Pose2> truth{plant->pose()};
    for (int k = 1; k <= 40; ++k) {
      plant->apply({3.0 + 0.1 * k, 2.0 - 0.05 * k});
      plant->advance(kControlStep);
      truth.push_back(plant->pose());
      const Pose2& expected = truth[static_cast<std::size_t>(std::max(0, k - latency))];
      EXPECT_EQ(plant->feedback_pose().x, expected.x) << "latency " << latency << " step " << k;
      EXPECT_EQ(plant->feedback_pose().y, expected.y) << "latency " << latency << " step " << k;
      EXPECT_EQ(plant->feedback_pose().theta, expected.theta) << "latency " << latency;
    }
  }
}

// An encoder reads the angle of the last tick it passed: 0 <= angle - reading < 2 pi / N.
TEST(SensedPlant, QuantisationErrorIsUnderOneTick) {
  for (const int resolution : {1, 1024, 4096}) {
    const double tick = 2.0 * std::numbers::pi / resolution;
    for (double angle = -50.0; angle < 50.0; angle += 0.0137) {
      const double error = angle - quantise_angle(angle, resolution);
      EXPECT_GE(error, 0.0) << angle;
      EXPECT_LT(error, tick * (1.0 + 1e-9)) << angle;
    }
  }
  EXPECT_EQ(quantise_angle(1.2345, 0), 1.2345);
}

// Driving straight, both wheels read the same ticks, so odometry goes straight along the true
// heading and is behind by less than one tick's arc r 2 pi / N, however far it drives.
TEST(SensedPlant, QuantisedOdometryOnALineIsWithinOneTicksArc) {
  SensorParams sensors;
  sensors.encoder_resolution = 1024;
  const double tick_arc = kShippedGeometry.wheel_radius * 2.0 * std::numbers::pi / 1024;
  const auto plant = sensed(sensors, true);
  plant->reset({0.0, 0.0, 0.4});
  for (int k = 0; k < 400; ++k) {
    plant->apply({2.345, 2.345});
    plant->advance(kControlStep);
    const double along = plant->pose().position().norm() - plant->feedback_pose().position().norm();
    EXPECT_GE(along, -1e-12);
    EXPECT_LT(along, tick_arc);
    EXPECT_NEAR(plant->feedback_pose().theta, 0.4, 1e-12);
  }
}

// A heading error left by quantisation grows into a drift proportional to the distance. Turning
// in place by +-0.3 tick, the right wheel reads 0 and the left -1 tick: odometry believes the
// arc of travels (0, -tick), a turn of r tick / b where the robot turned 0.6 r tick / b. Then
// driving whole ticks straight, both readings advance alike, and the odometry's straight line
// leaves from its believed pose along its believed heading.
TEST(SensedPlant, QuantisationDriftGrowsAsTheHeadingErrorPredicts) {
  const int resolution = 64;
  const double tick = 2.0 * std::numbers::pi / resolution;
  SensorParams sensors;
  sensors.encoder_resolution = resolution;
  const auto plant = sensed(sensors, true);
  plant->reset({});
  plant->apply({0.3 * tick / kControlStep, -0.3 * tick / kControlStep});
  plant->advance(kControlStep);
  // The believed arc: v = r (0 - tick) / 2, w = r tick / b over unit time.
  const double v = -kShippedGeometry.wheel_radius * tick / 2.0;
  const double w = kShippedGeometry.wheel_radius * tick / kShippedGeometry.track_width;
  const Vec2 believed_start{v / w * std::sin(w), v / w * (1.0 - std::cos(w))};
  EXPECT_NEAR(plant->feedback_pose().theta, w, 1e-12);
  EXPECT_NEAR(plant->pose().theta, 0.6 * w, 1e-12);
  EXPECT_NEAR((plant->feedback_pose().position() - believed_start).norm(), 0.0, 1e-12);
  const double true_heading = 0.6 * w;
  for (int k = 1; k <= 100; ++k) {
    plant->apply(
        {3.0 * tick / kControlStep, 3.0 * tick / kControlStep});  // three whole ticks a step
    plant->advance(kControlStep);
    const double distance = k * 3.0 * tick * kShippedGeometry.wheel_radius;
    const Vec2 believed = believed_start + distance * Vec2{std::cos(w), std::sin(w)};
    const Vec2 truth = distance * Vec2{std::cos(true_heading), std::sin(true_heading)};
    EXPECT_NEAR((plant->feedback_pose().position() - believed).norm(), 0.0, 1e-10) << k;
    EXPECT_NEAR((plant->pose().position() - truth).norm(), 0.0, 1e-10) << k;
  }
  // So the drift is the start's offset plus 2 sin(0.2 w) per metre driven.
  const double drift = (plant->feedback_pose().position() - plant->pose().position()).norm();
  const double driven = 300.0 * tick * kShippedGeometry.wheel_radius;
  EXPECT_NEAR(drift,
              (believed_start + driven * Vec2{std::cos(w), std::sin(w)} -
               driven * Vec2{std::cos(true_heading), std::sin(true_heading)})
                  .norm(),
              1e-10);
  EXPECT_GT(drift, driven * 2.0 * std::sin(0.2 * w) - believed_start.norm());
}

// Noise with a seed repeats exactly; another seed draws other numbers; the readings' spread
// is the configured standard deviation within what 20,000 draws allow (the sample standard
// deviation's own spread is sigma / sqrt(2 n), 0.5 %: 3 % is six of those), with no mean and
// no correlation between the wheels.
TEST(SensedPlant, EncoderNoiseIsSeededAndHasItsStandardDeviation) {
  SensorParams sensors;
  sensors.encoder_noise = 0.002;  // [rad]
  sensors.seed = 42;
  const auto first = sensed(sensors, true);
  const auto second = sensed(sensors, true);
  sensors.seed = 43;
  const auto other = sensed(sensors, true);
  for (SensedPlant* plant : {first.get(), second.get(), other.get()}) plant->reset({});
  constexpr int kReadings = 20000;
  double sum = 0.0, sum_sq = 0.0, cross = 0.0;
  int differ = 0;
  for (int i = 0; i < kReadings; ++i) {
    const WheelAngles a = first->read_encoders();
    const WheelAngles b = second->read_encoders();
    const WheelAngles c = other->read_encoders();
    EXPECT_EQ(a.right, b.right);
    EXPECT_EQ(a.left, b.left);
    differ += a.right != c.right;
    // The robot is at rest: the readings are the noise alone.
    sum += a.right + a.left;
    sum_sq += a.right * a.right + a.left * a.left;
    cross += a.right * a.left;
  }
  EXPECT_EQ(differ, kReadings);
  const double n = 2.0 * kReadings;
  const double sigma = std::sqrt(sum_sq / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sigma, 0.002, 0.03 * 0.002);
  EXPECT_NEAR(sum / n, 0.0, 4.0 * 0.002 / std::sqrt(n));
  EXPECT_NEAR(cross / kReadings / (0.002 * 0.002), 0.0, 0.05);
}

// The same seed gives the same run after a reset: the generator restarts with the plant.
TEST(SensedPlant, NoiseRestartsWithTheRun) {
  SensorParams sensors;
  sensors.encoder_noise = 0.01;
  const auto plant = sensed(sensors, true);
  plant->reset({});
  const WheelAngles first = plant->read_encoders();
  plant->read_encoders();
  plant->reset({});
  const WheelAngles again = plant->read_encoders();
  EXPECT_EQ(first.right, again.right);
  EXPECT_EQ(first.left, again.left);
}

// On a circle of steady wheel speeds, odometry that believes b' reports the turn rate scaled by
// b / b' and the distance exactly; a believed r' scales both by r' / r.
TEST(SensedPlant, MiscalibratedGeometryScalesTheReportedMotion) {
  const WheelSpeeds wheels{5.0, 4.0};
  const Twist truth = wheels_to_twist(kShippedGeometry, wheels);
  for (const DiffDriveGeometry believed :
       {DiffDriveGeometry{0.1, 0.306}, DiffDriveGeometry{0.1, 0.294}, DiffDriveGeometry{0.102, 0.3},
        DiffDriveGeometry{0.098, 0.306}}) {
    const auto plant = sensed({}, true, believed);
    plant->reset({});
    double believed_distance = 0.0;
    Pose2 previous = plant->feedback_pose();
    const int steps = 100;
    for (int k = 0; k < steps; ++k) {
      plant->apply(wheels);
      plant->advance(kControlStep);
      const Pose2 now = plant->feedback_pose();
      // The chord of each step's arc, turned back into its length.
      const double turn = wrap_angle(now.theta - previous.theta);
      believed_distance +=
          (now.position() - previous.position()).norm() * turn / (2.0 * std::sin(turn / 2.0));
      previous = now;
    }
    const double r_ratio = believed.wheel_radius / kShippedGeometry.wheel_radius;
    const double b_ratio = kShippedGeometry.track_width / believed.track_width;
    const double time = steps * kControlStep;
    EXPECT_NEAR(plant->feedback_pose().theta, truth.angular * time * r_ratio * b_ratio, 1e-12);
    EXPECT_NEAR(believed_distance, truth.linear * time * r_ratio, 1e-9);
    EXPECT_NEAR(plant->pose().theta, truth.angular * time, 1e-12);
  }
}

// The heading loop at rest: with the carrot still and R at distance rho from it, the
// controller's v is zero and w = -k_theta e_theta, so the robot turns in place and, with b =
// k_theta dt and a latency of n samples, the true error obeys e_(k+1) = e_k + b e_(k-n) (the
// starting error e_0 while k < n): z^(n+1) - z^n - b = 0.
// Jury's test: n = 0 is stable iff -2 < b < 0; n = 1 (z^2 - z - b) iff -1 < b < 0; n = 2
// (z^3 - z^2 - b: |a0| < 1 and 1 - a0^2 > |a0 a2 - a1| give b^2 + |b| < 1) iff
// -(sqrt 5 - 1) / 2 < b < 0. The one form of them: -2 sin(pi / (4 n + 2)) < b < 0.
struct HeadingRun {
  std::vector<double> e_theta;
};

HeadingRun heading_at_rest(int latency, double k_theta, double seconds) {
  const LineTrajectory carrot({{0.0, 0.0}, {0.0, 0.0}});
  CarrotIolParams params;
  params.k_theta = k_theta;
  CarrotIolController controller(params);
  const auto plant = sensed(with_latency(latency), false);
  // R at rho = 0.05 m behind the carrot, looking 0.3 rad away from it.
  const RunLog log = simulate(carrot, controller, {kShippedGeometry, params.rho, {}, {}}, *plant,
                              {-0.05, 0.0, 0.3}, {seconds, kControlStep});
  HeadingRun run;
  // The true heading error, of the true pose: the log's errors are those of the late one.
  for (const LogRow& row : log.rows) {
    run.e_theta.push_back(carrot_errors(row.pose, carrot.at(row.t).position, 0.05).e_theta);
  }
  return run;
}

double latency_bound(int latency) {
  return -2.0 * std::sin(std::numbers::pi / (4.0 * latency + 2.0)) / kControlStep;
}

TEST(SensedPlant, LatencyBoundsMatchTheirJuryDerivations) {
  EXPECT_NEAR(latency_bound(0), -2.0 / kControlStep, 1e-12);
  EXPECT_NEAR(latency_bound(1), -1.0 / kControlStep, 1e-12);
  EXPECT_NEAR(latency_bound(2), -(std::sqrt(5.0) - 1.0) / 2.0 / kControlStep, 1e-12);
}

TEST(SensedPlant, HeadingAtRestFollowsTheDelayedRecursion) {
  for (const int latency : {0, 1, 2}) {
    const double k_theta = -9.0;
    const HeadingRun run = heading_at_rest(latency, k_theta, 2.0);
    const double b = k_theta * kControlStep;
    std::vector<double> expected{run.e_theta.front()};
    for (std::size_t k = 0; k + 1 < run.e_theta.size(); ++k) {
      const std::size_t delayed = k >= static_cast<std::size_t>(latency) ? k - latency : 0;
      expected.push_back(expected[k] + b * expected[delayed]);
    }
    ASSERT_EQ(expected.size(), run.e_theta.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      EXPECT_NEAR(run.e_theta[k], expected[k], 1e-12) << "latency " << latency << " step " << k;
    }
  }
}

// 5 % inside its bound the heading error dies out; 5 % past it, it grows.
TEST(SensedPlant, LatencyMovesTheHeadingLoopsStabilityLimit) {
  for (const int latency : {0, 1, 2}) {
    const double bound = latency_bound(latency);
    const HeadingRun inside = heading_at_rest(latency, 0.95 * bound, 30.0);
    const HeadingRun outside = heading_at_rest(latency, 1.05 * bound, 6.0);
    EXPECT_LT(std::abs(inside.e_theta.back()), 1e-3 * 0.3) << "latency " << latency;
    double outside_peak = 0.0;
    for (const double e : outside.e_theta) outside_peak = std::max(outside_peak, std::abs(e));
    EXPECT_GT(outside_peak, 1.0) << "latency " << latency;
  }
}

}  // namespace
}  // namespace wmr
