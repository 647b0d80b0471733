#include "scenario/load.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/format.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

const std::string kValid =
    "duration: 10\n"
    "initial_pose: [0, 0, 0]\n"
    "trajectory: { type: line, start: [0, 0], velocity: [0.2, 0] }\n";

Scenario parse(const std::string& text, const std::vector<Override>& overrides = {}) {
  return parse_scenario(text, "x.yaml", test::source_dir(), overrides);
}

std::string scenario_error(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    parse(text, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A scenario that names none of them runs the paper's setting: its Section 3.3 gives r = 0.1 m,
// b = 0.3 m, dt = 0.05 s and rho = 0.05 m, and its Section 4 K = diag(-0.1, -2), with the
// exact derivative (our errata) and no wheel limit, which the paper does not have.
TEST(LoadScenario, AppliesThePapersSettingByDefault) {
  const Scenario s = parse(kValid);
  EXPECT_DOUBLE_EQ(s.timing.dt, 0.05);
  EXPECT_DOUBLE_EQ(s.controller.get<CarrotIolParams>().rho, 0.05);
  EXPECT_EQ(describe_gains(s.controller), "K = diag(-0.1, -2)");
  EXPECT_EQ(s.controller.get<CarrotIolParams>().derivative_form, DerivativeForm::kExact);
  EXPECT_FALSE(s.controller.max_wheel_speed);
  EXPECT_DOUBLE_EQ(s.robot.wheel_radius, 0.1);
  EXPECT_DOUBLE_EQ(s.robot.track_width, 0.3);
}

TEST(LoadScenario, ShippedScenariosAreValid) {
  for (const char* name : {"line", "circle", "sinusoid", "spiral", "mixed"}) {
    const Scenario s =
        load_scenario(test::source_dir() / "scenarios" / (std::string(name) + ".yaml"));
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(trajectory_type_name(s.trajectory), std::string(name));  // named after it
  }
}

TEST(LoadScenario, EveryShippedScenarioValidates) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::source_dir() / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_scenario(entry.path())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 7);
}

// The reproduction report's family of paths, written out as scenarios: each loads, and lies in
// the ranges the report states (start offsets of 0.2 m about mixed.yaml's, heading within
// 0.6 rad, corners of 60-120 degrees, speed 0.15-0.35 m/s), with mixed.yaml's segments.
TEST(LoadScenario, TheReportsFamilyOfPathsLoadsWithinItsStatedRanges) {
  const Scenario mixed = load_scenario(test::source_dir() / "scenarios/mixed.yaml");
  const auto& mixed_segments = std::get<MixedParams>(mixed.trajectory).segments;
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(test::source_dir() / "docs/figures/family")) {
    const Scenario s = load_scenario(entry.path());
    EXPECT_LE(std::abs(s.initial_pose.x - mixed.initial_pose.x), 0.2) << entry.path();
    EXPECT_LE(std::abs(s.initial_pose.y - mixed.initial_pose.y), 0.2) << entry.path();
    EXPECT_LE(std::abs(s.initial_pose.theta), 0.6) << entry.path();
    const MixedParams& path = std::get<MixedParams>(s.trajectory);
    EXPECT_GE(path.speed, 0.15);
    EXPECT_LE(path.speed, 0.35);
    ASSERT_EQ(path.segments.size(), mixed_segments.size()) << entry.path();
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
      EXPECT_EQ(path.segments[i].kind, mixed_segments[i].kind);
      if (path.segments[i].kind != MixedSegment::Kind::kCorner) continue;
      EXPECT_GE(std::abs(path.segments[i].angle), 1.0472 - 1e-9);
      EXPECT_LE(std::abs(path.segments[i].angle), 2.0944 + 1e-9);
    }
    ++count;
  }
  EXPECT_EQ(count, 20);
}

