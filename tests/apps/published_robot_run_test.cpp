// A published robot (the TurtleBot3s, tests/robots/README.md) runs on every plant as wmr
// ships it: the physics robots track as the ideal one does, and the two engines agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "apps/in_process_cli.hpp"
#include "core/format.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

using test::cli;
using test::CliResult;

// scenarios/turtlebot3_circle.yaml on `model`, every plant: summary.json.
nlohmann::json circle_run(const std::string& model, const test::TempDir& tmp) {
  const CliResult r = cli(
      {"run", (test::source_dir() / "scenarios/turtlebot3_circle.yaml").string(), "--plant", "all",
       "--no-plots", "-q", "--set", "robot.model=" + model, "--out", (tmp / "o").string()});
  EXPECT_EQ(r.code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(test::read_file(tmp / "o/summary.json"));
  // No warning (-q keeps them off stderr, not out of summary.json): no slip, no slide, no
  // step the robot forces down.
  EXPECT_EQ(summary["warnings"], nlohmann::json::array()) << model;
  return summary;
}

// Within 2 cm RMS of the path after the transient on every plant, and the engines within
// 1 cm RMS of each other. (ros2_control's diffbot is in the next test.)
TEST(PublishedRobotRun, TurtleBotsTrackACircleOnEveryPlant) {
  WMR_NEEDS_BULLET();
  WMR_NEEDS_MUJOCO();
  for (const std::string& model :
       {(test::source_dir() / "models/turtlebot3_burger.urdf").string(),
        (test::source_dir() / "tests/robots/turtlebot3_waffle.urdf").string()}) {
    test::TempDir tmp;
    const nlohmann::json summary = circle_run(model, tmp);
    for (const char* plant : {"kinematic", "bullet", "mujoco"}) {
      EXPECT_LT(summary["plants"][plant]["rms_cross_track_settled"].get<double>(), 0.02)
          << model << " " << plant;
    }
    bool compared = false;
    for (const auto& c : summary["comparisons"]) {
      if (c["a"] == "bullet" && c["b"] == "mujoco") {
        compared = true;
        EXPECT_LT(c["rms_position_gap_settled"].get<double>(), 0.01) << model;
      }
    }
    EXPECT_TRUE(compared) << model;
  }
}

// ros2_control's diffbot stands on its two wheels and two welded casters at one height. On
// Bullet's stiff but not rigid ground its weight is shared as on equal springs; MuJoCo's
// contacts share it per contact point (below). On both its wheels grip, and its casters glide
// with Coulomb's drag: within 2 cm RMS of the path on every plant, and the engines within 1 cm.
// (On rigid contacts it stood on its casters and its wheels spun in place; with MuJoCo's own
// friction on its casters it hopped on them, and its wheels slid: 29 mm from Bullet.)
TEST(PublishedRobotRun, TheDiffbotTracksACircleOnEveryPlant) {
  WMR_NEEDS_BULLET();
  WMR_NEEDS_MUJOCO();
  test::TempDir tmp;
  const CliResult r =
      cli({"run", (test::source_dir() / "scenarios/turtlebot3_circle.yaml").string(), "--plant",
           "all", "--no-plots", "-q", "--set",
           "robot.model=" + (test::source_dir() / "tests/robots/diffbot.urdf").string(), "--set",
           "controller.max_wheel_speed=20", "--set", "physics.wheel_effort=0.2", "--out",
           (tmp / "o").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(test::read_file(tmp / "o/summary.json"));
  // No slip or slide warning; only the check that the wheels' share of the weight is open.
  ASSERT_EQ(summary["warnings"].size(), 1u) << summary["warnings"];
  EXPECT_EQ(summary["warnings"][0].get<std::string>().rfind(
                "scenario: robot.model stands on 4 points at one height", 0),
            0u)
      << summary["warnings"];
  for (const char* plant : {"kinematic", "bullet", "mujoco"}) {
    EXPECT_LT(summary["plants"][plant]["rms_cross_track_settled"].get<double>(), 0.02) << plant;
  }
  bool compared = false;
  for (const auto& c : summary["comparisons"]) {
    if (c["a"] == "bullet" && c["b"] == "mujoco") {
      compared = true;
      EXPECT_LT(c["rms_position_gap_settled"].get<double>(), 0.01);
    }
  }
  EXPECT_TRUE(compared);
}

// The mean of `column` in a run's CSV over the rows from `from` [s] on.
double mean_from(const std::filesystem::path& csv, const std::string& column, double from) {
  const std::vector<std::string> lines = test::lines_of(test::read_file(csv));
  const std::vector<std::string> names = test::cells_of(lines.front());
  const auto index =
      static_cast<std::size_t>(std::find(names.begin(), names.end(), column) - names.begin());
  double sum = 0.0;
  int rows = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> cells = test::cells_of(lines[i]);
    if (std::stod(cells.at(0)) < from) continue;
    sum += std::stod(cells.at(index));
    ++rows;
  }
  return rows > 0 ? sum / rows : std::nan("");
}

// The diffbot's fixed casters only slide, so on a straight line at constant speed the wheels'
// torques balance Coulomb's drag on them: (torque_r + torque_l) / r = caster_friction x N,
// with N the casters' normal force. In steady motion every horizontal force acts at the
// ground, so none pitches the robot: N is its share at rest, whatever the friction. Tripling
// the casters' friction must triple the drag on each engine (within 1 %), and N must be what
// each engine's contact model gives at rest: Bullet's equal springs on four points, W / 2 on
// the casters; MuJoCo's equal stiffness per contact point, of which a cylinder wheel lying on
// the ground has two (its rims), W / 3 (2 %). With MuJoCo's own friction on the casters they
// hopped, and N at friction 0.3 came out near 2 W / 3.
TEST(PublishedRobotRun, TheDiffbotsCastersDragAsCoulombSays) {
  WMR_NEEDS_BULLET();
  WMR_NEEDS_MUJOCO();
  test::TempDir tmp;
  const std::filesystem::path scenario = tmp / "diffbot_line.yaml";
  test::write_text(scenario,
                   "name: diffbot_line\nduration: 20.0\ninitial_pose: [0.0, 0.0, 0.0]\n"
                   "robot: { model: " +
                       (test::source_dir() / "tests/robots/diffbot.urdf").string() +
                       " }\n"
                       "controller: { dt: 0.05, rho: 0.05, k_l: -1.0, k_theta: -2.0, "
                       "max_wheel_speed: 20.0 }\n"
                       "physics: { wheel_effort: 0.2 }\n"
                       "trajectory: { type: line, start: [0.05, 0.0], velocity: [0.15, 0.0] }\n");
  constexpr double kWheelRadius = 0.015;  // [m], the URDF's
  // [N]: the URDF's chassis and two wheels of 0.3 kg, two casters of 0.1 kg
  constexpr double kWeight = (0.3 + 2 * 0.3 + 2 * 0.1) * 9.81;
  std::map<std::string, std::vector<double>> caster_load;  // [N], per engine, per friction
  for (const double friction : {0.15, 0.45}) {
    const std::filesystem::path out = tmp / ("o" + std::to_string(caster_load["bullet"].size()));
    const CliResult r =
        cli({"run", scenario.string(), "--plant", "bullet,mujoco", "--no-plots", "-q", "--set",
             "physics.caster_friction=" + format_decimal(friction, 2), "--out", out.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* plant : {"bullet", "mujoco"}) {
      const std::filesystem::path csv = out / (std::string(plant) + ".csv");
      const double drag =
          (mean_from(csv, "torque_r", 10.0) + mean_from(csv, "torque_l", 10.0)) / kWheelRadius;
      caster_load[plant].push_back(drag / friction);
    }
  }
  for (const auto& [plant, load] : caster_load) {
    EXPECT_NEAR(load[1] / load[0], 1.0, 0.01) << plant;
  }
  EXPECT_NEAR(caster_load["bullet"][0], kWeight / 2, 0.02 * kWeight / 2);
  EXPECT_NEAR(caster_load["mujoco"][0], kWeight / 3, 0.02 * kWeight / 3);
}

// The shipped URDF with every mass, inertia, torque limit and joint damping times `scale`.
std::string scaled_urdf(double scale) {
  const std::string text = test::read_file(test::source_dir() / "models/diff_drive.urdf");
  const std::regex number_attribute(
      R"re(\b(value|ixx|ixy|ixz|iyy|iyz|izz|effort|damping)="([^"]+)")re");
  std::string out;
  std::size_t copied = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number_attribute);
       it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    out += text.substr(copied, static_cast<std::size_t>(m.position(0)) - copied);
    std::ostringstream scaled;
    scaled.precision(17);
    scaled << m[1] << "=\"" << std::stod(m[2]) * scale << '"';
    out += scaled.str();
    copied = static_cast<std::size_t>(m.position(0) + m.length(0));
  }
  return out + text.substr(copied);
}

// A second method for robots from 20 g to 20 kg wheels: the shipped robot with every mass,
// inertia, torque and damping scaled by s has the same accelerations, so its run on the mixed
// path is the shipped robot's, given a servo gain (torque per rad/s) scaled by s too: Bullet's
// rigid-body physics, with its ground stiffness scaled to the weight, is then invariant to
// rounding, and so is MuJoCo's, whose contacts are set by accelerations and whose step follows
// the servo's time constant (measured: Bullet 8.9e-10 and 3.6e-11 m RMS at 20 g and 20 kg,
// MuJoCo 1.4e-15 and 7.4e-14 m; bound 1 um). With the servo
// gain left to follow the robot (15 clamped to a 1.5-2 ms time constant: 0.74 instead of 0.6
// at 20 g, 555 instead of 600 at 20 kg) both engines must stay within 0.5 mm RMS. Before the servo
// followed heavy robots, the 20 kg one was 3.4 cm off in MuJoCo.
TEST(PublishedRobotRun, ScaledRobotsRunAsTheShippedOne) {
  WMR_NEEDS_BULLET();
  WMR_NEEDS_MUJOCO();
  test::TempDir tmp;
  const auto run = [&](const std::string& name, const std::string& model,
                       std::optional<double> gain) {
    std::vector<std::string> args = {
        "run",        (test::source_dir() / "scenarios/mixed.yaml").string(),
        "--plant",    "bullet,mujoco",
        "--no-plots", "-q",
        "--set",      "robot.model=" + model,
        "--out",      (tmp / name).string()};
    if (gain) {
      args.insert(args.end(), {"--set", "physics.motor.servo_gain=" + format_number(*gain)});
    }
    const CliResult r = cli(args);
    EXPECT_EQ(r.code, 0) << r.err;
    const nlohmann::json summary =
        nlohmann::json::parse(test::read_file(tmp / name / "summary.json"));
    EXPECT_EQ(summary["warnings"], nlohmann::json::array()) << name;
  };
  run("shipped", (test::source_dir() / "models/diff_drive.urdf").string(), std::nullopt);
  for (const double scale : {0.04, 40.0}) {  // 20 g and 20 kg wheels
    const std::string name = "scaled_" + format_number(scale);
    test::write_text(tmp / (name + ".urdf"), scaled_urdf(scale));
    run(name, (tmp / (name + ".urdf")).string(), 15.0 * scale);
    run(name + "_default_gain", (tmp / (name + ".urdf")).string(), std::nullopt);
    for (const char* engine : {"bullet.csv", "mujoco.csv"}) {
      EXPECT_LT(test::rms_position_gap(tmp / "shipped" / engine, tmp / name / engine), 1e-6)
          << scale << ' ' << engine;
      EXPECT_LT(
          test::rms_position_gap(tmp / "shipped" / engine, tmp / (name + "_default_gain") / engine),
          5e-4)
          << scale << ' ' << engine << ", the servo gain following the robot";
    }
  }
}

// The Burger's URDF gives its wheels no torque limit: a kinematic run needs none, a physics
// run is refused up front, naming the joint, its line and the key that supplies one.
TEST(PublishedRobotRun, AWheelWithoutAnEffortNamesTheKey) {
  WMR_NEEDS_BULLET();
  test::TempDir tmp;
  test::write_text(tmp / "s.yaml",
                   "duration: 2\ninitial_pose: [1, 0, 1.5708]\n"
                   "robot: { model: " +
                       (test::source_dir() / "models/turtlebot3_burger.urdf").string() +
                       " }\ncontroller: { max_wheel_speed: 6.6 }\n"
                       "trajectory: { type: circle, radius: 1.0, angular_speed: 0.15 }\n");
  const CliResult kinematic = cli({"run", (tmp / "s.yaml").string(), "--plant", "kinematic",
                                   "--no-plots", "-q", "--out", (tmp / "k").string()});
  EXPECT_EQ(kinematic.code, 0) << kinematic.err;
  const CliResult bullet = cli({"run", (tmp / "s.yaml").string(), "--plant", "bullet", "--no-plots",
                                "-q", "--out", (tmp / "b").string()});
  EXPECT_EQ(bullet.code, 2);
  EXPECT_NE(bullet.err.find("turtlebot3_burger.urdf:"), std::string::npos) << bullet.err;
  EXPECT_NE(bullet.err.find("joint \"wheel_left_joint\": a driven wheel needs a torque limit"),
            std::string::npos)
      << bullet.err;
  EXPECT_NE(bullet.err.find("set physics.wheel_effort"), std::string::npos) << bullet.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "b"));
}

// `wmr inspect` prints r and b as the URDF gives them, the links it merged, the wheels it
// found, and what the MuJoCo plant's defaults became for this robot; summary.json's "robot"
// holds the same.
TEST(Inspect, NamesWhatItMakesOfTheBurger) {
  const std::string burger = (test::source_dir() / "models/turtlebot3_burger.urdf").string();
  const CliResult r = cli({"inspect", burger, "--set", "physics.wheel_effort=1.4"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("  r, b:         0.033 m, 0.16 m\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("chassis:      base_footprint (the robot 1.002 kg in all)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("base_link into base_footprint (0.8257"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("imu_link into base_footprint (a frame)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("left wheel:   wheel_left_joint -> wheel_left_link at y = 0.08 m"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("wheel effort: 1.4 N m (physics.wheel_effort)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("other links:  caster_back_link (welded by caster_back_joint), base_scan "
                       "(welded by scan_joint)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("note: 4 visual meshes not found"), std::string::npos) << r.out;
  // Its 28 g wheels' servo: 15 N m s/rad would be a 0.04 ms time constant, so the default gain
  // is the one that keeps it at the 1.5 ms end of its range.
  EXPECT_NE(r.out.find("time constant of 0.0015 s on a gripping wheel"), std::string::npos)
      << r.out;
  // Without the key, it says what the physics plants will need.
  const CliResult bare = cli({"inspect", burger});
  EXPECT_NE(bare.out.find("none in the URDF: the physics plants need physics.wheel_effort"),
            std::string::npos)
      << bare.out;
  // A scenario's robot: the shipped one, whose wheels are named as the shipped model names them.
  const CliResult shipped =
      cli({"inspect", (test::source_dir() / "scenarios/mixed.yaml").string()});
  ASSERT_EQ(shipped.code, 0) << shipped.err;
  EXPECT_NE(shipped.out.find("  r, b:         0.1 m, 0.3 m\n"), std::string::npos) << shipped.out;
  EXPECT_NE(shipped.out.find("caster_fork (caster_swivel_joint)"), std::string::npos)
      << shipped.out;
  // Its servo drives 0.0025 + 5.05 x 0.1^2 / 2 = 0.02775 kg m^2 at 15 N m s/rad: 1.85 ms.
  EXPECT_NE(shipped.out.find("wheel servo:  15 N m s/rad, a time constant of 0.00185 s on a "
                             "gripping wheel\n"),
            std::string::npos)
      << shipped.out;
}

// A shipped scenario is found by its name from any folder (here the repository root, which
// has no mixed.yaml of its own), and a name that is nowhere is still named as given.
TEST(ShippedScenarios, AreFoundByTheirNameFromAnywhere) {
  ASSERT_FALSE(std::filesystem::exists("mixed.yaml"));
  const CliResult found = cli({"validate", "mixed.yaml"});
  EXPECT_EQ(found.code, 0) << found.err;
  EXPECT_NE(found.out.find("mixed.yaml: ok (mixed, 800 steps"), std::string::npos) << found.out;
  const CliResult missing = cli({"validate", "no_such_scenario.yaml"});
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(missing.err, "wmr: no_such_scenario.yaml: no such file\n");
}

TEST(Inspect, ABadFileExitsTwoWithOneLine) {
  test::TempDir tmp;
  const CliResult r = cli({"inspect", (tmp / "missing.urdf").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("missing.urdf"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace wmr
