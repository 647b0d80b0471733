// The Bullet plant's contact handling at its default settings (wheel-frame friction rows, warm
// starting, 1/240 s, 5 iterations): what a wheeled robot's physics must get right whatever the
// robot's place in the world.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/angles.hpp"
#include "core/format.hpp"
#include "experiment/run.hpp"
#include "model/static_load.hpp"
#include "plant/bullet/bullet_plant.hpp"
#include "plant/open_loop.hpp"
#include "plant/spin_slide_oracle.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

using test::kShippedGeometry;

// Equal wheel speeds of 5 rad/s are 0.5 m/s: 20 s cover 10 m. Returns how far R ends to the
// left of the line it started on [m].
double straight_run_drift(const PhysicsParams& physics, double heading) {
  BulletPlant plant(test::shipped_robot(), physics, kShippedGeometry);
  plant.reset({0.0, 0.0, heading});
  plant.apply({5.0, 5.0});
  plant.advance(20.0);
  const Pose2 end = plant.pose();
  return std::cos(heading) * end.y - std::sin(heading) * end.x;
}

// A 1 N m motor cannot spin a wheel (its grip is ~1.8 N m); a 2 N m motor spins both at the
// start, so the first second is a slide. Either way the robot must keep its line to 0.1 mm
// over 10 m at every heading (measured: 0.07 mm and 0.09 mm, the same at every heading; Bullet's
// world-fixed rows gave 2 to 5 mm with 1 N m, and -5 / 288 / 4 / -305 mm with 2 N m).
TEST(BulletContacts, AStraightRunDriftsLessThanATenthOfAMillimetreOverTenMetres) {
  for (const double effort : {1.0, 2.0}) {
    PhysicsParams physics;
    physics.wheel_effort = effort;
    for (const double heading : {0.0, 0.3, 0.785, 1.2}) {
      EXPECT_LT(std::abs(straight_run_drift(physics, heading)), 1e-4)
          << effort << " N m, heading " << heading << " rad";
    }
  }
}

// Coulomb's steady spin-slide (test::coulomb_spin_slide, from the balances alone) against
// Bullet's: the yaw rate within 3 %, R's circle within 8 % (measured 2026-12-24: within 0.4 %
// and 0.1 %). Bullet's own friction update (each row with its own effective mass, then scaled
// onto the disc; physics.friction_solve: rows) was 13-32 % low in yaw rate and 52-61 % small
// in radius.
TEST(BulletContacts, ASteadySpinSlideIsCoulombs) {
  for (const double friction : {0.1, 0.3}) {
    PhysicsParams physics;
    physics.friction = friction;
    BulletPlant plant(test::shipped_robot(), physics, kShippedGeometry);
    test::expect_steady_spin_slides(plant, friction, 0.03, 0.08);
  }
}

// With the rows along the wheel, the heading cannot matter: the drift is the same to the
// rounding of the solver's arithmetic.
TEST(BulletContacts, TheStraightRunsDriftIsTheSameAtEveryHeading) {
  PhysicsParams sliding;
  sliding.wheel_effort = 2.0;
  const double at_zero = straight_run_drift(sliding, 0.0);
  for (const double heading : {0.3, 0.785, 1.2, -2.5}) {
    EXPECT_NEAR(straight_run_drift(sliding, heading), at_zero, 1e-9) << heading;
  }
}

// The shipped mixed scenario turned by `angle` [rad] about the origin: the reference's start and
// heading and the robot's initial pose, over its first `duration` [s].
Scenario rotated_mixed(double angle, double duration, const std::string& effort) {
  const Pose2 initial{-0.3, -0.2, 0.0};  // mixed.yaml's initial_pose, its start is the origin
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const auto exact = [](double v) { return format_number(v); };
  return load_scenario(
      test::source_dir() / "scenarios/mixed.yaml",
      {{"duration", exact(duration)},
       {"trajectory.heading", exact(angle)},
       {"initial_pose", "[" + exact(c * initial.x - s * initial.y) + ", " +
                            exact(s * initial.x + c * initial.y) + ", " + exact(angle) + "]"},
       {"physics.wheel_effort", effort}});
}

// A run's poses turned back by -angle, into the unrotated scenario's frame.
std::vector<Pose2> run_in_scenario_frame(const Scenario& scenario, double angle) {
  BulletPlant plant(*scenario.model, scenario.physics, scenario.controller_geometry);
  const PlantRun run = run_plant(scenario, plant);
  EXPECT_FALSE(run.log.failure);
  std::vector<Pose2> poses;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  for (const LogRow& row : run.log.rows) {
    poses.push_back({c * row.pose.x + s * row.pose.y, -s * row.pose.x + c * row.pose.y,
                     wrap_angle(row.pose.theta - angle)});
  }
  return poses;
}