TEST(LoadScenario, OverridesReplaceAndAddScalarKeys) {
  const Scenario s = parse(kValid, {{"controller.k_theta", "-35"},
                                    {"controller.max_wheel_speed", "20"},
                                    {"initial_pose", "[1, 2, 0.5]"},
                                    {"controller.derivative_form", "paper"}});
  EXPECT_DOUBLE_EQ(s.controller.get<CarrotIolParams>().k_theta, -35.0);
  EXPECT_DOUBLE_EQ(*s.controller.max_wheel_speed, 20.0);
  EXPECT_DOUBLE_EQ(s.initial_pose.y, 2.0);
  EXPECT_EQ(s.controller.get<CarrotIolParams>().derivative_form, DerivativeForm::kPaper);
}

TEST(LoadScenario, UnstableGainsNeedTheExplicitSwitch) {
  EXPECT_NE(scenario_error(kValid + "controller: { k_theta: 2 }\n").find("must be negative"),
            std::string::npos);
  const Scenario s = parse(kValid + "controller: { k_theta: 2, allow_unstable_gains: true }\n");
  EXPECT_DOUBLE_EQ(s.controller.get<CarrotIolParams>().k_theta, 2.0);
}

TEST(LoadScenario, SamplesFileResolvesFromTheScenarioFolder) {
  test::TempDir dir;
  test::write_text(dir / "path.csv", "t,x,y\n0,0,0\n1,0.1,0\n2,0.2,0.1\n");
  test::write_text(dir / "s.yaml",
                   "duration: 2\ninitial_pose: [0, 0, 0]\n"
                   "trajectory: { type: samples, file: path.csv }\n");
  const Scenario s = load_scenario(dir / "s.yaml");
  EXPECT_EQ(std::get<SamplesParams>(s.trajectory).t.size(), 3u);
}

// A track of points (header in a comment, metres, widths wmr does not use), driven at a speed
// and closed: sides of 5, 4 and 3 m at 2 m/s, so t = 0, 2.5, 4.5 and 6 s back at the start.
TEST(LoadScenario, AClosedTrackOfPointsIsTimedByItsLength) {
  test::TempDir dir;
  test::write_text(dir / "track.csv",
                   "# x_m,y_m,w_tr_right_m,w_tr_left_m\n0,0,2,2\n3,4,2,2\n3,0,2,2\n");
  test::write_text(dir / "s.yaml",
                   "duration: 8\ninitial_pose: [0, 0, 0]\n"
                   "trajectory: { type: samples, file: track.csv, speed: 2, closed: true }\n");
  const Scenario s = load_scenario(dir / "s.yaml");
  const SamplesParams& samples = std::get<SamplesParams>(s.trajectory);
  ASSERT_EQ(samples.t.size(), 4u);
  EXPECT_DOUBLE_EQ(samples.t[1], 2.5);
  EXPECT_DOUBLE_EQ(samples.t[2], 4.5);
  EXPECT_DOUBLE_EQ(samples.t[3], 6.0);
  EXPECT_EQ(samples.x[3], 0.0);
  // A file with times and a speed is refused, naming the file, its line and the scenario key.
  test::write_text(dir / "timed.csv", "t,x,y\n0,0,0\n1,1,0\n");
  test::write_text(dir / "t.yaml",
                   "duration: 1\ninitial_pose: [0, 0, 0]\n"
                   "trajectory: { type: samples, file: timed.csv, speed: 2 }\n");
  EXPECT_THROW(load_scenario(dir / "t.yaml"), InputError);
}

