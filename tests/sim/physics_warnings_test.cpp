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

// A run of 200 rows 0.05 s apart (10 s) at 0.25 m/s. Its left wheel slides at 0.3 m/s on rows
// 40 to 49 (0.5 s from t = 2 s, peaking at 0.45 on row 45) and at 0.1 m/s on rows 100 to 105
// (0.3 s); its right wheel at 0.15 m/s on rows 150 to 153, 0.2 s, too short to count. The mean
// slip stays under its share: (9 x 0.3 + 0.45 + 6 x 0.1 + 4 x 0.15) / 200 = 0.022 m/s, 8.7 %.
TEST(PhysicsWarnings, TheLongestSlideIsNamedWithWhenAndHowMuch) {
  PlantRun run = physics_run(200, 0.0, 0.0, 0.25, 0.0);
  for (std::size_t i = 0; i < 200; ++i) run.log.rows[i].t = 0.05 * static_cast<double>(i);
  const auto set = [&](std::size_t row, std::size_t column, double slip) {
    run.log.extras[row * 4 + column] = slip;
  };
  for (std::size_t i = 40; i < 50; ++i) set(i, 1, i == 45 ? -0.45 : 0.3);
  for (std::size_t i = 100; i < 106; ++i) set(i, 1, 0.1);
  for (std::size_t i = 150; i < 154; ++i) set(i, 0, 0.15);
  const auto warnings = physics_warnings(run);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "the left wheel slid faster than 0.05 m/s for 0.50 s from t = 2.00 s, up to 0.450 "
            "m/s (the longest of 2 such slides of the two wheels, 0.80 s in all, added over both); "
            "the controller assumes rolling without slip");
  // The same slides, cut to four rows each (0.2 s): none lasts the 0.25 s.
  for (std::size_t i = 44; i < 50; ++i) set(i, 1, 0.0);
  for (std::size_t i = 104; i < 106; ++i) set(i, 1, 0.0);
  EXPECT_TRUE(physics_warnings(run).empty());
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
