// The MuJoCo plant: the same robot as the Bullet plant, measured against the kinematic plant.
#include "plant/mujoco/mujoco_plant.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/cli.hpp"
#include "apps/wmr_process.hpp"
#include "core/angles.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "experiment/run.hpp"
#include "model/robot_description.hpp"
#include "output/run_files.hpp"
#include "plant/mujoco/mjcf.hpp"
#include "plant/open_loop.hpp"
#include "plant/spin_slide_oracle.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

using test::kShippedGeometry;

std::string shipped_urdf() {
  return test::read_file(test::source_dir() / "models/diff_drive.urdf");
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
    text.replace(at, from.size(), to);
    at += to.size();
  }
  return text;
}

using test::Circle;
using test::drive;
using test::fit_circle;

TEST(MujocoPlant, StartsAtRestOnTheGroundWherePlaced) {
  WMR_NEEDS_MUJOCO();
  MujocoPlant plant(test::shipped_robot(), PhysicsParams{}, MujocoParams{}, kShippedGeometry);
  plant.reset({1.0, -2.0, 0.7});
  const Pose2 p = plant.pose();
  EXPECT_NEAR(p.x, 1.0, 1e-3);
  EXPECT_NEAR(p.y, -2.0, 1e-3);
  EXPECT_NEAR(p.theta, 0.7, 1e-3);
  std::vector<double> extras(plant.extra_channel_names().size());
  plant.extra_channels(extras);
  // z of R: the soft contacts sink (1 - d) / d g (d tc)^2 at impedance d = 0.99 and time
  // constant tc = 5 ms, 2.4 um, under the 0.01 mm of the step's default rule (measured 2.2 um;
  // MuJoCo's own defaults sank 98 um).
  const double sink = 0.1 - extras[0];
  EXPECT_NEAR(sink, 0.01 / 0.99 * 9.81 * std::pow(0.99 * 0.005, 2), 0.5e-6);
  EXPECT_LT(sink, 1e-5);
  EXPECT_NEAR(extras[1], 0.0, 1e-3);  // roll
  EXPECT_NEAR(extras[2], 0.0, 1e-3);  // pitch
  EXPECT_NEAR(extras[3], 0.0, 1e-3);  // omega_r_measured
  EXPECT_FALSE(plant.fault());
}

// Wheel speeds (5, 4) rad/s give the kinematic radius (b / 2) (5 + 4) / (5 - 4) = 1.35 m.
// The velocity motors are off their targets by torque / servo_gain: in the steady turn the
// inner wheel drives (+0.022 N m) and the outer one brakes (-0.018 N m) against the rest of
// the robot, which tightens the turn. At servo_gain = 15 the speed difference grows by 0.27 %
// and the radius shrinks by as much (docs/physics-mujoco.md). The tolerance, 0.4 %, is that
// lag with room for a change of MuJoCo's solver, and below the 1 % that a cylinder-edge
// contact costs.
TEST(MujocoPlant, ConstantWheelSpeedsTraceTheKinematicCircle) {
  WMR_NEEDS_MUJOCO();
  MujocoPlant plant(test::shipped_robot(), PhysicsParams{}, MujocoParams{}, kShippedGeometry);
  plant.reset({0.0, 0.0, 0.0});
  drive(plant, {5.0, 4.0}, 1.0);  // the start-up transient is left out of the fit
  const Circle c = fit_circle(drive(plant, {5.0, 4.0}, 20.0));
  const double error = c.radius / 1.35 - 1.0;
  EXPECT_LT(std::abs(error), 0.004) << "radius " << c.radius;
  EXPECT_LT(error, 0.0);  // the lag always shrinks the radius
  EXPECT_LT(c.residual_rms, 1e-3);
  EXPECT_FALSE(plant.fault());
}

// 10 m straight at 0.5 m/s from headings with and without the world axes' symmetry: with the
// elliptic friction cone the contact has no preferred axes, so the robot keeps its line.
// Measured: 0.00 mm at each heading; the pyramidal cone gives 2.4 mm at 0.3 rad.
TEST(MujocoPlant, DrivesTenMetresStraightWithoutDrift) {
  WMR_NEEDS_MUJOCO();
  MujocoPlant plant(test::shipped_robot(), PhysicsParams{}, MujocoParams{}, kShippedGeometry);
  for (const double heading : {0.0, 0.3, 0.785, 1.2}) {
    plant.reset({0.0, 0.0, heading});
    const Pose2 end = drive(plant, {5.0, 5.0}, 20.0).back();
    const double along = end.x * std::cos(heading) + end.y * std::sin(heading);
    const double across = -end.x * std::sin(heading) + end.y * std::cos(heading);
    EXPECT_NEAR(along, 10.0, 0.05) << "heading " << heading;
    EXPECT_LT(std::abs(across), 1e-4) << "heading " << heading;
    EXPECT_NEAR(end.theta, heading, 1e-4);
  }
}

