#include "sim/physics_warnings.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wmr {
namespace {

// A physics run of `rows` rows whose channels hold the same values on every row.
PlantRun physics_run(std::size_t rows, double slip_r, double slip_l, double speed,
                     double saturation) {
  PlantRun run;
  run.log.plant = "bullet";
  run.log.extra_names = {"slip_r", "slip_l", "chassis_speed", "torque_saturation"};
  run.log.rows.resize(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    run.log.extras.insert(run.log.extras.end(), {slip_r, slip_l, speed, saturation});
  }
  run.metrics.max_cross_track_settled = 0.01;
  return run;
}

TEST(PhysicsWarnings, ARunWithinItsAssumptionsHasNone) {
  // Slip 0.04 of 0.25 m/s is 16 %, under 20 %; motors at their limit 40 % of the time.
  EXPECT_TRUE(physics_warnings(physics_run(10, 0.04, -0.01, 0.25, 0.4)).empty());
}

TEST(PhysicsWarnings, SlipOverItsShareOfTheSpeedIsNamed) {
  // The larger wheel's slip counts: |-0.06| of 0.25 m/s is 24 %.
  const auto warnings = physics_warnings(physics_run(10, 0.01, -0.06, 0.25, 0.0));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("mean slip 0.060 m/s is 24 % of the mean chassis speed 0.250 m/s"),
            std::string::npos)
      << warnings[0];
}

TEST(PhysicsWarnings, ARobotAtRestIsMeasuredAgainstTheSpeedFloor) {
  // No speed at all: the floor of 0.01 m/s; a slip of 0.001 m/s is 10 % of it.
  EXPECT_TRUE(physics_warnings(physics_run(5, 0.001, 0.0, 0.0, 0.0)).empty());
  EXPECT_EQ(physics_warnings(physics_run(5, 0.003, 0.0, 0.0, 0.0)).size(), 1u);
}

TEST(PhysicsWarnings, SaturatedMotorsAndAnOffPathRobotAreNamed) {
  PlantRun run = physics_run(4, 0.0, 0.0, 0.25, 0.75);
  run.metrics.max_cross_track_settled = 0.8;
  const auto warnings = physics_warnings(run);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("torque limit in 75 % of the physics steps (over 50 %)"),
            std::string::npos)
      << warnings[0];
  EXPECT_NE(warnings[1].find("up to 0.80 m off the path after the transient (over 0.5 m)"),
            std::string::npos)
      << warnings[1];
}

TEST(PhysicsWarnings, AKinematicRunCanOnlyBeOffItsPath) {
  PlantRun run;
  run.log.plant = "kinematic";
  run.log.rows.resize(3);
  run.metrics.max_cross_track_settled = 0.2;
  EXPECT_TRUE(physics_warnings(run).empty());
  run.metrics.max_cross_track_settled = std::nan("");  // no settled rows
  EXPECT_TRUE(physics_warnings(run).empty());
  run.metrics.max_cross_track_settled = 0.6;
  EXPECT_EQ(physics_warnings(run).size(), 1u);
}

}  // namespace
}  // namespace wmr
