#include "paper/delayed_loop.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wmr {

Polynomial delayed_heading_polynomial(int samples, double feedforward, double heading_gain,
                                      double turn_ratio) {
  if (samples < 0) throw std::invalid_argument("a negative latency has no polynomial");
  const auto n = static_cast<std::size_t>(samples);
  Polynomial p(n + 3, 0.0);
  // z^n (z - 1)^2
  p[n] += 1.0;
  p[n + 1] -= 2.0;
  p[n + 2] += 1.0;
  const double g = turn_ratio, b = heading_gain, c = feedforward;
  // - g (b - c) (z - 1) - (g b c / 2) (z + 1)
  p[1] -= g * (b - c) + 0.5 * g * b * c;
  p[0] += g * (b - c) - 0.5 * g * b * c;
  return p;
}

std::vector<std::complex<double>> polynomial_roots(const Polynomial& polynomial) {
  if (polynomial.size() < 2 || polynomial.back() == 0.0) {
    throw std::invalid_argument("a polynomial's roots need a non-zero leading coefficient");
  }
  const auto degree = static_cast<Eigen::Index>(polynomial.size() - 1);
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(degree, degree);
  for (Eigen::Index i = 1; i < degree; ++i) companion(i, i - 1) = 1.0;
  for (Eigen::Index i = 0; i < degree; ++i) {
    companion(i, degree - 1) = -polynomial[static_cast<std::size_t>(i)] / polynomial.back();
  }
  const Eigen::VectorXcd values =
      Eigen::EigenSolver<Eigen::MatrixXd>(companion, false).eigenvalues();
  return {values.begin(), values.end()};
}

double root_radius(const Polynomial& polynomial) {
  double radius = 0.0;
  for (const std::complex<double>& root : polynomial_roots(polynomial)) {
    radius = std::max(radius, std::abs(root));
  }
  return radius;
}

DelayedLimit delayed_k_theta_limit(int samples, double speed, double distance, double dt,
                                   double turn_ratio) {
  if (!(distance > 0.0) || !(dt > 0.0)) {
    throw std::invalid_argument("the delayed loop needs a positive distance and period");
  }
  const double feedforward = speed * dt / distance;
  const auto converges = [&](double k_theta) {
    Polynomial p = delayed_heading_polynomial(samples, feedforward, k_theta * dt, turn_ratio);
    if (feedforward == 0.0) {
      // At rest P_n = (z - 1) (z^n (z - 1) - g b): the hitch root stays at 1 whatever the
      // gain, so the limit is the other factor's.
      p = Polynomial(static_cast<std::size_t>(samples) + 2, 0.0);
      p[0] = -turn_ratio * k_theta * dt;
      p[p.size() - 2] -= 1.0;
      p.back() += 1.0;
    }
    return root_radius(p) < 1.0;
  };
  // Any loop of this form leaves the unit circle before b = -4: at V = 0 the limit is
  // -2 sin(pi / (4 n + 2)) >= -2, and the pull moves it toward zero.
  constexpr int kGrid = 1000;
  const double step = 4.0 / dt / kGrid;  // [1/s]
  DelayedLimit limit{std::nan(""), false};
  double last_stable = 0.0;
  int k = 1;
  for (; k <= kGrid; ++k) {
    if (!converges(-step * k)) break;
    last_stable = -step * k;
  }
  if (k > kGrid) return limit;  // no limit within the grid
  double stable = last_stable, unstable = -step * k;
  while (stable - unstable > 1e-10) {
    const double middle = 0.5 * (stable + unstable);
    (converges(middle) ? stable : unstable) = middle;
  }
  limit.k_theta = 0.5 * (stable + unstable);
  for (++k; k <= kGrid && !limit.reenters; ++k) limit.reenters = converges(-step * k);
  return limit;
}

double delayed_recursion_limit(int samples, double dt) {
  return -2.0 * std::sin(std::numbers::pi / (4.0 * samples + 2.0)) / dt;
}

}  // namespace wmr
