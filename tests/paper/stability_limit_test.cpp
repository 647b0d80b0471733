#include "paper/stability_limit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "paper/sampled_data.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

// The bisection's k_theta [1/s] for a straight carrot: stable at -1, unstable past -2.5/dt.
StabilityBracket straight_line_limit(double speed, double dt) {
  constexpr double kDuration = 6.0;       // [s]
  constexpr double kSettledFrom = 2.0;    // [s]
  constexpr double kHeadingError = 0.01;  // [rad], small: the linear map's regime
  const auto unstable_at = [&](double k_theta) {
    CarrotIolParams params;
    params.k_theta = k_theta;
    params.k_l = -1.0;
    const RunLog log = straight_carrot_run(
        params, 30.0, {.speed = speed, .dt = dt, .duration = kDuration, .e_theta0 = kHeadingError});
    return read_stability(log, kSettledFrom).unstable();
  };
  return bisect_stability_limit(unstable_at, -1.0, -2.5 / dt, 0.1, 40);
}

// The held step's analytic limit -2/dt + V/d (d = rho, where the straight carrot's run stays)
// agrees with the simulator's bisection to within the bisection's 0.1 plus a model error of
// 0.05 1/s (the linearisation's: the amplitude 0.01 rad changes d and the feedforward at
// second order), at two speeds and two periods.
TEST(StabilityLimit, BisectionOnTheSimulatorFindsTheAnalyticLimit) {
  const double rho = CarrotIolParams{}.rho;
  for (const double speed : {0.15, 0.4}) {
    for (const double dt : {0.05, 0.025}) {
      const StabilityBracket bracket = straight_line_limit(speed, dt);
      ASSERT_TRUE(bracket.valid) << "V=" << speed << " dt=" << dt;
      EXPECT_LE(std::abs(bracket.stable - bracket.unstable), 0.1);
      const double analytic = -2.0 / dt + speed / rho;
      EXPECT_NEAR(bracket.midpoint(), analytic, 0.1 + 0.05) << "V=" << speed << " dt=" << dt;
      // The resting carrot's -2/dt is off by V/d, far more than the tolerance.
      EXPECT_GT(std::abs(bracket.midpoint() - (-2.0 / dt)), 2.0);
    }
  }
}

// A run past the limit reads as unstable, and its oscillation is held by the wheel limit, not
// by the cos e_theta guard.
TEST(StabilityLimit, PastTheLimitTheWheelLimitHoldsTheOscillation) {
  CarrotIolParams params;
  params.k_theta = -45.0;  // past -2/0.05 + 0.25/0.05 = -35
  const RunLog log = straight_carrot_run(
      params, 30.0, {.speed = 0.25, .dt = 0.05, .duration = 6.0, .e_theta0 = 0.01});
  const StabilityReading reading = read_stability(log, 2.0);
  EXPECT_TRUE(reading.unstable());
  EXPECT_GT(reading.limited_share, 0.5);
  EXPECT_EQ(reading.guard_share, 0.0);
  params.k_theta = -25.0;
  EXPECT_FALSE(read_stability(straight_carrot_run(
                                  params, 30.0,
                                  {.speed = 0.25, .dt = 0.05, .duration = 6.0, .e_theta0 = 0.01}),
                              2.0)
                   .unstable());
}

// The bisection keeps its bound on iterations and refuses a bracket whose ends are not what
// they claim.
TEST(StabilityLimit, BisectionIsBoundedAndChecksItsEnds) {
  int calls = 0;
  const auto step_at_minus_pi = [&](double k) {
    ++calls;
    return k < -3.14159;
  };
  const StabilityBracket b = bisect_stability_limit(step_at_minus_pi, 0.0, -10.0, 1e-30, 25);
  EXPECT_TRUE(b.valid);
  EXPECT_EQ(b.iterations, 25);
  EXPECT_EQ(calls, 27);
  EXPECT_NEAR(b.midpoint(), -3.14159, 1e-6);
  EXPECT_FALSE(bisect_stability_limit(step_at_minus_pi, -5.0, -10.0, 0.1, 25).valid);
}

// The corner peaks of e_theta on the mixed path are the held step's: of order dt, so halving
// dt from 0.05 to 0.025 s about halves them. The continuous-time loop has e_theta' = k e_theta
// through the corners, and no peak at all.
TEST(StabilityLimit, CornerPeaksHalveWithTheControllerPeriod) {
  const Scenario mixed = load_scenario(test::source_dir() / "scenarios/mixed.yaml");
  const double ratio = corner_peak_ratio_on_halving(mixed, 0.05);
  EXPECT_GE(ratio, 0.4);
  EXPECT_LE(ratio, 0.6);
}

}  // namespace
}  // namespace wmr
