#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "experiment/run.hpp"
#include "model/robot_description.hpp"
#include "plant/bullet_plant.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace wmr {
namespace {

const PlantRun& bullet_run(const ScenarioRun& run) { return run.plants.back(); }

// The index of the first row at which `bad(row, extras)` holds, or the row count.
template <class Bad>
std::size_t first_bad_row(const PlantRun& p, Bad bad) {
  for (std::size_t i = 0; i < p.log.rows.size(); ++i) {
    if (bad(p.log.rows[i], p.log.extras_of(i))) return i;
  }
  return p.log.rows.size();
}

std::size_t channel_index(const PlantRun& p, const std::string& name) {
  return static_cast<std::size_t>(
      std::find(p.log.extra_names.begin(), p.log.extra_names.end(), name) -
      p.log.extra_names.begin());
}

// The check and the message: the run with the fault limit stops exactly where a run without
// it first crosses the limit, keeps the rows before that step, and says what happened.
TEST(BulletFault, LeavingTheGroundStopsTheRunAtTheFirstBadStep) {
  // At 1/1000 of the Earth's gravity the robot bounces off the ground as it drives.
  const fs::path line = test::source_dir() / "scenarios/line.yaml";
  const Scenario faulting = load_scenario(line, {{"physics.gravity", "0.01"}});
  const ScenarioRun run = run_scenario(faulting, {PlantKind::kBullet});
  const PlantRun& p = bullet_run(run);
  ASSERT_TRUE(p.log.failure);
  EXPECT_NE(p.log.failure->find("the robot left the ground: R is "), std::string::npos)
      << *p.log.failure;
  EXPECT_NE(p.log.failure->find("above its resting height (limit 0.05 m) at step " +
                                std::to_string(p.log.rows.size())),
            std::string::npos)
      << *p.log.failure;

  const Scenario free =
      load_scenario(line, {{"physics.gravity", "0.01"}, {"physics.max_height_change", "100"}});
  const ScenarioRun reference = run_scenario(free, {PlantKind::kBullet});
  const PlantRun& q = bullet_run(reference);
  const std::size_t z = channel_index(q, "z");
  const double rest = q.log.extras_of(0)[z];
  const std::size_t first = first_bad_row(
      q, [&](const LogRow&, std::span<const double> e) { return std::abs(e[z] - rest) > 0.05; });
  ASSERT_LT(first, q.log.rows.size());
  EXPECT_EQ(p.log.rows.size(), first);
}

TEST(BulletFault, RunningAwayStopsTheRunAtTheFirstBadStep) {
  // The robot starts 0.5 m from the carrot and drives at up to 1 m/s to close the gap; a
  // 0.4 m/s runaway limit catches that.
  const fs::path line = test::source_dir() / "scenarios/line.yaml";
  const ScenarioRun run =
      run_scenario(load_scenario(line, {{"physics.max_speed", "0.4"}}), {PlantKind::kBullet});
  const PlantRun& p = bullet_run(run);
  ASSERT_TRUE(p.log.failure);
  EXPECT_NE(p.log.failure->find("the robot ran away: the chassis moves at "), std::string::npos)
      << *p.log.failure;
  EXPECT_NE(p.log.failure->find("m/s (limit 0.4 m/s) at step "), std::string::npos);

  const ScenarioRun reference = run_scenario(load_scenario(line), {PlantKind::kBullet});
  const PlantRun& q = bullet_run(reference);
  ASSERT_FALSE(q.log.failure);
  const std::size_t speed = channel_index(q, "chassis_speed");
  EXPECT_EQ(p.log.rows.size(), first_bad_row(q, [&](const LogRow&, std::span<const double> e) {
              return e[speed] > 0.4;
            }));
}

// A robot whose chassis mass sits 0.6 m above the axle, with 20 N m motors: driving off at
// full speed and then reversing at once throws it over its wheels.
TEST(BulletFault, AFlippedRobotIsCaught) {
  std::string urdf = test::read_file(test::source_dir() / "models/diff_drive.urdf");
  const std::string com = "<origin xyz=\"-0.10 0 0.06\" rpy=\"0 0 0\"/>\n      <mass";
  ASSERT_NE(urdf.find(com), std::string::npos);
  urdf.replace(urdf.find(com), com.size(),
               "<origin xyz=\"0.0 0 0.6\" rpy=\"0 0 0\"/>\n      <mass");
  test::TempDir tmp;
  test::write_text(tmp / "tall.urdf", urdf);
  const RobotDescription robot = load_robot_description(tmp / "tall.urdf");
  PhysicsParams physics;
  physics.wheel_effort = 20.0;
  physics.max_height_change = 1.0;  // [m]: a flip lifts R first; here only the tilt counts
  BulletPlant plant(robot, physics, {robot.drive.wheel_radius, robot.drive.track_width});
  plant.reset({0.0, 0.0, 0.0});
  // Held still it stands: the fault comes from the manoeuvre.
  plant.apply({0.0, 0.0});
  plant.advance(1.0);
  ASSERT_FALSE(plant.fault()) << *plant.fault();
  std::optional<std::string> fault;
  for (int k = 0; k < 200 && !fault; ++k) {
    const double speed = k < 40 ? 30.0 : -30.0;  // [rad/s]: 2 s forward, then reverse
    plant.apply({speed, speed});
    plant.advance(0.05);
    fault = plant.fault();
  }
  ASSERT_TRUE(fault);
  EXPECT_EQ(fault->rfind("the robot flipped: the chassis is tilted ", 0), 0u) << *fault;
}

TEST(BulletFault, AFailedRunsFilesAreCompleteAndMarked) {
  const Scenario s =
      load_scenario(test::source_dir() / "scenarios/line.yaml", {{"physics.max_speed", "0.4"}});
  const ScenarioRun run = run_scenario(s, {PlantKind::kKinematic, PlantKind::kBullet});
  test::TempDir tmp;
  write_run_files(tmp.path(), s, run);
  const std::size_t rows = run.plants[1].log.rows.size();
  EXPECT_EQ(test::lines_of(test::read_file(tmp / "bullet.csv")).size(), rows + 1);
  EXPECT_EQ(test::lines_of(test::read_file(tmp / "kinematic.csv")).size(), 802u);
  const std::string summary = test::read_file(tmp / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos);
  EXPECT_NE(summary.find("\"failure\": \"the robot ran away"), std::string::npos);
}

}  // namespace
}  // namespace wmr