// Coulomb's steady spin-slide (test::coulomb_spin_slide, from the balances alone) against
// MuJoCo's, at the step its rule picks for sliding wheels. MuJoCo's soft friction is not quite
// Coulomb's: measured 2026-12-24, its yaw rate is within 0.5 % at friction 0.1 but 5.1 % high
// at (-4, 12), and up to 3.9 % high at 0.3; R's circle within 4 %, but 25 % (0.1) and 10 %
// (0.3) large at (-4, 12), where it is 2 to 3 cm. It is held to 6 % and 30 %, to catch it
// getting worse; the Bullet plant is within 0.4 % and 0.5 % (BulletContacts).
TEST(MujocoPlant, ASteadySpinSlideIsNearlyCoulombs) {
  WMR_NEEDS_MUJOCO();
  constexpr double kSample = 0.05;  // [s], test::drive's period, which the step must divide
  for (const double friction : {0.1, 0.3}) {
    PhysicsParams physics;
    physics.friction = friction;
    MujocoParams mujoco;
    const double step = mujoco.default_step(&test::shipped_robot(), physics);
    mujoco.timestep = kSample / std::ceil(kSample / step - 1e-9);
    MujocoPlant plant(test::shipped_robot(), physics, mujoco, kShippedGeometry);
    test::expect_steady_spin_slides(plant, friction, 0.06, 0.3);
  }
}

// The fault checks are the Bullet plant's: after every step from t = 0, the first one kept
// with the time it was first seen.
TEST(MujocoPlant, ReportsTheFirstFaultWithItsTime) {
  WMR_NEEDS_MUJOCO();
  PhysicsParams fast_is_runaway;
  fast_is_runaway.max_speed = 0.2;  // [m/s]; the wheels below drive at 0.5 m/s
  MujocoPlant plant(test::shipped_robot(), fast_is_runaway, MujocoParams{}, kShippedGeometry);
  plant.reset({});
  EXPECT_FALSE(plant.fault());
  drive(plant, {5.0, 5.0}, 1.0);
  ASSERT_TRUE(plant.fault());
  EXPECT_EQ(plant.fault()->rfind("the robot ran away: the chassis moves at", 0), 0u)
      << *plant.fault();
  EXPECT_NE(plant.fault()->find("first seen at t = 0."), std::string::npos) << *plant.fault();

  PhysicsParams level_only;
  level_only.max_tilt = 1e-5;  // [rad]: the pitch of starting at full torque is more
  MujocoPlant tilting(test::shipped_robot(), level_only, MujocoParams{}, kShippedGeometry);
  tilting.reset({});
  drive(tilting, {-20.0, 20.0}, 0.5);
  ASSERT_TRUE(tilting.fault());
  EXPECT_EQ(tilting.fault()->rfind("the robot flipped", 0), 0u) << *tilting.fault();
}

// The plant skips its full fault check after a step whose state is clearly within every limit
// (by 1e-9 of it) and runs the full check otherwise. A limit set 1e-12 below the largest value
// a run reaches (the log channel `channel`: R's height change or the chassis's speed) must
// still stop the run at the first step past it, as a check of every step finds it.
// `set_limit(physics, value)` sets the limit.
template <class SetLimit>
void expect_fault_at_first_step_past(const std::string& channel, SetLimit set_limit) {
  const auto run = [&](const PhysicsParams& physics, std::optional<std::string>* fault,
                       long long* fault_step) {
    MujocoPlant plant(test::shipped_robot(), physics, MujocoParams{}, kShippedGeometry);
    plant.reset({});
    const std::vector<std::string> names = plant.extra_channel_names();
    const auto index =
        static_cast<std::size_t>(std::find(names.begin(), names.end(), channel) - names.begin());
    std::vector<double> now(names.size());
    plant.extra_channels(now);
    const double start = now[index];
    std::vector<double> values;
    plant.apply({6.0, 6.0});  // [rad/s]: full torque from rest, then 0.6 m/s
    for (long long step = 1; step <= 400; ++step) {
      plant.step_physics(1);
      plant.extra_channels(now);
      values.push_back(channel == "z" ? std::abs(now[index] - start) : now[index]);
      if (fault && plant.fault() && !*fault) {
        *fault = plant.fault();
        *fault_step = step;
      }
    }
    return values;
  };
  const std::vector<double> values = run(PhysicsParams{}, nullptr, nullptr);
  const double peak = *std::max_element(values.begin(), values.end());
  ASSERT_GT(peak, 0.0);
  const double limit = peak * (1.0 - 1e-12);
  PhysicsParams limited;
  set_limit(limited, limit);
  const auto first_past = static_cast<long long>(
      std::find_if(values.begin(), values.end(), [&](double v) { return v > limit; }) -
      values.begin() + 1);
  std::optional<std::string> fault;
  long long fault_step = 0;
  run(limited, &fault, &fault_step);
  ASSERT_TRUE(fault) << channel << " peaks at " << format_number(peak);
  EXPECT_EQ(fault_step, first_past) << *fault;
  EXPECT_NE(fault->find("; first seen at t = " +
                        format_fixed(static_cast<double>(first_past) * MujocoParams{}.timestep, 3) +
                        " s)"),
            std::string::npos)
      << *fault;
}

