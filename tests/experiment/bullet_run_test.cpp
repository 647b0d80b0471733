// Closed-loop runs on the Bullet plant, compared with the kinematic plant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "experiment/run.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

ScenarioRun run_both(const char* name, const std::vector<Override>& overrides = {}) {
  const Scenario s =
      load_scenario(test::source_dir() / "scenarios" / (std::string(name) + ".yaml"), overrides);
  return run_scenario(s, {"kinematic", "bullet"});
}

double gap_field(const ScenarioRun& run, const std::string& name) {
  for (const MetricField& f : run.gap()->fields()) {
    if (f.name == name) return f.value;
  }
  ADD_FAILURE() << "no gap field " << name;
  return 0.0;
}

const ChannelSummary& channel(const PlantRun& run, const std::string& name) {
  const ChannelSummary* c = run.channel(name);
  if (!c) throw std::runtime_error("no channel " + name);
  return *c;
}

// After the 10 s transient the smooth scenarios ask for no more torque than the motors have,
// and the wheels do not slip, so the plants differ by what is left of the start-up (decaying
// with 1/|k_l| = 10 s from a few cm: about 1 cm at t = 10 s), by the tyres sinking < 1 mm
// into the ground (an along-track lag of v (dr/r) / |k_l| ~ 3 mm), and by the motors' lag of
// about one physics step (v * 1/240 s, about 1 mm). Hence "a few cm": the RMS gap must stay under
// 2 cm.
class SmoothScenarioOnBullet : public ::testing::TestWithParam<const char*> {};

TEST_P(SmoothScenarioOnBullet, StaysWithinTwoCentimetresOfTheKinematicPlant) {
  const ScenarioRun run = run_both(GetParam());
  ASSERT_FALSE(run.failed());
  ASSERT_TRUE(run.gap());
  EXPECT_LT(gap_field(run, "rms_position_gap_settled"), 0.02);
  EXPECT_LT(run.plants[1].metrics.rms_cross_track_settled, 0.02);
  // The chassis stays level and on the ground.
  EXPECT_LT(channel(run.plants[1], "roll").max_abs, 0.01);
  EXPECT_LT(channel(run.plants[1], "pitch").max_abs, 0.01);
  EXPECT_NEAR(channel(run.plants[1], "z").mean, 0.1, 2e-3);
}

INSTANTIATE_TEST_SUITE_P(Paper, SmoothScenarioOnBullet,
                         ::testing::Values("line", "circle", "sinusoid"));

// The mixed path's corners ask a wheel to reverse at once. A 1 N m motor reverses a wheel's
// 4 rad/s in about 0.1 s (I_eff ~ 0.03 kg m^2 with the chassis' share), so at each corner the
// robot rolls ~2.5 cm on its old heading and falls behind the ideal one; with k_l = -0.1 that
// lag decays over 10 s, so the four corners' lags overlap. The documented bound: RMS gap
// after the transient under 15 cm, and never more than 30 cm.
TEST(MixedScenarioOnBullet, GapStaysUnderItsDocumentedBound) {
  const ScenarioRun run = run_both("mixed");
  ASSERT_FALSE(run.failed());
  EXPECT_LT(gap_field(run, "rms_position_gap_settled"), 0.15);
  EXPECT_LT(gap_field(run, "max_position_gap"), 0.30);
  // The corners are where the motors saturate: some, but not most, of the physics steps.
  const double saturation = channel(run.plants[1], "torque_saturation").mean;
  EXPECT_GT(saturation, 0.01);
  EXPECT_LT(saturation, 0.5);
}

// With 0.05 N m motors the robot can accelerate at most 2 * 0.05 / 0.1 / 5.05 = 0.2 m/s^2 and
// cannot follow the circle's start; it lags far behind the ideal plant, and the log says the
// motors were saturated.
TEST(MotorLimitsOnBullet, TinyEffortMakesTheRobotLagAndIsFlagged) {
  const ScenarioRun normal = run_both("circle");
  const ScenarioRun weak = run_both("circle", {{"physics.wheel_effort", "0.05"}});
  EXPECT_GT(gap_field(weak, "rms_position_gap"), 10.0 * gap_field(normal, "rms_position_gap"));
  EXPECT_GT(channel(weak.plants[1], "torque_saturation").mean, 0.3);
  EXPECT_LT(channel(normal.plants[1], "torque_saturation").mean, 0.05);
  // The per-row flag is in the log where the lag starts.
  EXPECT_GT(weak.plants[1].log.extras_of(1)[7], 0.9);
}

// Encoders with the true geometry and no slip: odometry feedback tracks as well as the truth,
// and its drift stays below a centimetre.
TEST(OdometryOnBullet, TracksAndReportsItsDrift) {
  const ScenarioRun run = run_both("circle", {{"physics.feedback", "odometry"}});
  ASSERT_FALSE(run.failed());
  EXPECT_LT(run.plants[1].metrics.rms_cross_track_settled, 0.02);
  EXPECT_LT(std::abs(run.plants[1].metrics.final_e_l), 0.02);
  EXPECT_LT(channel(run.plants[1], "odom_drift").max_abs, 0.01);
}

// Fed its own odometry, the controller's errors are those of the odometry pose, row by row;
// and a robot that believes r 2 % too large then strays from the path, where the same robot
// fed the true pose stays on it.
TEST(OdometryOnBullet, FeedbackComesFromTheOdometry) {
  const ScenarioRun truth = run_both("circle", {{"robot.calibration.wheel_radius_scale", "1.02"}});
  const ScenarioRun odometry = run_both("circle", {{"robot.calibration.wheel_radius_scale", "1.02"},
                                                   {"physics.feedback", "odometry"}});
  const RunLog& log = odometry.plants[1].log;
  const auto& names = log.extra_names;
  const std::size_t x_odom = std::find(names.begin(), names.end(), "x_odom") - names.begin();
  for (std::size_t k = 0; k < log.rows.size(); k += 50) {
    const Vec2 odom{log.extras_of(k)[x_odom], log.extras_of(k)[x_odom + 1]};
    const double e_l = (log.rows[k].reference.position - odom).norm() - 0.05;
    EXPECT_NEAR(log.rows[k].command.errors.e_l, e_l, 1e-12) << "row " << k;
  }
  // Odometry and controller share the believed geometry, so in the odometry's frame the loop
  // is the ideal one: its e_l converges as on the kinematic plant (1 cm at 40 s).
  EXPECT_LT(std::abs(odometry.plants[1].metrics.final_e_l), 0.02);
  EXPECT_LT(truth.plants[1].metrics.rms_cross_track_settled, 0.02);
  EXPECT_GT(odometry.plants[1].metrics.rms_cross_track_settled,
            3.0 * truth.plants[1].metrics.rms_cross_track_settled);
}

// Believing r 2 % too large, odometry overstates every distance by 2 %; with the true pose
// as feedback the robot still drives the path, and the drift reaches about 2 % of the
// distance travelled.
TEST(OdometryOnBullet, MiscalibratedRadiusDriftsTwoPercentOfTheDistance) {
  const ScenarioRun run = run_both("circle", {{"robot.calibration.wheel_radius_scale", "1.02"}});
  const RunLog& log = run.plants[1].log;
  double travelled = 0.0;
  for (std::size_t i = 1; i < log.rows.size(); ++i) {
    travelled += (log.rows[i].pose.position() - log.rows[i - 1].pose.position()).norm();
  }
  EXPECT_NEAR(channel(run.plants[1], "odom_drift").final, 0.02 * travelled, 0.2 * 0.02 * travelled);
}

}  // namespace
}  // namespace wmr
