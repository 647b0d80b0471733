#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/format.hpp"
#include "experiment/run.hpp"
#include "model/robot_description.hpp"
#include "output/run_files.hpp"
#include "plant/bullet/bullet_plant.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace wmr {
namespace {

std::size_t channel_index(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

// The second method: replays an unlimited run's commands on a fresh plant one physics step at
// a time, reading the plant's own log channels after each step, and returns the time [s] of
// the first step at which `bad(channels, channels at t = 0)` holds (NaN if none does).
template <class Bad>
double first_bad_physics_time(const Scenario& s, const RunLog& log, Bad bad) {
  BulletPlant plant(*s.model, s.physics, s.controller_geometry);
  plant.reset(s.initial_pose);
  std::vector<double> start(plant.extra_channel_names().size());
  std::vector<double> now(start.size());
  plant.extra_channels(start);
  const auto steps_per_period = std::llround(s.timing.dt / s.physics.dt);
  long long step = 0;
  for (const LogRow& row : log.rows) {
    plant.apply(row.command.wheels);
    for (long long i = 0; i < steps_per_period; ++i) {
      plant.step_physics(1);
      ++step;
      plant.extra_channels(now);
      if (bad(now, start)) return static_cast<double>(step) * s.physics.dt;
    }
  }
  return std::nan("");
}

// What the failing run must show when the replay first sees the fault at `t_fault`: it
// stopped at the first row at or after that time, and its message names that time.
void expect_stopped_at(const PlantRun& p, const Scenario& s, double t_fault,
                       const std::string& what) {
  ASSERT_TRUE(std::isfinite(t_fault));
  ASSERT_TRUE(p.log.failure);
  const auto row = static_cast<std::size_t>(std::ceil(t_fault / s.timing.dt - 1e-9));
  EXPECT_EQ(p.log.rows.size(), row);
  const std::string& m = *p.log.failure;
  EXPECT_EQ(m.rfind(what, 0), 0u) << m;
  EXPECT_NE(m.find("; first seen at t = " + format_fixed(t_fault, 3) + " s) at step " +
                   std::to_string(row) + " (t = "),
            std::string::npos)
      << m;
}

// At 1/1000 of the Earth's gravity, on rigid contacts (whose position correction pushes out
// harder than that gravity pulls back), the robot bounces off the ground as it drives: R rises
// 43 mm within the run (measured 2026-12-24), past a 20 mm limit.
TEST(BulletFault, LeavingTheGroundStopsTheRunAtTheFirstBadStep) {
  const fs::path line = test::source_dir() / "scenarios/line.yaml";
  const Scenario faulting = load_scenario(line, {{"physics.gravity", "0.01"},
                                                 {"physics.contact_sink", "0"},
                                                 {"physics.max_height_change", "0.02"}});
  const ScenarioRun run = run_scenario(faulting, {"bullet"});

  const Scenario free = load_scenario(line, {{"physics.gravity", "0.01"},
                                             {"physics.contact_sink", "0"},
                                             {"physics.max_height_change", "100"}});
  // Without the height limit the floating robot meets another limit later; the replay needs
  // only the rows up to the fault.
  const ScenarioRun reference = run_scenario(free, {"bullet"});
  const std::size_t z = channel_index(reference.plants[0].log.extra_names, "z");
  const double t_fault =
      first_bad_physics_time(free, reference.plants[0].log,
                             [&](const std::vector<double>& now, const std::vector<double>& start) {
                               return std::abs(now[z] - start[z]) > 0.02;
                             });
  expect_stopped_at(run.plants[0], faulting, t_fault, "the robot left the ground: R is ");
  EXPECT_NE(run.plants[0].log.failure->find("above its resting height (limit 0.02 m"),
            std::string::npos);
}

// The robot starts 0.5 m from the carrot and drives at up to 1 m/s to close the gap; a
// 0.4 m/s runaway limit catches that.
TEST(BulletFault, RunningAwayStopsTheRunAtTheFirstBadStep) {
  const fs::path line = test::source_dir() / "scenarios/line.yaml";
  const Scenario faulting = load_scenario(line, {{"physics.max_speed", "0.4"}});
  const ScenarioRun run = run_scenario(faulting, {"bullet"});

  const Scenario free = load_scenario(line);
  const ScenarioRun reference = run_scenario(free, {"bullet"});
  ASSERT_FALSE(reference.failed());
  const std::size_t speed = channel_index(reference.plants[0].log.extra_names, "chassis_speed");
  const double t_fault = first_bad_physics_time(
      free, reference.plants[0].log,
      [&](const std::vector<double>& now, const std::vector<double>&) { return now[speed] > 0.4; });
  expect_stopped_at(run.plants[0], faulting, t_fault, "the robot ran away: the chassis moves at ");
  EXPECT_NE(run.plants[0].log.failure->find("m/s (limit 0.4 m/s"), std::string::npos);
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
  const ScenarioRun run = run_scenario(s, {"kinematic", "bullet"});
  test::TempDir tmp;
  write_run_files(tmp.path(), s, run);
  // The runaway limit holds on both plants; each stops where it first crossed it.
  for (const PlantRun& p : run.plants) {
    ASSERT_TRUE(p.log.failure) << p.log.plant;
    EXPECT_LT(p.log.rows.size(), 801u) << p.log.plant;
    EXPECT_EQ(test::lines_of(test::read_file(tmp / (p.log.plant + ".csv"))).size(),
              p.log.rows.size() + 1);
  }
  const std::string summary = test::read_file(tmp / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos);
  EXPECT_NE(summary.find("\"failure\": \"the robot ran away"), std::string::npos);
}

// The plant skips its full fault check after a step whose state is clearly within every limit
// (by 1e-9 of it) and runs the full check otherwise. A limit set a millionth of that margin
// below the largest value a run reaches is crossed at one step only, or a few: the fault must
// still be the one of the first step past it, as a check of every step finds it. `channel`
// names the log channel that holds the checked quantity, and `limit_key` the physics key.
void expect_fault_at_first_step_past(const std::string& channel, const std::string& limit_key) {
  const Scenario free = load_scenario(test::source_dir() / "scenarios/line.yaml");
  const auto values_per_step = [&](const Scenario& s, std::optional<std::string>* fault,
                                   long long* fault_step) {
    BulletPlant plant(*s.model, s.physics, s.controller_geometry);
    plant.reset(s.initial_pose);
    const std::vector<std::string> names = plant.extra_channel_names();
    const std::size_t index = channel_index(names, channel);
    std::vector<double> now(names.size());
    plant.extra_channels(now);
    const double start = now[index];
    std::vector<double> values;
    plant.apply({6.0, 6.0});  // [rad/s]: full torque from rest, then 0.6 m/s
    for (long long step = 1; step <= 240; ++step) {
      plant.step_physics(1);
      plant.extra_channels(now);
      // The height is checked as R's change from its resting height, the speed as it is.
      values.push_back(channel == "z" ? std::abs(now[index] - start) : now[index]);
      if (fault && plant.fault() && !*fault) {
        *fault = plant.fault();
        *fault_step = step;
      }
    }
    return values;
  };
  const std::vector<double> values = values_per_step(free, nullptr, nullptr);
  const double peak = *std::max_element(values.begin(), values.end());
  ASSERT_GT(peak, 0.0);
  const double limit = peak * (1.0 - 1e-15);
  ASSERT_LT(limit, peak);
  const auto first_past = static_cast<long long>(
      std::find_if(values.begin(), values.end(), [&](double v) { return v > limit; }) -
      values.begin() + 1);
  const Scenario limited = load_scenario(test::source_dir() / "scenarios/line.yaml",
                                         {{limit_key, format_number(limit)}});
  std::optional<std::string> fault;
  long long fault_step = 0;
  values_per_step(limited, &fault, &fault_step);
  ASSERT_TRUE(fault) << channel << " peaks at " << format_number(peak);
  EXPECT_EQ(fault_step, first_past) << *fault;
  EXPECT_NE(fault->find("; first seen at t = " +
                        format_fixed(static_cast<double>(first_past) * free.physics.dt, 3) + " s)"),
            std::string::npos)
      << *fault;
}

TEST(BulletFault, ALimitJustBelowTheRunsPeakSpeedIsCaughtAtItsFirstStep) {
  expect_fault_at_first_step_past("chassis_speed", "physics.max_speed");
}

TEST(BulletFault, ALimitJustBelowTheRunsLargestHeightChangeIsCaughtAtItsFirstStep) {
  expect_fault_at_first_step_past("z", "physics.max_height_change");
}

}  // namespace
}  // namespace wmr