TEST(MujocoPlant, ALimitJustBelowTheRunsPeakSpeedIsCaughtAtItsFirstStep) {
  WMR_NEEDS_MUJOCO();
  expect_fault_at_first_step_past("chassis_speed",
                                  [](PhysicsParams& p, double v) { p.max_speed = v; });
}

TEST(MujocoPlant, ALimitJustBelowTheRunsLargestHeightChangeIsCaughtAtItsFirstStep) {
  WMR_NEEDS_MUJOCO();
  expect_fault_at_first_step_past("z", [](PhysicsParams& p, double v) { p.max_height_change = v; });
}

// A run repeats exactly, bit for bit, after a reset.
TEST(MujocoPlant, ResetRepeatsTheRunExactly) {
  WMR_NEEDS_MUJOCO();
  MujocoPlant plant(test::shipped_robot(), PhysicsParams{}, MujocoParams{}, kShippedGeometry);
  plant.reset({0.5, 0.2, 0.1});
  const std::vector<Pose2> first = drive(plant, {3.0, -2.0}, 2.0);
  plant.reset({0.5, 0.2, 0.1});
  const std::vector<Pose2> second = drive(plant, {3.0, -2.0}, 2.0);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].x, second[i].x);
    EXPECT_EQ(first[i].theta, second[i].theta);
  }
}

// The shipped mixed scenario turned by `angle` [rad] about the origin (the reference's start
// and heading and the robot's initial pose), over its first 12 s, with `effort` [N m] motors;
// its poses turned back by -angle, into the unturned scenario's frame.
std::vector<Pose2> turned_mixed_in_own_frame(double angle, const std::string& effort) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  // mixed.yaml starts the reference at the origin heading east, the robot at (-0.3, -0.2).
  const Vec2 robot{c * -0.3 - s * -0.2, s * -0.3 + c * -0.2};
  const Scenario scenario = load_scenario(
      test::source_dir() / "scenarios/mixed.yaml",
      {{"trajectory.heading", format_number(angle)},
       {"initial_pose", "[" + format_number(robot.x()) + ", " + format_number(robot.y()) + ", " +
                            format_number(angle) + "]"},
       {"duration", "12"},
       {"physics.wheel_effort", effort}});
  MujocoPlant plant(*scenario.model, scenario.physics, std::get<MujocoParams>(scenario.plants),
                    scenario.controller_geometry);
  const PlantRun run = run_plant(scenario, plant);
  EXPECT_FALSE(run.log.failure);
  std::vector<Pose2> poses;
  for (const LogRow& row : run.log.rows) {
    poses.push_back({c * row.pose.x + s * row.pose.y, -s * row.pose.x + c * row.pose.y,
                     wrap_angle(row.pose.theta - angle)});
  }
  return poses;
}