// Every class of bad input, with the exact message: file, line and column (1-based), key.
struct BadCase {
  const char* label;
  std::string text;
  std::string message;
  std::vector<Override> overrides = {};
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.label; }

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, IsRejectedWithItsLocationAndKey) {
  EXPECT_EQ(scenario_error(GetParam().text, GetParam().overrides), GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    AllClasses, BadScenario,
    ::testing::Values(
        BadCase{"null_blank", "duration:\n" + kValid.substr(13),
                "x.yaml:1:1: duration: is empty (null); give it a value (the key is required)"},
        BadCase{"null_tilde", "duration: ~\n" + kValid.substr(13),
                "x.yaml:1:1: duration: is empty (null); give it a value (the key is required)"},
        BadCase{"null_word", "duration: null\n" + kValid.substr(13),
                "x.yaml:1:1: duration: is empty (null); give it a value (the key is required)"},
        BadCase{"null_override",
                kValid,
                "x.yaml: --set duration: is empty (null); give it a value (the key is required)",
                {{"duration", "null", "--set"}}},
        BadCase{"null_trajectory_key",
                "duration: 10\ninitial_pose: [0, 0, 0]\n"
                "trajectory: { type: line, start: [0, 0], velocity: ~ }\n",
                "x.yaml:3:42: trajectory.velocity: is empty (null); give it a value, or leave the "
                "key out for its default"},
        BadCase{"null_pose", "duration: 10\ninitial_pose: null\ntrajectory: { type: line }\n",
                "x.yaml:2:1: initial_pose: is empty (null); give it a value (the key is required)"},
        BadCase{"null_section", kValid + "controller:\n",
                "x.yaml:4:1: controller: is empty (null); give it a value, or leave the key out "
                "for its default"},
        BadCase{"null_trajectory", "duration: 10\ninitial_pose: [0, 0, 0]\ntrajectory:\n",
                "x.yaml:3:1: trajectory: is empty (null); give it a value (the key is required)"},
        BadCase{"unknown_key_with_suggestion", kValid + "durations: 5\n",
                "x.yaml:4:1: durations: unknown key; did you mean \"duration\"?"},
        BadCase{"unknown_nested_key", kValid + "controller:\n  k_thetta: -2\n",
                "x.yaml:5:3: controller.k_thetta: unknown key; did you mean \"k_theta\"?"},
        BadCase{"unknown_key_far_from_any", kValid + "colour: red\n",
                "x.yaml:4:1: colour: unknown key"},
        BadCase{"missing_required", "initial_pose: [0, 0, 0]\ntrajectory: { type: line }\n",
                "x.yaml:1:1: duration: required key is missing"},
        BadCase{"missing_trajectory", "duration: 1\ninitial_pose: [0, 0, 0]\n",
                "x.yaml:1:1: trajectory: required key is missing"},
        BadCase{"wrong_type_string", kValid + "controller:\n  k_theta: abc\n",
                "x.yaml:5:12: controller.k_theta: expected a number, got \"abc\""},
        BadCase{"wrong_type_sequence", "duration: [1, 2]\n" + kValid.substr(13),
                "x.yaml:1:11: duration: expected a number, got a sequence"},
        BadCase{"wrong_length", "duration: 1\ninitial_pose: [0, 0]\ntrajectory: { type: line }\n",
                "x.yaml:2:15: initial_pose: expected a sequence of 3 numbers, got 2 items"},
        BadCase{"not_a_map", kValid + "controller: 5\n",
                "x.yaml:4:13: controller: expected a map of keys, got \"5\""},
        BadCase{
            "boolean", kValid + "controller: { allow_unstable_gains: yes }\n",
            "x.yaml:4:37: controller.allow_unstable_gains: expected true or false, got \"yes\""},
        BadCase{"nan", kValid + "controller: { k_l: .nan }\n",
                "x.yaml:4:20: controller.k_l: expected a finite number, got \".nan\""},
        BadCase{"infinity", kValid + "controller: { rho: -.inf }\n",
                "x.yaml:4:20: controller.rho: expected a finite number, got \"-.inf\""},
        BadCase{"nan_as_string", kValid + "controller: { k_l: \"nan\" }\n",
                "x.yaml:4:20: controller.k_l: expected a number, got the quoted string \"nan\""},
        BadCase{"huge_number", kValid + "controller: { dt: 1e400 }\n",
                "x.yaml:4:19: controller.dt: number out of range: \"1e400\""},
        BadCase{"zero_dt", kValid + "controller: { dt: 0 }\n",
                "x.yaml:4:19: controller.dt: must be positive, got 0"},
        BadCase{"negative_rho", kValid + "controller: { rho: -0.1 }\n",
                "x.yaml:4:20: controller.rho: must be positive, got -0.1"},
        BadCase{"negative_duration", "duration: -4\n" + kValid.substr(13),
                "x.yaml:1:11: duration: must be positive, got -4"},
        BadCase{"too_many_steps", "duration: 1e12\n" + kValid.substr(13),
                "x.yaml:1:11: duration: needs 20000000000000 controller steps; the limit is "
                "1000000 (duration over controller.dt)"},
        BadCase{"positive_gain", kValid + "controller: { k_l: 0 }\n",
                "x.yaml:4:20: controller.k_l: must be negative for the error dynamics de/dt = K e "
                "to converge (got 0); set controller.allow_unstable_gains: true to allow it"},
        BadCase{"bad_choice", kValid + "controller: { derivative_form: papr }\n",
                "x.yaml:4:32: controller.derivative_form: expected one of exact, paper; got "
                "\"papr\""},
        BadCase{"bad_trajectory_type",
                "duration: 1\ninitial_pose: [0, 0, 0]\ntrajectory: { type: square }\n",
                "x.yaml:3:21: trajectory.type: expected one of line, circle, sinusoid, spiral, "
                "mixed, samples; got \"square\""},
        BadCase{"duplicate_key", kValid + "duration: 3\n", "x.yaml:4:1: duration: duplicate key"},
        BadCase{"syntax_error", "duration: [1, 2\n",
                "x.yaml:2:1: YAML syntax error: end of sequence flow not found"},
        BadCase{"empty", "", "x.yaml: the scenario is empty"},
        BadCase{"segment_field_missing",
                "duration: 1\ninitial_pose: [0, 0, 0]\ntrajectory:\n  type: mixed\n  speed: 1\n"
                "  segments:\n    - { type: straight, duration: 1 }\n    - { type: arc, duration: "
                "2 }\n",
                "x.yaml:8:7: trajectory.segments[1].turn_rate: required key is missing"},
        BadCase{"overflowing_spiral",
                "duration: 40\ninitial_pose: [0, 0, 0]\n"
                "trajectory: { type: spiral, scale: 1, growth: 30, angular_speed: 1 }\n",
                // The velocity a e^(g t) sqrt(g^2 + w^2) overflows once 30 t > ln(1.8e308 / 30),
                // at t > 23.547 s: the first row after that is t = 23.55 s.
                "x.yaml:3:13: trajectory: the reference is not finite at t = 23.55 s; shorten the "
                "duration or change the parameters"},
        BadCase{"bad_name", "name: ../up\n" + kValid,
                "x.yaml:1:7: name: must be 1-100 letters, digits, '_', '-' or '.', not starting "
                "with '.'"},
        BadCase{
            "missing_samples_file",
            "duration: 1\ninitial_pose: [0, 0, 0]\ntrajectory: { type: samples, file: nope.csv }\n",
            "x.yaml:3:36: trajectory.file: " + (test::source_dir() / "nope.csv").string() +
                ": no such file"},
        BadCase{"override_bad_value",
                kValid,
                "x.yaml: --set controller.k_theta: expected a number, "
                "got \"abc\"",
                {{"controller.k_theta", "abc"}}},
        BadCase{"override_unknown_key",
                kValid,
                "x.yaml: --set controller.k_tehta: unknown key; did you mean \"k_theta\"?",
                {{"controller.k_tehta", "-3"}}},
        BadCase{"override_replaces_a_map",
                kValid,
                "x.yaml: --set trajectory: cannot replace a whole map; set one of its keys",
                {{"trajectory", "5"}}},
        BadCase{"radius_disagrees_with_model", kValid + "robot: { wheel_radius: 0.12 }\n",
                "x.yaml:4:24: robot.wheel_radius: 0.12 disagrees with the model's 0.1 (" +
                    (test::source_dir() / "models/diff_drive.urdf").string() +
                    "); for a deliberately miscalibrated controller set robot.calibration "
                    "instead"},
        BadCase{"missing_model", kValid + "robot: { model: nope.urdf }\n",
                "x.yaml:4:17: robot.model: " + (test::source_dir() / "nope.urdf").string() +
                    ": no such file"},
        BadCase{"zero_calibration", kValid + "robot: { calibration: { wheel_radius_scale: 0 } }\n",
                "x.yaml:4:45: robot.calibration.wheel_radius_scale: must be positive, got 0"},
        BadCase{"physics_dt_not_dividing", kValid + "physics: { dt: 0.003 }\n",
                "x.yaml:4:10: physics: physics.dt (0.003 s) must divide controller.dt (0.05 s) a "
                "whole number of times"},
        BadCase{
            "bad_feedback", kValid + "physics: { feedback: gps }\n",
            "x.yaml:4:22: physics.feedback: expected one of ground_truth, odometry; got \"gps\""},
        BadCase{"latency_too_long", kValid + "sensors: { latency: 11 }\n",
                "x.yaml:4:21: sensors.latency: must be a whole number from 0 to 10"},
        BadCase{"negative_encoder_noise", kValid + "sensors: { encoder_noise: -1 }\n",
                "x.yaml:4:27: sensors.encoder_noise: must not be negative, got -1"},
        BadCase{
            "fractional_encoder_resolution", kValid + "sensors: { encoder_resolution: 1.5 }\n",
            "x.yaml:4:32: sensors.encoder_resolution: must be a whole number from 0 to 1048576"},
        BadCase{"fractional_iterations", kValid + "physics: { solver_iterations: 2.5 }\n",
                "x.yaml:4:31: physics.solver_iterations: must be a whole number from 1 to 10000"},
        BadCase{"negative_friction", kValid + "physics: { friction: -1 }\n",
                "x.yaml:4:22: physics.friction: must not be negative, got -1"},
        BadCase{"override_through_a_scalar",
                kValid,
                "x.yaml: --set duration.x: duration is not a map",
                {{"duration.x", "5"}}}),
    [](const ::testing::TestParamInfo<BadCase>& param_info) {
      return std::string(param_info.param.label);
    });

TEST(LoadScenario, RobotGeometryComesFromTheModel) {
  const Scenario s = parse(kValid +
                           "robot: { model: models/diff_drive.urdf, wheel_radius: 0.1,"
                           " calibration: { wheel_radius_scale: 1.02 } }\n");
  EXPECT_DOUBLE_EQ(s.robot.wheel_radius, 0.1);
  EXPECT_DOUBLE_EQ(s.robot.track_width, 0.3);
  EXPECT_DOUBLE_EQ(s.controller_geometry.wheel_radius, 0.102);
  EXPECT_DOUBLE_EQ(s.controller_geometry.track_width, 0.3);
  EXPECT_EQ(s.model->links.size(), 5u);
}

// A key declared optional (no default value, only "unset") takes null as unset.
TEST(LoadScenario, AnOptionalKeyTakesNullAsUnset) {
  for (const char* null : {"~", "null"}) {
    const Scenario s = parse(kValid + "controller: { max_wheel_speed: 30 }\n",
                             {{"controller.max_wheel_speed", null}});
    EXPECT_FALSE(s.controller.max_wheel_speed) << null;
  }
  EXPECT_FALSE(parse(kValid + "robot:\n  motor_time_constant:\n").robot_params.motor_time_constant);
}

TEST(ParseOverride, NeedsKeyAndEquals) {
  EXPECT_EQ(parse_override("controller.k_l=-0.2").key, "controller.k_l");
  EXPECT_EQ(parse_override("controller.k_l=-0.2").value, "-0.2");
  EXPECT_THROW(parse_override("controller.k_l"), InputError);
  EXPECT_THROW(parse_override("=3"), InputError);
}

TEST(LoadScenario, ReadsEveryControllersSection) {
  const Scenario s = load_scenario(test::source_dir() / "scenarios/line.yaml",
                                   {{"controller.type", "pure_pursuit"},
                                    {"controller.pure_pursuit.lookahead", "0.45"},
                                    {"controller.carrot_classic.speed", "reference"},
                                    {"controller.point_offset_iol.b_offset", "0.2"},
                                    {"controller.kanayama.k_theta", "3"}});
  EXPECT_EQ(s.controller.type, "pure_pursuit");
  EXPECT_DOUBLE_EQ(s.controller.get<PurePursuitParams>().lookahead, 0.45);
  EXPECT_DOUBLE_EQ(s.controller.get<PurePursuitParams>().k_speed, PurePursuitParams{}.k_speed);
  EXPECT_EQ(s.controller.get<CarrotClassicParams>().speed, CarrotSpeed::kReference);
  EXPECT_DOUBLE_EQ(s.controller.get<PointOffsetIolParams>().b_offset, 0.2);
  EXPECT_DOUBLE_EQ(s.controller.get<KanayamaParams>().k_theta, 3.0);
  // Unset, the type is the paper's controller.
  EXPECT_EQ(load_scenario(test::source_dir() / "scenarios/line.yaml").controller.type,
            "carrot_iol");
}

TEST(LoadScenario, RejectsAnUnknownKeyInAControllersSection) {
  try {
    load_scenario(test::source_dir() / "scenarios/line.yaml",
                  {{"controller.pure_pursuit.look_ahead", "0.3"}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.pure_pursuit.look_ahead: unknown key; did "
                                         "you mean \"lookahead\"?"),
              std::string::npos)
        << e.what();
  }
}

// The shipped robot's wheel servo drives J = 0.0025 + 5.05 x 0.1^2 / 2 = 0.02775 kg m^2 while
// its wheel grips: at 15 N m s/rad its time constant is 1.85 ms, and MuJoCo's default step is
// at most 2/3 of that, 1.233 ms.
constexpr double kMujocoGrippingStep = 2.0 / 3.0 * 0.02775 / 15.0;  // [s]

TEST(LoadScenario, DefaultEngineStepsFitTheControllerPeriod) {
  // 1/240 s divides 0.05 s (12 steps) and stays exactly the default; 0.01 s holds 2.4 of
  // them, so the default becomes the largest step below it that divides: 0.01 / 3 s. MuJoCo's
  // 1.233 ms fits 40.5 times into 0.05 s, 8.1 into 0.01 s and 5.7 into 0.007 s.
  EXPECT_EQ(parse(kValid).physics.dt, 1.0 / 240.0);
  EXPECT_DOUBLE_EQ(std::get<MujocoParams>(parse(kValid).plants).timestep, 0.05 / 41.0);
  const Scenario fast = parse(kValid, {{"controller.dt", "0.01"}});
  EXPECT_DOUBLE_EQ(fast.physics.dt, 0.01 / 3.0);
  EXPECT_DOUBLE_EQ(std::get<MujocoParams>(fast.plants).timestep, 0.01 / 9.0);
  const Scenario odd = parse(kValid, {{"controller.dt", "0.007"}});
  EXPECT_DOUBLE_EQ(std::get<MujocoParams>(odd.plants).timestep, 0.007 / 6.0);
  EXPECT_DOUBLE_EQ(odd.physics.dt, 0.007 / 2.0);
  // A servo of twice the gain halves its time constant and the step.
  EXPECT_DOUBLE_EQ(
      std::get<MujocoParams>(parse(kValid, {{"physics.motor.servo_gain", "30"}}).plants).timestep,
      0.05 / std::ceil(0.05 / (kMujocoGrippingStep / 2.0)));
}

// A DC motor's line needs both its ends: one alone would be silently no line at all.
TEST(LoadScenario, AHalfGivenDcMotorIsRefusedWithTheMissingKey) {
  EXPECT_EQ(scenario_error(kValid, {{"physics.motor.stall_torque", "0.5"}}),
            "x.yaml: physics: physics.motor.stall_torque needs physics.motor.no_load_speed: the "
            "DC motor's torque-speed line takes both");
  EXPECT_EQ(scenario_error(kValid, {{"physics.motor.no_load_speed", "8"}}),
            "x.yaml: physics: physics.motor.no_load_speed needs physics.motor.stall_torque: the "
            "DC motor's torque-speed line takes both");
  const Scenario both =
      parse(kValid, {{"physics.motor.stall_torque", "0.5"}, {"physics.motor.no_load_speed", "8"}});
  EXPECT_TRUE(both.physics.motor.dc_motor());
  // Each rotor key is finite, but the inertia they make at the wheel overflows.
  EXPECT_EQ(scenario_error(kValid, {{"physics.motor.rotor_inertia", "1"},
                                    {"physics.motor.gear_ratio", "1e200"}}),
            "x.yaml: physics: physics.motor.rotor_inertia x gear_ratio^2, the rotor's inertia at "
            "the wheel, is not a finite number");
  // The servo gain that follows the robot is written into the scenario: 15 on the shipped one.
  EXPECT_EQ(both.physics.motor.servo_gain, 15.0);
}

TEST(LoadScenario, AnEngineStepTheScenarioGivesIsCheckedNotChanged) {
  EXPECT_EQ(scenario_error(kValid, {{"controller.dt", "0.01"}, {"physics.dt", "0.004"}}),
            "x.yaml: physics: physics.dt (0.004 s) must divide controller.dt (0.01 s) a "
            "whole number of times");
  EXPECT_EQ(parse(kValid, {{"controller.dt", "0.01"}, {"physics.dt", "0.002"}}).physics.dt, 0.002);
}

// Below 1.7 times the grip limit (1 N m / (17.9 N x 0.1 m) = 0.56 on the shipped robot) a
// wheel may slide, and MuJoCo's default step becomes 3/4 of 2 I / servo_gain for the wheel's
// own inertia I = 0.0025 kg m^2: 0.25 ms at servo_gain 15, half that at twice the gain, fitted
// to the controller period as before. A step the scenario gives stays; at the default
// friction, and just above the margin, the default is the gripping wheel's.
TEST(LoadScenario, MujocosDefaultStepIsCutWhereTheWheelsMaySlide) {
  const double grip =
      1.0 / (0.5 * (5.05 - (3.9 * 0.10 + 0.05 * 0.295 + 0.1 * 0.31) / 0.31) * 9.81 * 0.1);
  const double limit = 0.75 * 2.0 * 0.0025;  // over servo_gain [s]
  const double gripping = 0.05 / std::ceil(0.05 / kMujocoGrippingStep);
  const auto at = [](double friction, std::vector<Override> more = {}) {
    more.push_back({"physics.friction", format_number(friction)});
    return std::get<MujocoParams>(parse(kValid, more).plants).timestep;
  };
  EXPECT_EQ(at(1.7 * grip * 1.001), gripping);
  EXPECT_DOUBLE_EQ(at(1.7 * grip * 0.999), limit / 15.0);
  EXPECT_DOUBLE_EQ(at(0.1), limit / 15.0);
  EXPECT_DOUBLE_EQ(at(0.0), limit / 15.0);  // no grip at all: every wheel slides
  EXPECT_DOUBLE_EQ(at(0.1, {{"physics.motor.servo_gain", "30"}}), limit / 30.0);
  EXPECT_DOUBLE_EQ(at(0.1, {{"controller.dt", "0.007"}}), 0.007 / 28.0);
  EXPECT_EQ(at(0.1, {{"mujoco.timestep", "0.001"}}), 0.001);
  // Twice the motor torque doubles the grip limit: friction 1 may then slide.
  EXPECT_DOUBLE_EQ(at(1.0, {{"physics.wheel_effort", "2"}}), limit / 15.0);
}

// The TurtleBot3 Burger's 28 g wheels would need Euler steps of about 2 us (its servo's
// stability limit 2 I / servo_gain for a sliding wheel), far under 0.1 ms: its scenario gets the
// implicit integrator at 1 ms. A step the scenario sets keeps the integrator the robot needs,
// so that a smaller step (as --check-steps tries) does not bring Euler back; an integrator the
// scenario sets stays. The shipped robot keeps Euler.
TEST(LoadScenario, MujocosIntegratorFollowsTheRobotWhateverTheStep) {
  const auto burger = [](std::vector<Override> more) {
    return std::get<MujocoParams>(
        load_scenario(test::source_dir() / "scenarios/turtlebot3_circle.yaml", more).plants);
  };
  EXPECT_EQ(burger({}).integrator, MujocoIntegrator::kImplicit);
  EXPECT_EQ(burger({}).timestep, kImplicitSlidingStep);
  EXPECT_EQ(burger({{"mujoco.timestep", "0.0005"}}).integrator, MujocoIntegrator::kImplicit);
  EXPECT_EQ(burger({{"mujoco.integrator", "euler"}}).integrator, MujocoIntegrator::kEuler);
  EXPECT_EQ(std::get<MujocoParams>(parse(kValid, {{"mujoco.timestep", "0.001"}}).plants).integrator,
            MujocoIntegrator::kEuler);
}

}  // namespace
}  // namespace wmr
