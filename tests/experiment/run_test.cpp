#include "experiment/run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "control/controllers/carrot_iol.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "output/run_files.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

// "Converges" for a shipped scenario on the kinematic plant means, in numbers:
//  - e_l ends within 2 cm of zero. The exact form makes de_l/dt = k_l e_l, so e_l(40 s) is
//    e_l0 e^(-4) <= 1.25 cm for these starts (|e_l0| <= 0.66 m); the zero-order hold adds a
//    drift of about a_ref dt / (2 |k_l|) <= 0.5 cm on the curved paths.
//  - |e_theta| stays under 0.05 rad after the 10 s transient: with k_theta <= -2 its own
//    transient has decayed by e^-20, and what is left is the hold's lag on curves and the
//    kick of each sharp corner of the mixed path (about 0.02 rad at k_theta = -10).
//  - R stays within 2 cm RMS of the geometric path after the transient.
//  - Neither singularity guard acts and no NaN appears.
class ShippedScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScenario, ConvergesOnTheKinematicPlant) {
  const Scenario s =
      load_scenario(test::source_dir() / "scenarios" / (std::string(GetParam()) + ".yaml"));
  const ScenarioRun run = run_scenario(s, {"kinematic"});
  ASSERT_EQ(run.plants.size(), 1u);
  const RunMetrics& m = run.plants[0].metrics;
  ASSERT_FALSE(run.failed());
  const double e_l0 = run.plants[0].log.rows.front().command.errors.e_l;
  EXPECT_LE(std::abs(e_l0) * std::exp(s.controller.get<CarrotIolParams>().k_l * s.timing.duration),
            0.0125);
  EXPECT_LT(std::abs(m.final_e_l), 0.02);
  EXPECT_LT(m.max_abs_e_theta_settled, 0.05);
  EXPECT_LT(m.rms_cross_track_settled, 0.02);
  EXPECT_EQ(m.guarded_fraction, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Paper, ShippedScenario,
                         ::testing::Values("line", "circle", "sinusoid", "spiral", "mixed"));

// A controller that believes r is 2 % larger commands 1/1.02 of the wheel speeds for the
// same twist; the ideal plant, with the true r, then drives 2 % slower than asked at t = 0.
TEST(Calibration, ReachesTheControllerButNotThePlant) {
  const auto path = test::source_dir() / "scenarios/line.yaml";
  const ScenarioRun exact = run_scenario(load_scenario(path), {"kinematic"});
  const ScenarioRun skewed = run_scenario(
      load_scenario(path, {{"robot.calibration.wheel_radius_scale", "1.02"}}), {"kinematic"});
  const ControlCommand& a = exact.plants[0].log.rows[0].command;
  const ControlCommand& b = skewed.plants[0].log.rows[0].command;
  EXPECT_NEAR(b.wheels.right, a.wheels.right / 1.02, 1e-12);
  EXPECT_NEAR(b.wheels.left, a.wheels.left / 1.02, 1e-12);
  // The plant turns the wheels with the true r = 0.1 m: v and w are those of b's command
  // divided by 1.02, and the step moves R along the chord 2 (v/w) sin(w dt / 2).
  const double v = b.twist.linear / 1.02;
  const double w = b.twist.angular / 1.02;
  const double chord = std::abs(2.0 * v / w * std::sin(w * 0.05 / 2.0));
  const Pose2 start = skewed.plants[0].log.rows[0].pose;
  const Pose2 next = skewed.plants[0].log.rows[1].pose;
  EXPECT_NEAR((next.position() - start.position()).norm(), chord, 1e-12);
}

// On the ideal plant a controller that believes r is 2 % too large drives 1/1.02 of the
// speed it commands, so de_l/dt = k_l e_l + v (1 - 1/1.02): on the 0.3 m/s circle e_l settles
// towards v (1 - 1/1.02) / |k_l| = 5.9 cm. At t = 40 s: e_l0 e^(-4) + 5.9 cm (1 - e^(-4)).
// The commanded v is not exactly 0.3 m/s (it carries -k_l e_l), hence 10 %.
TEST(Calibration, MiscalibratedRadiusLeavesTheLinearErrorItsClosedFormOffset) {
  const Scenario s = load_scenario(test::source_dir() / "scenarios/circle.yaml",
                                   {{"robot.calibration.wheel_radius_scale", "1.02"}});
  const ScenarioRun run = run_scenario(s, {"kinematic"});
  const double e_l0 = run.plants[0].log.rows.front().command.errors.e_l;
  const double offset = 0.3 * (1.0 - 1.0 / 1.02) / 0.1;
  const double expected = e_l0 * std::exp(-4.0) + offset * (1.0 - std::exp(-4.0));
  EXPECT_NEAR(run.plants[0].metrics.final_e_l, expected, 0.1 * expected);
}

// With sensors.latency = 1, the controller's errors at row k are those of the true pose of
// row k - 1 against the reference of row k.
TEST(Sensors, LatencyReachesTheControllerThroughTheScenario) {
  const Scenario s =
      load_scenario(test::source_dir() / "scenarios/mixed.yaml", {{"sensors.latency", "1"}});
  const ScenarioRun run = run_scenario(s, {"kinematic"});
  const std::vector<LogRow>& rows = run.plants[0].log.rows;
  const double rho = s.controller.get<CarrotIolParams>().rho;
  for (std::size_t k = 1; k < rows.size(); k += 7) {
    const CarrotErrors late = carrot_errors(rows[k - 1].pose, rows[k].reference.position, rho);
    EXPECT_EQ(rows[k].command.errors.e_theta, late.e_theta) << "row " << k;
    EXPECT_EQ(rows[k].command.errors.e_l, late.e_l) << "row " << k;
  }
}

// physics.feedback: odometry now holds on the kinematic plant too. With the true geometry its
// exact arcs retrace the plant's (to rounding); believing r 2 % too large, the robot tracks
// in its own map and strays from the true path, where the same belief fed the true pose does
// not.
TEST(Sensors, OdometryFeedbackOnTheKinematicPlant) {
  const auto path = test::source_dir() / "scenarios/circle.yaml";
  const ScenarioRun truth = run_scenario(load_scenario(path), {"kinematic"});
  const ScenarioRun odometry =
      run_scenario(load_scenario(path, {{"physics.feedback", "odometry"}}), {"kinematic"});
  ASSERT_EQ(truth.plants[0].log.rows.size(), odometry.plants[0].log.rows.size());
  for (std::size_t k = 0; k < truth.plants[0].log.rows.size(); ++k) {
    const Pose2& a = truth.plants[0].log.rows[k].pose;
    const Pose2& b = odometry.plants[0].log.rows[k].pose;
    EXPECT_NEAR(a.x, b.x, 1e-9);
    EXPECT_NEAR(a.y, b.y, 1e-9);
  }
  const std::vector<Override> skewed{{"robot.calibration.wheel_radius_scale", "1.02"}};
  std::vector<Override> skewed_odometry = skewed;
  skewed_odometry.push_back({"physics.feedback", "odometry"});
  const ScenarioRun fed_truth = run_scenario(load_scenario(path, skewed), {"kinematic"});
  const ScenarioRun fed_odometry =
      run_scenario(load_scenario(path, skewed_odometry), {"kinematic"});
  EXPECT_LT(std::abs(fed_odometry.plants[0].metrics.final_e_l), 0.02);
  EXPECT_GT(fed_odometry.plants[0].metrics.rms_cross_track_settled,
            3.0 * fed_truth.plants[0].metrics.rms_cross_track_settled);
}

// The same seed gives the same run, another seed another one; quantised and noisy encoders
// still track the mixed path within centimetres.
TEST(Sensors, EncoderNoiseIsReproducibleAndTracks) {
  const auto path = test::source_dir() / "scenarios/mixed.yaml";
  const auto run_with = [&](const char* seed) {
    return run_scenario(load_scenario(path, {{"sensors.encoder_noise", "0.003"},
                                             {"sensors.encoder_resolution", "1024"},
                                             {"sensors.seed", seed}}),
                        {"kinematic"});
  };
  const ScenarioRun a = run_with("5"), b = run_with("5"), c = run_with("6");
  ASSERT_EQ(a.plants[0].log.rows.size(), c.plants[0].log.rows.size());
  bool differs = false;
  for (std::size_t k = 0; k < a.plants[0].log.rows.size(); ++k) {
    EXPECT_EQ(a.plants[0].log.rows[k].pose.x, b.plants[0].log.rows[k].pose.x);
    EXPECT_EQ(a.plants[0].log.rows[k].pose.y, b.plants[0].log.rows[k].pose.y);
    differs |= a.plants[0].log.rows[k].pose.x != c.plants[0].log.rows[k].pose.x;
  }
  EXPECT_TRUE(differs);
  EXPECT_FALSE(a.failed());
  EXPECT_LT(a.plants[0].metrics.rms_cross_track_settled, 0.05);
}

// summary.json parsed as JSON: its metrics equal the run's, its parameters the scenario's
// (after --set), and it names the versions and the overrides. On the kinematic plant alone in
// a build without Bullet, and with the Bullet plant beside it where it is built.
TEST(SummaryJson, HoldsTheRunsMetricsAndTheResolvedParameters) {
  const Scenario s =
      load_scenario(test::source_dir() / "scenarios/line.yaml", {{"controller.k_theta", "-3.5"}});
  std::vector<std::string> plants{"kinematic"};
  if (WMR_WITH_BULLET) plants.emplace_back("bullet");
  const ScenarioRun run = run_scenario(s, plants);
  const auto json = nlohmann::json::parse(summary_json(s, run));
  EXPECT_EQ(json["status"], "ok");
  EXPECT_EQ(json["steps"], 800);
  EXPECT_FALSE(json["git_commit"].get<std::string>().empty());
  EXPECT_EQ(json["overrides"][0]["key"], "controller.k_theta");
  EXPECT_EQ(json["overrides"][0]["value"], "-3.5");
  EXPECT_EQ(json["parameters"]["controller"]["k_theta"], -3.5);
  EXPECT_EQ(json["parameters"]["controller"]["type"], "carrot_iol");
  EXPECT_EQ(json["parameters"]["trajectory"]["type"], "line");
  EXPECT_EQ(json["parameters"]["physics"]["dt"], 1.0 / 240.0);  // the default, unchanged
  EXPECT_TRUE(json["parameters"]["physics"]["wheel_effort"].is_null());
  EXPECT_EQ(json["controller"]["gains"], "K = diag(-0.1, -3.5)");
  EXPECT_FALSE(json["plants"]["kinematic"].contains("engine"));
  ASSERT_EQ(json["plants"].size(), run.plants.size());
  for (std::size_t i = 0; i < run.plants.size(); ++i) {
    const nlohmann::json& plant = json["plants"][run.plants[i].log.plant];
    EXPECT_EQ(plant["rows"], run.plants[i].log.rows.size());
    for (const MetricField& f : run.plants[i].metrics.fields()) {
      if (std::isfinite(f.value)) {
        EXPECT_EQ(plant[f.name].get<double>(), f.value) << f.name;
      } else {
        EXPECT_TRUE(plant[f.name].is_null()) << f.name;
      }
    }
  }
  if (WMR_WITH_BULLET) {
    EXPECT_EQ(json["plants"]["bullet"]["engine"].get<std::string>().rfind("Bullet 3.", 0), 0u);
    EXPECT_EQ(json["comparison"]["between"], "kinematic and bullet");
  } else {
    EXPECT_FALSE(json.contains("comparison"));
  }
}

void expect_same_gap(const PlantGap& got, const PlantGap& want) {
  EXPECT_EQ(got.t, want.t);
  EXPECT_EQ(got.position, want.position);
  EXPECT_EQ(got.heading, want.heading);
  EXPECT_EQ(got.transient, want.transient);
}

// The comparison.csv of a gap, written out here by its contract, independently of run_files.
std::string expected_gap_csv(const PlantGap& gap) {
  std::string csv = "t,position_gap,heading_gap\n";
  for (std::size_t i = 0; i < gap.t.size(); ++i) {
    csv += format_number(gap.t[i]) + "," + format_number(gap.position[i]) + "," +
           format_number(gap.heading[i]) + "\n";
  }
  return csv;
}

// Three plants: three pairs in the plants' order, each the compare_runs of its two plants;
// one comparison_<a>_<b>.csv per pair, comparison.csv the first pair's, summary.json's
// `comparison` the first pair's and `comparisons` all of them, and the engines' verdict.
TEST(ThreePlants, GiveEveryPairItsGapFileAndSummary) {
  WMR_NEEDS_BULLET();
  WMR_NEEDS_MUJOCO();
  const Scenario s =
      load_scenario(test::source_dir() / "scenarios/line.yaml", {{"duration", "12"}});
  const ScenarioRun run = run_scenario(s, {"kinematic", "bullet", "mujoco"});
  ASSERT_EQ(run.pairs.size(), 3u);
  const std::vector<std::string> names{"kinematic_bullet", "kinematic_mujoco", "bullet_mujoco"};
  const double transient = run.plants[0].metrics.transient;
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(run.pair_name(run.pairs[k], '_'), names[k]);
    const PlantPair& p = run.pairs[k];
    expect_same_gap(p.gap, compare_runs(run.plants[p.a], run.plants[p.b], transient));
  }
  EXPECT_TRUE(run.plants[1].physics && run.plants[2].physics && !run.plants[0].physics);
  test::TempDir tmp;
  write_run_files(tmp.path(), s, run);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(test::read_file(tmp / ("comparison_" + names[k] + ".csv")),
              expected_gap_csv(run.pairs[k].gap))
        << names[k];
  }
  EXPECT_EQ(test::read_file(tmp / "comparison.csv"), expected_gap_csv(run.pairs[0].gap));
  const auto json = nlohmann::json::parse(test::read_file(tmp / "summary.json"));
  EXPECT_EQ(json["comparison"]["between"], "kinematic and bullet");
  ASSERT_EQ(json["comparisons"].size(), 3u);
  EXPECT_EQ(json["comparisons"][2]["a"], "bullet");
  EXPECT_EQ(json["comparisons"][2]["b"], "mujoco");
  EXPECT_EQ(json["comparisons"][1]["file"], "comparison_kinematic_mujoco.csv");
  for (const MetricField& f : run.pairs[1].gap.fields()) {
    EXPECT_EQ(json["comparisons"][1][f.name].get<double>(), f.value) << f.name;
  }
  const nlohmann::json& verdict = json["engine_agreement"]["metrics"]["rms_position_gap_settled"];
  const std::string v = verdict["verdict"].get<std::string>();
  EXPECT_TRUE(v == "physics" || v == "engine effect") << v;
  EXPECT_EQ(verdict["engines_gap"].get<double>(), run.pairs[2].gap.fields()[4].value);
}

