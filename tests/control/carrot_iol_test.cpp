#include "control/controllers/carrot_iol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include "control/command_stage.hpp"
#include "core/diff_drive.hpp"
#include "plant/kinematic/kinematic_plant.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"
#include "trajectory/analytic.hpp"

namespace wmr {
namespace {

using std::numbers::pi;
using test::kShippedGeometry;

// A pose and a carrot placed at `distance` and bearing `heading_error` from it.
struct State {
  Pose2 pose;
  ReferenceSample reference;
};

State make_state(const Pose2& pose, double distance, double heading_error, const Vec2& velocity) {
  const double bearing = pose.theta + heading_error;
  return {pose,
          {pose.position() + distance * Vec2(std::cos(bearing), std::sin(bearing)), velocity}};
}

// One step of the paper's controller through the command stage, as the loop runs it.
ControlCommand paper_step(const CarrotIolParams& params, const State& s,
                          const std::optional<double>& max_wheel_speed = std::nullopt) {
  CommandStage stage({kShippedGeometry, params.rho, max_wheel_speed, {}}, 0.05);
  return stage.command(carrot_iol_decision(params, s.pose, s.reference), s.pose, s.reference);
}

// The command stage of the paper's robot with no limit.
CommandSettings unlimited(const CarrotIolParams& params) {
  return {kShippedGeometry, params.rho, {}, {}};
}

// The true error rates of the unicycle (docs/design.md, the exact form, with d), for a given twist.
Eigen::Vector2d true_error_rates(const State& s, const Twist& twist) {
  const CarrotErrors e = carrot_errors(s.pose, s.reference.position, 0.05);
  const Vec2 rv = s.reference.velocity;
  const double d = e.distance;
  return {(e.e_x * rv.x() + e.e_y * rv.y()) / d - std::cos(e.e_theta) * twist.linear,
          (e.e_x * rv.y() - e.e_y * rv.x()) / (d * d) + std::sin(e.e_theta) * twist.linear / d -
              twist.angular};
}

TEST(CarrotErrors, UsesAtan2AndWraps) {
  // The carrot lies at bearing 3.0 rad and the robot heads -3.0 rad: the raw difference is
  // 6.0 rad, which wraps to 6.0 - 2 pi.
  const Pose2 pose{0.0, 0.0, -3.0};
  const CarrotErrors e = carrot_errors(pose, 2.0 * Vec2(std::cos(3.0), std::sin(3.0)), 0.05);
  EXPECT_NEAR(e.e_theta, 6.0 - 2 * pi, 1e-14);
  EXPECT_NEAR(e.distance, 2.0, 1e-15);
  EXPECT_NEAR(e.e_l, 1.95, 1e-15);
}

TEST(CarrotIol, ClosedFormEqualsMatrixFormOnRandomStates) {
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const DerivativeForm form : {DerivativeForm::kExact, DerivativeForm::kPaper}) {
    CarrotIolParams params;
    params.derivative_form = form;
    params.k_l = -0.7;
    params.k_theta = -3.0;
    for (int i = 0; i < 2000; ++i) {
      // Away from both singularities: |e_theta| <= 1.3 rad keeps |cos| >= 0.27, and
      // d >= 0.2 m keeps e_l >= 0.15 m.
      const Pose2 pose{2 * unit(rng), 2 * unit(rng), pi * unit(rng)};
      const State s =
          make_state(pose, 1.6 + 1.4 * unit(rng), 1.3 * unit(rng), {unit(rng), unit(rng)});
      const ControlCommand closed = paper_step(params, s);
      const WheelSpeeds matrix =
          carrot_iol_matrix_form(params, kShippedGeometry, s.pose, s.reference);
      ASSERT_FALSE(closed.guard_cos || closed.guard_distance);
      const double scale = 1.0 + std::abs(matrix.right) + std::abs(matrix.left);
      EXPECT_NEAR(closed.wheels.right, matrix.right, 1e-11 * scale);
      EXPECT_NEAR(closed.wheels.left, matrix.left, 1e-11 * scale);
    }
  }
}

TEST(CarrotIol, ExactFormImposesLinearErrorDynamics) {
  // Applying the exact form's twist to the unicycle gives de/dt = K e, which is the whole
  // point of the linearisation.
  CarrotIolParams params;
  params.k_l = -0.4;
  params.k_theta = -2.5;
  const State s = make_state({0.3, -0.2, 0.4}, 1.2, 0.7, {0.2, -0.3});
  const ControlCommand c = paper_step(params, s);
  const Eigen::Vector2d rates = true_error_rates(s, c.twist);
  EXPECT_NEAR(rates.x(), params.k_l * c.errors.e_l, 1e-13);
  EXPECT_NEAR(rates.y(), params.k_theta * c.errors.e_theta, 1e-13);
}

TEST(CarrotIol, PaperFormDoesNotImposeTheLinearDynamics) {
  // With e_l in place of d (docs/design.md, the errata) the law cancels the wrong terms.
  CarrotIolParams params;
  params.derivative_form = DerivativeForm::kPaper;
  params.k_l = -0.4;
  params.k_theta = -2.5;
  const State s = make_state({0.3, -0.2, 0.4}, 1.2, 0.7, {0.2, -0.3});
  const ControlCommand c = paper_step(params, s);
  const Eigen::Vector2d rates = true_error_rates(s, c.twist);
  EXPECT_GT(std::abs(rates.x() - params.k_l * c.errors.e_l), 1e-3);
  EXPECT_GT(std::abs(rates.y() - params.k_theta * c.errors.e_theta), 1e-3);
}

TEST(CarrotIol, PaperAndExactFormsAgreeWhenRhoIsZero) {
  // rho = 0 makes e_l = d, so the two divisors coincide.
  CarrotIolParams exact;
  exact.rho = 0.0;
  CarrotIolParams paper = exact;
  paper.derivative_form = DerivativeForm::kPaper;
  const State s = make_state({1.0, 1.0, -0.5}, 0.8, -0.9, {0.4, 0.1});
  const ControlCommand a = paper_step(exact, s);
  const ControlCommand b = paper_step(paper, s);
  EXPECT_NEAR(a.wheels.right, b.wheels.right, 1e-12);
  EXPECT_NEAR(a.wheels.left, b.wheels.left, 1e-12);
}

TEST(CarrotIol, PaperFormBlowsUpAsTheLinearErrorVanishes) {
  // The paper's w has terms in 1/e_l^2, so shrinking e_l tenfold (2 cm -> 2 mm) should
  // scale it about a hundredfold; the exact form divides by d ~ rho and barely changes.
  auto turn_rate = [](DerivativeForm form, double e_l) {
    CarrotIolParams params;
    params.derivative_form = form;
    const State s = make_state({0.0, 0.0, 0.0}, params.rho + e_l, 0.3, {0.1, 0.25});
    return std::abs(paper_step(params, s).twist.angular);
  };
  EXPECT_GT(turn_rate(DerivativeForm::kPaper, 2e-3) / turn_rate(DerivativeForm::kPaper, 2e-2),
            50.0);
  const double exact_ratio =
      turn_rate(DerivativeForm::kExact, 2e-3) / turn_rate(DerivativeForm::kExact, 2e-2);
  EXPECT_NEAR(exact_ratio, 1.0, 0.5);
}

TEST(CarrotIol, CosineGuardActsWhenTheCarrotIsAbeam) {
  CarrotIolParams params;
  const State s = make_state({0.0, 0.0, 0.0}, 1.0, pi / 2, {0.3, 0.0});
  const ControlCommand c = paper_step(params, s);
  EXPECT_TRUE(c.guard_cos);
  EXPECT_FALSE(c.guard_distance);
  // v = (along - k_l e_l d) / (d * guard_min_cos); along = e_x * 0.3 = ~0 here.
  const double along = c.errors.e_x * 0.3;
  EXPECT_NEAR(c.twist.linear, (along - params.k_l * c.errors.e_l * 1.0) / (1.0 * 0.1), 1e-12);
}

TEST(CarrotIol, DistanceGuardActsWhenTheRobotSitsOnTheCarrot) {
  CarrotIolParams params;
  const State s{{1.0, 1.0, 0.2}, {{1.0, 1.0}, {0.3, 0.1}}};
  const ControlCommand c = paper_step(params, s);
  EXPECT_TRUE(c.guard_distance);
  EXPECT_TRUE(std::isfinite(c.wheels.right));
  EXPECT_TRUE(std::isfinite(c.wheels.left));
}

TEST(LimitWheelSpeeds, KeepsTheCurvatureOfTheCommand) {
  CarrotIolParams params;
  const State s = make_state({0.0, 0.0, 0.0}, 3.0, 0.6, {1.5, 0.5});
  const ControlCommand free = paper_step(params, s);
  const ControlCommand limited = paper_step(params, s, 5.0);
  ASSERT_TRUE(limited.limited());
  EXPECT_DOUBLE_EQ(std::max(std::abs(limited.wheels.right), std::abs(limited.wheels.left)), 5.0);
  EXPECT_NEAR(limited.twist.angular / limited.twist.linear, free.twist.angular / free.twist.linear,
              1e-12);
  EXPECT_NEAR(limited.twist.linear, free.twist.linear * limited.limit_scale, 1e-12);
}

// With a tiny controller period the zero-order hold is nearly continuous, so the errors
// must follow e0 exp(K t). The hold's error per unit time is O(dt), here about 1e-4 of e.
TEST(CarrotIolClosedLoop, TinyStepFollowsTheExponential) {
  CarrotIolParams params;
  params.k_l = -0.5;
  params.k_theta = -2.0;
  constexpr double kDt = 1e-4;  // [s]
  CarrotIolController controller(params);
  const LineTrajectory line({{1.0, 0.5}, {0.2, 0.1}});
  KinematicPlant plant(kShippedGeometry);
  const RunLog log =
      simulate(line, controller, unlimited(params), plant, {0.0, 0.0, -0.2}, {3.0, kDt});
  const double e_l0 = log.rows.front().command.errors.e_l;
  const double e_theta0 = log.rows.front().command.errors.e_theta;
  ASSERT_GT(std::abs(e_theta0), 0.5);
  for (std::size_t k = 0; k < log.rows.size(); k += 500) {
    const LogRow& row = log.rows[k];
    EXPECT_NEAR(row.command.errors.e_l, e_l0 * std::exp(params.k_l * row.t), 2e-4) << row.t;
    EXPECT_NEAR(row.command.errors.e_theta, e_theta0 * std::exp(params.k_theta * row.t), 2e-4)
        << row.t;
  }
}

// Facing a resting carrot, the controller drives straight at it with v = -k_l e_l, so one
// held step gives e_l' = e_l (1 + k_l dt) exactly: Euler's map, not exp(k_l dt).
TEST(CarrotIolClosedLoop, OneStepRatioOfTheLinearErrorIsOnePlusKdt) {
  CarrotIolParams params;
  params.k_l = -4.0;
  CarrotIolController controller(params);
  const LineTrajectory resting({{2.0, 0.0}, {0.0, 0.0}});
  KinematicPlant plant(kShippedGeometry);
  const RunLog log =
      simulate(resting, controller, unlimited(params), plant, {0.0, 0.0, 0.0}, {0.05, 0.05});
  ASSERT_EQ(log.rows.size(), 2u);
  EXPECT_NEAR(log.rows[1].command.errors.e_l / log.rows[0].command.errors.e_l,
              1.0 + params.k_l * 0.05, 1e-12);
}

// At e_l = 0 with a resting carrot the robot only turns, w = -k_theta e_theta, so one step
// gives e_theta' = e_theta (1 + k_theta dt). At k_theta = -35 that is -0.75: the error
// changes sign every step, the paper's "chattering".
TEST(CarrotIolClosedLoop, OneStepRatioOfTheHeadingErrorIsOnePlusKdt) {
  for (const double k_theta : {-10.0, -35.0}) {
    CarrotIolParams params;
    params.k_theta = k_theta;
    CarrotIolController controller(params);
    const State s = make_state({0.0, 0.0, 0.0}, params.rho, 0.4, {0.0, 0.0});
    const LineTrajectory resting({s.reference.position, {0.0, 0.0}});
    KinematicPlant plant(kShippedGeometry);
    const RunLog log =
        simulate(resting, controller, unlimited(params), plant, s.pose, {0.15, 0.05});
    for (std::size_t k = 0; k + 1 < log.rows.size(); ++k) {
      EXPECT_NEAR(log.rows[k + 1].command.errors.e_theta / log.rows[k].command.errors.e_theta,
                  1.0 + k_theta * 0.05, 1e-9)
          << "k_theta=" << k_theta << " step " << k;
    }
  }
}

}  // namespace
}  // namespace wmr