// Physics has no preferred direction on a flat floor, so a scenario turned about the origin must
// log the same path in its own frame, as BulletContacts checks for the Bullet plant. 12 s of the
// mixed path hold two sharp corners, where the wheels reverse and, with 2 N m motors, slide
// (which gives MuJoCo its short default step for sliding wheels, 0.25 ms, at 2 N m).
// Measured at 2.5 ms: 1.1e-14 m and 6.4e-14 rad apart at both efforts. Before the plant started the
// robot a nanometre into the ground, the contacts at distance zero were found in the first step at
// some headings and not at others: 4 um apart at 1 N m and 4 mm (sliding) at 2 N m.
TEST(MujocoPlant, ATurnedScenarioLogsTheSamePathInItsOwnFrame) {
  WMR_NEEDS_MUJOCO();
  for (const std::string effort : {"1", "2"}) {
    const std::vector<Pose2> unturned = turned_mixed_in_own_frame(0.0, effort);
    for (const double angle : {0.3, 0.785, 1.2, 2.5, -2.0}) {
      const std::vector<Pose2> turned = turned_mixed_in_own_frame(angle, effort);
      ASSERT_EQ(turned.size(), unturned.size());
      double worst_position = 0.0;  // [m]
      double worst_heading = 0.0;   // [rad]
      for (std::size_t k = 0; k < turned.size(); ++k) {
        worst_position =
            std::max(worst_position, (turned[k].position() - unturned[k].position()).norm());
        worst_heading =
            std::max(worst_heading, std::abs(wrap_angle(turned[k].theta - unturned[k].theta)));
      }
      EXPECT_LT(worst_position, 1e-6) << effort << " N m, turned " << angle << " rad";
      EXPECT_LT(worst_heading, 1e-6) << effort << " N m, turned " << angle << " rad";
    }
  }
}