// Two plants: the files as before the pairs existed: comparison.csv and the `comparison`
// block, byte for byte by their contract, and no comparison_<a>_<b>.csv nor verdict.
TEST(TwoPlants, KeepTheirComparisonFiles) {
  WMR_NEEDS_BULLET();
  const Scenario s = load_scenario(test::source_dir() / "scenarios/line.yaml", {{"duration", "2"}});
  const ScenarioRun run = run_scenario(s, {"kinematic", "bullet"});
  ASSERT_EQ(run.pairs.size(), 1u);
  test::TempDir tmp;
  write_run_files(tmp.path(), s, run);
  EXPECT_EQ(test::read_file(tmp / "comparison.csv"), expected_gap_csv(*run.gap()));
  EXPECT_FALSE(std::filesystem::exists(tmp / "comparison_kinematic_bullet.csv"));
  const auto json = nlohmann::json::parse(test::read_file(tmp / "summary.json"));
  nlohmann::json want = nlohmann::json::object();
  for (const MetricField& f : run.gap()->fields()) {
    want[f.name] = std::isfinite(f.value) ? nlohmann::json(f.value) : nlohmann::json(nullptr);
  }
  want["between"] = "kinematic and bullet";
  EXPECT_EQ(json["comparison"], want);
  EXPECT_EQ(json["comparisons"][0]["file"], "comparison.csv");
  EXPECT_FALSE(json.contains("engine_agreement"));
}

}  // namespace
}  // namespace wmr

