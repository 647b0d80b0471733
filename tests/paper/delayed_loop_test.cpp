#include "paper/delayed_loop.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "paper/sampled_data.hpp"
#include "paper/stability_limit.hpp"

namespace wmr {
namespace {

// The smallest distance from `root` to any of `values`.
double nearest(std::complex<double> root, const Eigen::VectorXcd& values) {
  double best = INFINITY;
  for (const std::complex<double>& v : values) best = std::min(best, std::abs(v - root));
  return best;
}

// The loop built state by state, not from P_n: the plant's held step on (s, phi) at the true
// distance d, and a controller that computes its turn from the pose of n steps before and the
// carrot of now (distance D = d + V n dt, hitch angle d/D times the true one), kept in a shift
// register of the last n + 1 states. Its eigenvalues are P_n's roots and n zeros.
Eigen::MatrixXd delayed_loop_matrix(int samples, double speed, double measured_distance, double dt,
                                    double k_theta, double turn_ratio) {
  const double true_distance = measured_distance - speed * samples * dt;
  const double a = speed * dt / true_distance;
  const double c = speed * dt / measured_distance;
  const double b = k_theta * dt;
  Eigen::Matrix2d plant;
  plant << 1.0, 0.0, a, 1.0;
  const Eigen::Vector2d turn_input(-turn_ratio, -turn_ratio * a / 2.0);
  const Eigen::RowVector2d law(c - b, -b * true_distance / measured_distance);
  const int n = samples;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(2 * (n + 1), 2 * (n + 1));
  m.block<2, 2>(0, 0) = plant;
  m.block<2, 2>(0, 2 * n) += turn_input * law;  // the command acts on the oldest state
  for (int i = 1; i <= n; ++i) m.block<2, 2>(2 * i, 2 * (i - 1)) = Eigen::Matrix2d::Identity();
  return m;
}

// Without latency P_0 is the characteristic polynomial of the held step's 2x2 map, whose
// eigenvalues sampled_data computes from its trace and determinant.
TEST(DelayedLoop, WithoutLatencyItsRootsAreTheHeldStepsEigenvalues) {
  for (const double a : {0.1, 0.25, 0.8}) {
    for (const double b : {-0.3, -1.2, -1.9, -2.5}) {
      const auto expected = heading_hitch_eigenvalues({a, a, b, 0.0});
      const auto roots = polynomial_roots(delayed_heading_polynomial(0, a, b));
      ASSERT_EQ(roots.size(), 2u);
      for (const std::complex<double>& e : expected) {
        const double gap = std::min(std::abs(roots[0] - e), std::abs(roots[1] - e));
        EXPECT_LT(gap, 1e-12) << "a=" << a << " b=" << b;
      }
    }
  }
}

// With latency, P_n's roots are the eigenvalues of the loop built state by state, with the
// true distance rho - V n dt that the derivation eliminates, and a turn ratio.
TEST(DelayedLoop, ItsRootsAreTheEigenvaluesOfTheLoopBuiltStateByState) {
  for (const int n : {1, 2, 3}) {
    for (const double k_theta : {-3.0, -8.0, -14.0}) {
      for (const double g : {1.0, 0.98}) {
        const double speed = 0.25, rho = 0.05, dt = 0.05;
        const Eigen::VectorXcd values =
            Eigen::EigenSolver<Eigen::MatrixXd>(delayed_loop_matrix(n, speed, rho, dt, k_theta, g),
                                                false)
                .eigenvalues();
        const auto roots =
            polynomial_roots(delayed_heading_polynomial(n, speed * dt / rho, k_theta * dt, g));
        ASSERT_EQ(roots.size(), static_cast<std::size_t>(n + 2));
        for (const std::complex<double>& root : roots) {
          // A root repeated with the n zeros of the register is found only to the square
          // root of the precision; none is here.
          EXPECT_LT(nearest(root, values), 1e-9) << "n=" << n << " k=" << k_theta << " g=" << g;
        }
      }
    }
  }
}

// The limits against closed forms: Jury's -2/dt + V/D without latency; at rest (V = 0) the
// heading recursion's -2 sin(pi / (4 n + 2)) / dt, which is -1/dt at n = 1 (z^2 - z - b).
TEST(DelayedLoop, ItsLimitsAreTheClosedFormsWhereThereAreOnes) {
  for (const double dt : {0.1, 0.05, 0.025}) {
    for (const double speed : {0.15, 0.4}) {
      const DelayedLimit limit = delayed_k_theta_limit(0, speed, 0.05, dt);
      EXPECT_NEAR(limit.k_theta, -2.0 / dt + speed / 0.05, 1e-8) << "dt=" << dt;
      EXPECT_FALSE(limit.reenters);
    }
    EXPECT_NEAR(delayed_k_theta_limit(1, 0.0, 0.05, dt).k_theta, -1.0 / dt, 1e-8);
    for (const int n : {0, 1, 2, 3}) {
      EXPECT_NEAR(delayed_k_theta_limit(n, 0.0, 0.05, dt).k_theta,
                  -2.0 * std::sin(std::numbers::pi / (4.0 * n + 2.0)) / dt, 1e-8)
          << "n=" << n;
    }
  }
  // A track width believed 2 % too wide makes the robot turn 1.02 times as fast as asked: at
  // rest that scales the gain, so the limit moves by 1/1.02.
  EXPECT_NEAR(delayed_k_theta_limit(2, 0.0, 0.05, 0.05, 1.02).k_theta,
              delayed_recursion_limit(2, 0.05) / 1.02, 1e-8);
}

// Where no equilibrium exists (V n dt >= D: R would sit on the carrot) the limit is refused;
// where no gain converges (the pull V/D past 2/dt) it is NaN, not a gain near 0.
TEST(DelayedLoop, ItRefusesALoopWithoutAnEquilibriumAndHasNoLimitWhereNothingConverges) {
  EXPECT_THROW(delayed_k_theta_limit(2, 0.25, 0.05, 0.1), std::invalid_argument);
  EXPECT_THROW(lagged_k_theta_limit(2, 0.25, 0.05, 0.1, 0.002), std::invalid_argument);
  EXPECT_TRUE(std::isnan(delayed_k_theta_limit(0, 0.25, 0.005, 0.05).k_theta));  // V/D = 50
  // A lag of 0.27 dt puts the limit at rest near -4.1/dt, past a grid that stopped at -4/dt.
  const double dt = 0.05, tau = 0.27 * dt, q = std::exp(-dt / tau);
  const double lagged = lagged_k_theta_limit(0, 0.0, 0.05, dt, tau).k_theta;
  EXPECT_LT(lagged, -4.0 / dt);
  // There a complex pair leaves the unit circle before the real root reaches -1.
  EXPECT_GT(lagged, -2.0 * (1.0 + q) / (dt * (1.0 + q) - 2.0 * tau * (1.0 - q)));
}

// The referee's figures for the report's setting (V = 0.25 m/s, dt = 0.05 s, D = rho = 0.05 m):
// one sample of latency moves the limit from -35 to -12.64, two to -5.32.
TEST(DelayedLoop, OneAndTwoSamplesOfLatencyGiveTheRefereesLimits) {
  EXPECT_NEAR(delayed_k_theta_limit(0, 0.25, 0.05, 0.05).k_theta, -35.0, 1e-8);
  EXPECT_NEAR(delayed_k_theta_limit(1, 0.25, 0.05, 0.05).k_theta, -12.64, 0.005);
  EXPECT_NEAR(delayed_k_theta_limit(2, 0.25, 0.05, 0.05).k_theta, -5.32, 0.005);
  // Each is below the bound at rest (the pull shrinks the range).
  EXPECT_GT(delayed_k_theta_limit(1, 0.25, 0.05, 0.05).k_theta, delayed_recursion_limit(1, 0.05));
  EXPECT_GT(delayed_k_theta_limit(2, 0.25, 0.05, 0.05).k_theta, delayed_recursion_limit(2, 0.05));
}

// The simulator with its pose fed back n samples late (SensedPlant) on a straight carrot from
// a 1 nrad heading error: bisected to 0.01 1/s, its bracket holds P_n's limit (the midpoint
// within half of that, and 1e-3 1/s of linearisation error), for n = 0, 1, 2 at
// two speeds and two periods, and the verdict changes once in the bracket.
TEST(DelayedLoop, TheSimulatorsLimitWithLatencyIsPnsLimit) {
  CarrotIolParams params;  // rho = 0.05 m
  params.k_l = -0.1;
  for (const int n : {0, 1, 2}) {
    for (const double speed : {0.15, 0.25}) {
      for (const double dt : {0.1, 0.05}) {
        // At 0.25 m/s, n = 2 and dt = 0.1 s R would sit on the carrot: no equilibrium.
        if (speed * n * dt >= params.rho) continue;
        const StraightCarrot setting{.speed = speed,
                                     .dt = dt,
                                     .duration = kStraightCarrotSteps * dt,
                                     .e_theta0 = 1e-9,
                                     .latency = n};
        const StabilityBracket bracket = straight_carrot_limit(params, 30.0, setting, 0.01);
        const double analytic = delayed_k_theta_limit(n, speed, params.rho, dt).k_theta;
        ASSERT_TRUE(bracket.valid) << "n=" << n;
        EXPECT_TRUE(bracket.monotone) << "n=" << n;
        EXPECT_NEAR(bracket.midpoint(), analytic, 0.006)
            << "n=" << n << " V=" << speed << " dt=" << dt;
      }
    }
  }
}

// Without a lag the lagged loop, built state by state with the true distance kept, has P_n's
// limit (a second computation of the same number); at rest and without delay its limit is the
// closed form of Jury's test on (e, omega): -2 (1 + q) / (dt (1 + q) - 2 tau (1 - q)).
TEST(LaggedLoop, ItsLimitIsPnsWithoutALagAndTheClosedFormAtRest) {
  for (const int n : {0, 1, 2}) {
    for (const double speed : {0.15, 0.25}) {
      EXPECT_NEAR(lagged_k_theta_limit(n, speed, 0.05, 0.05, 0.0).k_theta,
                  delayed_k_theta_limit(n, speed, 0.05, 0.05).k_theta, 1e-8)
          << "n=" << n << " V=" << speed;
    }
  }
  // (For a lag past about dt / 4 a complex pair leaves the unit circle first, and the closed
  // form, where the real root reaches -1, no longer is the limit.)
  for (const double tau : {0.002, 0.01}) {
    const double dt = 0.05, q = std::exp(-dt / tau);
    EXPECT_NEAR(lagged_k_theta_limit(0, 0.0, 0.05, dt, tau).k_theta,
                -2.0 * (1.0 + q) / (dt * (1.0 + q) - 2.0 * tau * (1.0 - q)), 1e-8)
        << "tau=" << tau;
  }
}

// The kinematic plant with a wheel lag (robot.motor_time_constant) on a straight carrot: its
// bisected limit holds the lagged loop's, with and without a sample of latency.
TEST(LaggedLoop, TheSimulatorsLimitWithAWheelLagIsTheLaggedLoops) {
  CarrotIolParams params;  // rho = 0.05 m
  params.k_l = -0.1;
  for (const int n : {0, 1}) {
    for (const double tau : {0.002, 0.01}) {
      constexpr double dt = 0.05, speed = 0.25;
      const StraightCarrot setting{.speed = speed,
                                   .dt = dt,
                                   .duration = kStraightCarrotSteps * dt,
                                   .e_theta0 = 1e-9,
                                   .latency = n,
                                   .motor_time_constant = tau};
      const StabilityBracket bracket = straight_carrot_limit(params, 30.0, setting, 0.01);
      const double analytic = lagged_k_theta_limit(n, speed, params.rho, dt, tau).k_theta;
      ASSERT_TRUE(bracket.valid);
      EXPECT_TRUE(bracket.monotone) << "n=" << n << " tau=" << tau;
      EXPECT_NEAR(bracket.midpoint(), analytic, 0.006) << "n=" << n << " tau=" << tau;
    }
  }
}

}  // namespace
}  // namespace wmr