// A robot that the URDF loader accepts but that MuJoCo cannot build (a link called "world",
// the name MuJoCo keeps for its fixed world body) is refused with one line naming the file and
// MuJoCo's reason.
TEST(MujocoPlant, ModelMujocoRefusesIsAClearInputError) {
  WMR_NEEDS_MUJOCO();
  const std::string urdf = replaced(shipped_urdf(), "\"caster_fork\"", "\"world\"");
  const RobotDescription robot = parse_robot_description(urdf, "impossible.urdf");
  try {
    MujocoPlant plant(robot, PhysicsParams{}, MujocoParams{}, kShippedGeometry);
    FAIL() << "MuJoCo accepted a second body called world";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("impossible.urdf: MuJoCo cannot build the robot: ", 0), 0u) << message;
    EXPECT_NE(message.find("world"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(Mjcf, EscapesEveryCharacterThatCouldLeaveAnAttribute) {
  EXPECT_EQ(xml_attribute_escape("a\"b<c>d&e'f"), "a&quot;b&lt;c&gt;d&amp;e&apos;f");
  EXPECT_EQ(xml_attribute_escape("tab\there"), "tab&#9;here");
  EXPECT_EQ(xml_attribute_escape("plain_name-1.2"), "plain_name-1.2");
}

// Links and joints named with quotes, <, > and &: the MJCF holds them escaped (never raw),
// MuJoCo reads them back unchanged (the plant finds every joint by its URDF name) and the
// robot drives as the plain one does.
TEST(Mjcf, HostileNamesReachMujocoUnchanged) {
  WMR_NEEDS_MUJOCO();
  std::string urdf = shipped_urdf();
  for (const char* name : {"base_link", "left_wheel", "right_wheel", "caster_fork", "caster_wheel",
                           "caster_swivel_joint", "left_wheel_joint", "right_wheel_joint"}) {
    urdf = replaced(urdf, "\"" + std::string(name) + "\"",
                    "\"" + std::string(name) + "&quot;/&gt;&lt;body name=&quot;x&amp;'\"");
  }
  UrdfOptions options;
  options.drive = {"left_wheel_joint\"/><body name=\"x&'", "right_wheel_joint\"/><body name=\"x&'"};
  const RobotDescription robot = parse_robot_description(urdf, "hostile.urdf", options);
  ASSERT_EQ(robot.links[0].name, "base_link\"/><body name=\"x&'");
  const std::string mjcf = robot_mjcf(robot, PhysicsParams{}, MujocoParams{});
  EXPECT_EQ(mjcf.find("\"/><body"), std::string::npos);
  EXPECT_NE(mjcf.find("base_link&quot;/&gt;&lt;body name=&quot;x&amp;&apos;"), std::string::npos);

  MujocoPlant hostile(robot, PhysicsParams{}, MujocoParams{}, kShippedGeometry);
  MujocoPlant plain(test::shipped_robot(), PhysicsParams{}, MujocoParams{}, kShippedGeometry);
  hostile.reset({});
  plain.reset({});
  const Pose2 a = drive(hostile, {4.0, 3.0}, 1.0).back();
  const Pose2 b = drive(plain, {4.0, 3.0}, 1.0).back();
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.theta, b.theta);
}

// The mixed scenario (sharp corners, saturated motors) completes on MuJoCo beside the other
// plants; the summary names the engine.
TEST(MujocoRun, MixedScenarioCompletesWithStatusOk) {
  WMR_NEEDS_MUJOCO();
  const Scenario s = load_scenario(test::source_dir() / "scenarios/mixed.yaml");
  const ScenarioRun run = run_scenario(s, parse_plant_names({"kinematic", "mujoco"}));
  ASSERT_EQ(run.plants.size(), 2u);
  const auto json = nlohmann::json::parse(summary_json(s, run));
  EXPECT_EQ(json["status"], "ok");
  EXPECT_EQ(json["plants"]["mujoco"]["engine"], "MuJoCo 2.2.2");
  EXPECT_EQ(json["plants"]["mujoco"]["rows"], 801);
  EXPECT_EQ(json["parameters"]["mujoco"]["integrator"], "euler");
  // The robot stays on its wheels and within a few centimetres of the ideal one's path.
  EXPECT_LT(run.plants[1].metrics.rms_cross_track_settled, 0.03);
  EXPECT_LT(run.plants[1].channel("roll")->max_abs, 0.05);
}

TEST(MujocoRun, PlantListsNameIt) {
  WMR_NEEDS_MUJOCO();
  EXPECT_EQ(parse_plant_names({"mujoco"}), std::vector<std::string>{"mujoco"});
  EXPECT_EQ(parse_plant_names({"mujoco", "kinematic"}),
            (std::vector<std::string>{"kinematic", "mujoco"}));
  const std::vector<std::string> all = parse_plant_names({"all"});
  EXPECT_NE(std::find(all.begin(), all.end(), "mujoco"), all.end());
  const std::vector<std::string> both = parse_plant_names({"both"});
  EXPECT_EQ(std::find(both.begin(), both.end(), "mujoco"), both.end());
}

// `wmr run --plant kinematic,mujoco` writes mujoco.csv with the Bullet plant's columns.
TEST(MujocoRun, CommandLineWritesItsLogWithTheBulletColumns) {
  WMR_NEEDS_MUJOCO();
  test::TempDir tmp;
  const std::string scenario = (test::source_dir() / "scenarios/line.yaml").string();
  const std::string out = (tmp / "o").string();
  const char* argv[] = {"wmr",   "run",        scenario.c_str(), "--plant",   "kinematic,mujoco",
                        "--set", "duration=2", "--out",          out.c_str(), "--no-plots",
                        "-q"};
  std::ostringstream stdout_text, stderr_text;
  ASSERT_EQ(run_cli(std::size(argv), argv, stdout_text, stderr_text), kExitOk) << stderr_text.str();
  const std::string header = test::lines_of(test::read_file(tmp / "o/mujoco.csv")).front();
  EXPECT_NE(header.find(",z,roll,pitch,omega_r_measured,omega_l_measured,torque_r,torque_l,"
                        "torque_saturation,slip_r,slip_l,lateral_speed,x_odom,y_odom,theta_odom,"
                        "odom_drift,chassis_speed,kinetic_energy"),
            std::string::npos)
      << header;
  EXPECT_TRUE(std::filesystem::exists(tmp / "o/kinematic.csv"));
}

// MuJoCo's step must divide the controller's period, as physics.dt must; the message names
// the key.
TEST(MujocoRun, TimestepThatDoesNotDivideTheControllerPeriodIsRefused) {
  try {
    load_scenario(test::source_dir() / "scenarios/mixed.yaml", {{"mujoco.timestep", "0.004"}});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mujoco.timestep (0.004 s) must divide controller.dt"),
              std::string::npos)
        << e.what();
  }
}

// The physics budget counts MuJoCo's own steps.
TEST(MujocoRun, BudgetCountsMujocoSteps) {
  WMR_NEEDS_MUJOCO();
  const Scenario s = load_scenario(test::source_dir() / "scenarios/mixed.yaml",
                                   {{"mujoco.timestep", "1e-7"}, {"controller.dt", "0.05"}});
  EXPECT_THROW(check_run_budget(s, {"mujoco"}), InputError);
  EXPECT_NO_THROW(check_run_budget(s, {"kinematic"}));
}

// The shipped robot with a chain of fixed links under its chassis, `levels` deep in all.
RobotDescription robot_of_depth(std::size_t levels) {
  std::string chain;
  std::string parent = "base_link";
  for (std::size_t level = 2; level <= levels; ++level) {
    const std::string link = "c" + std::to_string(level);
    chain += "<link name=\"" + link +
             "\"><inertial><mass value=\"0.001\"/><inertia ixx=\"1e-6\" ixy=\"0\" ixz=\"0\" "
             "iyy=\"1e-6\" iyz=\"0\" izz=\"1e-6\"/></inertial></link>\n<joint name=\"j" +
             link + "\" type=\"fixed\"><parent link=\"" + parent + "\"/><child link=\"" + link +
             "\"/><origin xyz=\"0 0 0.001\"/></joint>\n";
    parent = link;
  }
  return parse_robot_description(replaced(shipped_urdf(), "</robot>", chain + "</robot>"),
                                 "deep.urdf");
}

// The deepest tree of links the loader takes builds in MuJoCo, whose XML parser stops at a
// nesting that the loader's old limit (100 levels) passed: `wmr validate` said ok, and the
// run failed.
TEST(MujocoPlant, BuildsTheDeepestTreeTheLoaderTakes) {
  WMR_NEEDS_MUJOCO();
  EXPECT_NO_THROW(MujocoPlant(robot_of_depth(kMaxUrdfTreeDepth), PhysicsParams{}, MujocoParams{},
                              kShippedGeometry, {}));
  // One level more is the loader's to refuse, before any engine sees it.
  EXPECT_THROW(robot_of_depth(kMaxUrdfTreeDepth + 1), InputError);
}

// MuJoCo compiles a large valid robot in one call that cannot be interrupted (1,000 links of
// 60 shapes take it 11 s here): the compile runs on a thread of its own that a stop gives up.
// Here 600 links of 40 spheres, about 1.6 s of compile, stopped 0.2 s in.
TEST(MujocoPlant, AStopGivesUpTheCompileOfALargeRobotAtOnce) {
  WMR_NEEDS_MUJOCO();
  std::string links;
  for (int i = 0; i < 600; ++i) {
    const std::string name = "g" + std::to_string(i);
    links += "<link name=\"" + name +
             "\"><inertial><mass value=\"0.001\"/><inertia ixx=\"1e-6\" ixy=\"0\" ixz=\"0\" "
             "iyy=\"1e-6\" iyz=\"0\" izz=\"1e-6\"/></inertial>";
    for (int j = 0; j < 40; ++j) {
      links += "<collision><origin xyz=\"" + format_number(0.001 * j) + " 0 " +
               format_number(0.3 + 0.001 * i) +
               "\"/><geometry><sphere radius=\"0.01\"/></geometry></collision>";
    }
    links += "</link>\n<joint name=\"j" + name + "\" type=\"fixed\"><parent link=\"" +
             (i < 10 ? std::string("base_link") : "g" + std::to_string((i - 10) / 10)) +
             "\"/><child link=\"" + name + "\"/></joint>\n";
  }
  const RobotDescription large = parse_robot_description(
      replaced(shipped_urdf(), "</robot>", links + "</robot>"), "large.urdf");
  StopSource stop;
  std::thread asker([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop.request(SIGINT);
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(MujocoPlant(large, PhysicsParams{}, MujocoParams{}, kShippedGeometry, stop.token()),
               Interrupted);
  asker.join();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(700));
}

// A diverging MuJoCo run once wrote MUJOCO_LOG.TXT into the working folder and printed its
// warnings on stdout, -q or not: wmr writes nothing outside --out.
TEST(MujocoRun, ADivergingRunWritesNothingOutsideItsOutputAndPrintsNoWarning) {
  WMR_NEEDS_MUJOCO();
  const test::TempDir cwd;
  const std::filesystem::path log = cwd / "wmr.log";
  const int code = test::run_wmr(
      {"run", (test::source_dir() / "scenarios/mixed.yaml").string(), "--plant", "mujoco", "--set",
       "mujoco.timestep=0.01", "--set", "physics.wheel_effort=100000", "--no-plots", "-q", "--out",
       (cwd / "out").string()},
      log, cwd.path());
  EXPECT_EQ(code, 1);
  const std::string said = test::read_file(log);
  EXPECT_EQ(said.find("WARNING"), std::string::npos) << said;
  EXPECT_EQ(said.rfind("wmr: ", 0), 0u) << said;
  EXPECT_NE(said.find("the MuJoCo simulation diverged"), std::string::npos) << said;
  EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 1) << said;
  EXPECT_FALSE(std::filesystem::exists(cwd / "MUJOCO_LOG.TXT"));
}

}  // namespace
}  // namespace wmr