namespace wmr {
namespace {

// Unstable gains without a wheel limit once drove the ideal robot to 1e14 rad/s with status
// ok. The runaway limit of the model (3 x the rim speed its 30 rad/s joints allow: 9 m/s and
// 60 rad/s) now stops it as it stops the Bullet robot.
TEST(KinematicRun, UnstableGainsStopAtTheRunawayLimit) {
  const Scenario s = load_scenario(test::source_dir() / "scenarios/mixed.yaml",
                                   {{"controller.allow_unstable_gains", "true"},
                                    {"controller.k_theta", "5"},
                                    {"controller.k_l", "1"},
                                    {"controller.max_wheel_speed", "1e9"}});
  const ScenarioRun run = run_scenario(s, {"kinematic"});
  ASSERT_TRUE(run.failed());
  const PlantRun& p = run.plants[0];
  EXPECT_EQ(p.log.failure->rfind("the robot ran away: the chassis", 0), 0u) << *p.log.failure;
  // One step past the limit at most: |v| <= r (|w_r| + |w_l|) / 2 bounds the last command.
  const LogRow& last = p.log.rows.back();
  const double speed = std::abs(last.command.twist.linear);
  const double spin = std::abs(last.command.twist.angular);
  EXPECT_TRUE(speed > 9.0 || spin > 60.0) << speed << " " << spin;
  for (std::size_t i = 0; i + 1 < p.log.rows.size(); ++i) {
    const Twist& twist = p.log.rows[i].command.twist;
    EXPECT_LE(std::abs(twist.linear), 9.0) << i;
    EXPECT_LE(std::abs(twist.angular), 60.0) << i;
  }
}

TEST(DriveLimitsRun, EveryPlantCommandKeepsWithinTheRampsAndTheShareIsReported) {
  // 0.5 m/s^2 and 3 rad/s^2 at the 0.05 s period: the logged twist may change by at most
  // 0.025 m/s and 0.15 rad/s a step, whatever the controller asks at the start and the corners.
  // The linear axis gives max_acceleration alone: as in ROS, its braking (max_deceleration,
  // and max_deceleration_reverse) then defaults to max_acceleration too, not to unlimited.
  const Scenario s = load_scenario(test::source_dir() / "scenarios/mixed.yaml",
                                   {{"controller.limits.linear.max_acceleration", "0.5"},
                                    {"controller.limits.angular.max_acceleration", "3"},
                                    {"controller.limits.angular.max_deceleration", "3"}});
  const ScenarioRun run = run_scenario(s, {"kinematic"});
  ASSERT_FALSE(run.failed());
  const RunLog& log = run.plants[0].log;
  double previous_v = 0.0, previous_w = 0.0;
  for (const LogRow& row : log.rows) {
    EXPECT_LE(std::abs(row.command.twist.linear - previous_v), 0.5 * s.timing.dt + 1e-12);
    EXPECT_LE(std::abs(row.command.twist.angular - previous_w), 3.0 * s.timing.dt + 1e-12);
    previous_v = row.command.twist.linear;
    previous_w = row.command.twist.angular;
  }
  const double share = run.plants[0].metrics.drive_limited_fraction;
  EXPECT_GT(share, 0.0);
  EXPECT_LT(share, 1.0);
  const ScenarioRun free =
      run_scenario(load_scenario(test::source_dir() / "scenarios/mixed.yaml"), {"kinematic"});
  EXPECT_EQ(free.plants[0].metrics.drive_limited_fraction, 0.0);
}

// ROS writes the braking and reverse limits as negative numbers (max_deceleration: -1.0);
// wmr takes magnitudes, and a ROS value copied as it is must fail, not flip the limit.
TEST(DriveLimitsRun, ANegativeRosStyleLimitIsRejected) {
  for (const char* key :
       {"controller.limits.linear.max_deceleration",
        "controller.limits.angular.max_acceleration_reverse", "controller.limits.linear.min_jerk",
        "controller.limits.linear.min_velocity"}) {
    try {
      load_scenario(test::source_dir() / "scenarios/mixed.yaml", {{key, "-1"}});
      ADD_FAILURE() << key << " = -1 was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

TEST(MotorLagRun, OnlyTheKinematicPlantLagsAndTheLagCostsTracking) {
  const Scenario lagging = load_scenario(test::source_dir() / "scenarios/mixed.yaml",
                                         {{"robot.motor_time_constant", "0.1"}});
  const Scenario ideal = load_scenario(test::source_dir() / "scenarios/mixed.yaml");
  const RunMetrics with_lag = run_scenario(lagging, {"kinematic"}).plants[0].metrics;
  const RunMetrics without = run_scenario(ideal, {"kinematic"}).plants[0].metrics;
  // The lag delays every correction, so the corners cost more heading error.
  EXPECT_GT(with_lag.max_abs_e_theta_settled, without.max_abs_e_theta_settled);
  EXPECT_LT(with_lag.rms_cross_track_settled, 0.05);  // still tracked
}

// The two engines model the same robot independently (their own contacts, motors and
// integrators): where they agree, their shared gap to the ideal robot is physics. On the
// paper's Fig. 5 paths and the mixed one they stay within 5 mm RMS of each other after the
// transient (measured 2026-12-24: 1.2 mm on the mixed path, 0.3 mm or less on the smooth ones).
// On the four Fig. 5 paths at full grip, with one motor law, contacts that sink microns and
// steps that resolve the servo, they agree within 0.3 mm RMS over the whole run (measured
// 2026-12-24: line 0.086, circle 0.048, sinusoid 0.27, spiral 0.26 mm; 1.3-1.5 mm with
// MuJoCo's old soft contacts, 2.5 ms step and Bullet's rigid motor).
class EnginesAgree : public ::testing::TestWithParam<const char*> {};

TEST_P(EnginesAgree, BulletAndMujocoWithinFiveMillimetresAfterTheTransient) {
  WMR_NEEDS_BULLET();
  WMR_NEEDS_MUJOCO();
  const Scenario s =
      load_scenario(test::source_dir() / "scenarios" / (std::string(GetParam()) + ".yaml"));
  const ScenarioRun run = run_scenario(s, {"bullet", "mujoco"});
  ASSERT_FALSE(run.failed());
  const PlantGap* gap = run.gap_between("bullet", "mujoco");
  ASSERT_NE(gap, nullptr);
  double rms_settled = -1.0;
  double rms = -1.0;
  for (const MetricField& f : gap->fields()) {
    if (f.name == "rms_position_gap_settled") rms_settled = f.value;
    if (f.name == "rms_position_gap") rms = f.value;
  }
  EXPECT_GE(rms_settled, 0.0);
  EXPECT_LT(rms_settled, 0.005);
  if (std::string(GetParam()) != "mixed") {
    EXPECT_GE(rms, 0.0);
    EXPECT_LT(rms, 3e-4) << GetParam() << ", over the whole run";
  }
}

INSTANTIATE_TEST_SUITE_P(PaperPaths, EnginesAgree,
                         ::testing::Values("line", "circle", "sinusoid", "spiral", "mixed"));

}  // namespace
}  // namespace wmr