// Physics has no preferred direction on a flat floor, so a scenario turned about the origin must
// log the same path in its own frame. 12 s of the mixed path hold two sharp corners, where the
// wheels reverse and, with 2 N m motors, slide. Measured: 1e-14 m apart (world rows: 2 to 20 mm).
TEST(BulletContacts, ARotatedScenarioLogsTheSamePathInItsOwnFrame) {
  for (const std::string effort : {"1", "2"}) {
    const std::vector<Pose2> unrotated = run_in_scenario_frame(rotated_mixed(0.0, 12.0, effort), 0);
    for (const double angle : {0.3, 0.785, 1.2, 2.5, -2.0}) {
      const std::vector<Pose2> turned =
          run_in_scenario_frame(rotated_mixed(angle, 12.0, effort), angle);
      ASSERT_EQ(turned.size(), unrotated.size());
      double worst_position = 0.0;  // [m]
      double worst_heading = 0.0;   // [rad]
      for (std::size_t k = 0; k < turned.size(); ++k) {
        worst_position =
            std::max(worst_position, (turned[k].position() - unrotated[k].position()).norm());
        worst_heading =
            std::max(worst_heading, std::abs(wrap_angle(turned[k].theta - unrotated[k].theta)));
      }
      EXPECT_LT(worst_position, 1e-6) << effort << " N m, turned " << angle << " rad";
      EXPECT_LT(worst_heading, 1e-6) << effort << " N m, turned " << angle << " rad";
    }
  }
}

// The defaults' physics (1/240 s, 5 warm-started iterations) against a converged reference on
// the mixed path's first 20 s (two corners and the 0.8 m half circle): a 1 ms step with 100
// warm-started iterations, which 300 iterations move by less than 0.001 mm. Measured: 1.2 mm
// RMS over these 20 s (0.9 mm over the whole 40 s path); the bound is 5 mm.
TEST(BulletContacts, TheDefaultsStayWithinFiveMillimetresOfAConvergedRun) {
  const Scenario fast =
      load_scenario(test::source_dir() / "scenarios/mixed.yaml", {{"duration", "20"}});
  const Scenario converged = load_scenario(
      test::source_dir() / "scenarios/mixed.yaml",
      {{"duration", "20"}, {"physics.dt", "0.001"}, {"physics.solver_iterations", "100"}});
  const std::vector<Pose2> a = run_in_scenario_frame(fast, 0.0);
  const std::vector<Pose2> b = run_in_scenario_frame(converged, 0.0);
  ASSERT_EQ(a.size(), b.size());
  double sum_squares = 0.0;  // [m^2]
  for (std::size_t k = 0; k < a.size(); ++k) {
    sum_squares += (a[k].position() - b[k].position()).squaredNorm();
  }
  EXPECT_LT(std::sqrt(sum_squares / static_cast<double>(a.size())), 5e-3);
}

// [m], the axle's height over the ground once the shipped robot has settled at rest.
double resting_axle_height(const PhysicsParams& physics) {
  BulletPlant plant(test::shipped_robot(), physics, kShippedGeometry);
  plant.reset({0.0, 0.0, 0.0});
  plant.apply({0.0, 0.0});
  plant.advance(1.0);
  const std::vector<std::string> names = plant.extra_channel_names();
  std::vector<double> channels(names.size());
  plant.extra_channels(channels);
  return channels.at(
      static_cast<std::size_t>(std::find(names.begin(), names.end(), "z") - names.begin()));
}

// physics.contact_sink makes the ground a spring of stiffness W / sink under each contact, so
// a sphere wheel carrying F sinks F / k = sink F / W, with F as the moments share the weight
// (static_drive_wheel_load). A 1 mm sink makes it measurable against rigid contact.
TEST(BulletContacts, AWheelSinksInProportionToItsShareOfTheWeight) {
  PhysicsParams rigid;
  rigid.contact_sink = 0.0;
  PhysicsParams soft;
  soft.contact_sink = 1e-3;
  const RobotDescription& robot = test::shipped_robot();
  const double share =
      static_drive_wheel_load(robot, soft.gravity) / (robot.total_mass() * soft.gravity);
  EXPECT_NEAR(resting_axle_height(rigid) - resting_axle_height(soft), soft.contact_sink * share,
              0.01 * soft.contact_sink * share);
}

}  // namespace
}  // namespace wmr
