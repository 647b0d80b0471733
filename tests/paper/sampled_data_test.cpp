#include "paper/sampled_data.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control/controllers/carrot_iol.hpp"
#include "paper/claims.hpp"
#include "plant/kinematic/kinematic_plant.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"
#include "trajectory/analytic.hpp"

namespace wmr {
namespace {

using test::kShippedGeometry;

// The errors (e_l, e_theta, phi) after one held step of the simulator from the errors `start`,
// with the carrot at the origin moving east at `speed`.
Eigen::Vector3d simulated_step(const CarrotIolParams& params, double speed, double dt,
                               const Eigen::Vector3d& start) {
  const double distance = params.rho + start.x();
  const double bearing = start.z();  // the hitch angle is the bearing of C from R here
  const Pose2 pose{-distance * std::cos(bearing), -distance * std::sin(bearing),
                   bearing - start.y()};
  CarrotIolController controller(params);
  KinematicPlant plant(kShippedGeometry);
  const LineTrajectory carrot({{0.0, 0.0}, {speed, 0.0}});
  const RunLog log =
      simulate(carrot, controller, {kShippedGeometry, params.rho, {}, {}}, plant, pose, {dt, dt});
  const LogRow& row = log.rows.at(1);
  return {row.command.errors.e_l, row.command.errors.e_theta, hitch_angle(row)};
}

// The central-difference Jacobian of the simulator's step about `at`.
Eigen::Matrix3d simulated_jacobian(const CarrotIolParams& params, double speed, double dt,
                                   const Eigen::Vector3d& at) {
  constexpr double kStep = 1e-6;
  Eigen::Matrix3d jacobian;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d h = kStep * Eigen::Vector3d::Unit(i);
    jacobian.col(i) =
        (simulated_step(params, speed, dt, at + h) - simulated_step(params, speed, dt, at - h)) /
        (2.0 * kStep);
  }
  return jacobian;
}

// The linearised held-step map is the simulator's own: its Jacobian at the pulled equilibrium,
// over speeds, periods and gains on both sides of the limit.
TEST(SampledData, HeldStepMapIsTheSimulatorsJacobian) {
  for (const double speed : {0.15, 0.4}) {
    for (const double dt : {0.1, 0.025}) {
      for (const double k_theta : {-5.0, -60.0}) {
        CarrotIolParams params;
        params.k_theta = k_theta;
        params.k_l = -3.0;
        const Eigen::Matrix3d expected =
            held_step_map(exact_form_step(speed, params.rho, dt, params.k_theta, params.k_l));
        const Eigen::Matrix3d measured =
            simulated_jacobian(params, speed, dt, Eigen::Vector3d::Zero());
        EXPECT_LT((expected - measured).cwiseAbs().maxCoeff(), 1e-6)
            << "V=" << speed << " dt=" << dt << " k_theta=" << k_theta << "\nexpected\n"
            << expected << "\nmeasured\n"
            << measured;
      }
    }
  }
}

// With k_l = 0 the paper's form holds e_l where it is, so any e_l is an equilibrium; its
// Jacobian there has the feedforward rate V d / e_l^2 in place of V / d.
TEST(SampledData, PaperFormMapIsTheSimulatorsJacobian) {
  CarrotIolParams params;
  params.derivative_form = DerivativeForm::kPaper;
  params.k_l = 0.0;
  params.k_theta = -10.0;
  const double e_l = 0.03;  // [m]
  const double speed = 0.25;
  const double dt = 0.05;
  const Eigen::Matrix3d expected =
      held_step_map(paper_form_step(speed, params.rho + e_l, e_l, dt, params.k_theta, params.k_l));
  const Eigen::Matrix3d measured = simulated_jacobian(params, speed, dt, {e_l, 0.0, 0.0});
  EXPECT_LT((expected - measured).cwiseAbs().maxCoeff(), 1e-6) << expected << "\n" << measured;
}

// Jury's test against the eigenvalues themselves, on a grid of (a, b): the spectral radius is
// below 1 exactly where a - 2 < b < 0.
TEST(SampledData, JuryBoundsMatchTheEigenvalues) {
  int checked = 0;
  for (double a = 0.01; a < 1.5; a += 0.07) {
    for (double b = -2.5; b < 0.3; b += 0.013) {
      const HeldStep step{a, a, b, 0.0};
      const double radius = heading_hitch_spectral_radius(step);
      if (std::abs(radius - 1.0) < 1e-9) continue;  // on the boundary itself
      EXPECT_EQ(jury_stable(step), radius < 1.0) << "a=" << a << " b=" << b;
      ++checked;
    }
  }
  EXPECT_GT(checked, 4000);
}

// On the boundary b = a - 2 one eigenvalue is -1 (the alternating mode), the other
// 1 - a + a^2/2; at a = 0 (a resting carrot) the eigenvalues are 1 + b and 1 (phi neutral).
TEST(SampledData, EigenvaluesOnTheBoundaryAndAtRest) {
  const double a = 0.25;
  const auto boundary = heading_hitch_eigenvalues({a, a, a - 2.0, 0.0});
  const double low = std::min(boundary[0].real(), boundary[1].real());
  const double high = std::max(boundary[0].real(), boundary[1].real());
  EXPECT_NEAR(low, -1.0, 1e-12);
  EXPECT_NEAR(high, 1.0 - a + a * a / 2.0, 1e-12);
  const auto rest = heading_hitch_eigenvalues({0.0, 0.0, -0.75, 0.0});
  EXPECT_NEAR(std::min(rest[0].real(), rest[1].real()), 0.25, 1e-12);
  EXPECT_NEAR(std::max(rest[0].real(), rest[1].real()), 1.0, 1e-12);
  const GainBounds bounds = held_step_gain_bounds(0.25, 0.05, 0.05);
  EXPECT_DOUBLE_EQ(bounds.k_theta_lower, -35.0);
  EXPECT_DOUBLE_EQ(bounds.k_l_lower, -40.0);
}

// The paper's form: the limit e_l is where the effective gain reaches -2/dt + V/d, and the
// closed-form time and its inverse agree.
TEST(SampledData, PaperFormLimitAndClosedForm) {
  const double rho = 0.05, speed = 0.25, dt = 0.05, k_theta = -10.0;
  const double e_l = paper_form_limit_e_l(k_theta, speed, rho, dt);
  const double distance = rho + e_l;
  EXPECT_NEAR(paper_form_effective_heading_gain(k_theta, speed, distance, e_l),
              -2.0 / dt + speed / distance, 1e-9);
  EXPECT_FALSE(jury_stable(paper_form_step(speed, distance, 0.99 * e_l, dt, k_theta, 0.0)));
  EXPECT_TRUE(jury_stable(paper_form_step(speed, distance, 1.01 * e_l, dt, k_theta, 0.0)));
  const double t = paper_form_time_to(0.3, 0.02, rho, -0.5);
  EXPECT_NEAR(paper_form_e_l_at(t, 0.3, rho, -0.5), 0.02, 1e-12);
}

// The paper's form makes the true distance obey de_l/dt = k_l e_l^2 / d exactly (the carrot's
// feedforward cancels, whatever its path): e_l falls algebraically, not as exp(k_l t). The
// simulator at a small dt follows the closed-form solution of that ODE, on a straight carrot and
// on a circling one, and is far from the exponential.
TEST(SampledData, PaperFormDistanceFollowsItsAlgebraicLaw) {
  CarrotIolParams params;
  params.derivative_form = DerivativeForm::kPaper;
  params.k_l = -0.5;
  params.k_theta = -2.0;
  const double dt = 1e-3;   // [s]: the continuous-time limit, 2/dt far past the gains
  const double e_l0 = 0.3;  // [m]
  const LineTrajectory line({{0.0, 0.0}, {0.25, 0.0}});
  const CircleTrajectory circle({{0.0, 0.0}, 1.0, 0.25, 0.0});
  struct Case {
    const Trajectory* carrot;
    Pose2 start;
  };
  // Behind the line's carrot on its path; off the circle's, at a heading error of 0.3 rad.
  const std::vector<Case> cases{{&line, {-params.rho - e_l0, 0.0, 0.0}},
                                {&circle, {1.0 - 0.2, -0.28, 1.4}}};
  for (const Case& c : cases) {
    CarrotIolController controller(params);
    KinematicPlant plant(kShippedGeometry);
    const RunLog log = simulate(*c.carrot, controller, {kShippedGeometry, params.rho, {}, {}},
                                plant, c.start, {5.0, dt});
    const double start = log.rows.front().command.errors.e_l;
    ASSERT_GT(start, 0.1);
    for (std::size_t k = 500; k < log.rows.size(); k += 500) {
      const LogRow& row = log.rows[k];
      const double law = paper_form_e_l_at(row.t, start, params.rho, params.k_l);
      EXPECT_NEAR(row.command.errors.e_l, law, 2e-3 * law) << "t=" << row.t;
    }
    // At 5 s the exponential has fallen to half of what the algebraic law keeps.
    const LogRow& last = log.rows.back();
    EXPECT_LT(start * std::exp(params.k_l * last.t), 0.6 * last.command.errors.e_l);
  }
}

}  // namespace
}  // namespace wmr
