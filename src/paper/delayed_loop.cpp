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

namespace {

// The pulled equilibrium exists: a positive measured distance and period, and R still behind
// the carrot once the latency's V n dt is taken off.
void check_loop(int samples, double speed, double distance, double dt) {
  if (!(distance > 0.0) || !(dt > 0.0) || samples < 0) {
    throw std::invalid_argument("the delayed loop needs a positive distance and period");
  }
  if (!(speed * samples * dt < distance)) {
    throw std::invalid_argument("no equilibrium: with this latency R would sit on the carrot");
  }
}

// The first gain below 0 at which `converges` turns false, on a grid of 2000 gains over
// (0, -8/(g dt)], bisected to 1e-10 1/s; and whether a gain past it on the grid converges
// again. NaN when the first gain of the grid already diverges (no gain converges: the pull
// V/D is past 2/dt) or none on the grid does. The grid reaches past any loop of this form: at
// V = 0 the limit is -2 sin(pi / (4 n + 2)) / (g dt) >= -2/(g dt), the pull moves it toward
// zero, and a wheel lag moves it out by at most a factor of about 2 (-4.1/dt at rest with a
// lag of 0.27 dt).
template <class Converges>
DelayedLimit first_divergent_gain(double dt, double turn_ratio, const Converges& converges) {
  constexpr int kGrid = 2000;
  const double step = 8.0 / (turn_ratio * dt) / kGrid;  // [1/s]
  DelayedLimit limit{std::nan(""), false};
  double last_stable = 0.0;
  int k = 1;
  for (; k <= kGrid; ++k) {
    if (!converges(-step * k)) break;
    last_stable = -step * k;
  }
  if (k == 1 || k > kGrid) return limit;
  double stable = last_stable, unstable = -step * k;
  while (stable - unstable > 1e-10) {
    const double middle = 0.5 * (stable + unstable);
    (converges(middle) ? stable : unstable) = middle;
  }
  limit.k_theta = 0.5 * (stable + unstable);
  for (++k; k <= kGrid && !limit.reenters; ++k) limit.reenters = converges(-step * k);
  return limit;
}

}  // namespace

DelayedLimit delayed_k_theta_limit(int samples, double speed, double distance, double dt,
                                   double turn_ratio) {
  check_loop(samples, speed, distance, dt);
  const double feedforward = speed * dt / distance;
  return first_divergent_gain(dt, turn_ratio, [&](double k_theta) {
    if (feedforward != 0.0) {
      return root_radius(
                 delayed_heading_polynomial(samples, feedforward, k_theta * dt, turn_ratio)) < 1.0;
    }
    // At rest P_n = (z - 1) (z^n (z - 1) - g b): the hitch root stays at 1 whatever the gain,
    // so the limit is the other factor's.
    Polynomial heading(static_cast<std::size_t>(samples) + 2, 0.0);
    heading[0] = -turn_ratio * k_theta * dt;
    heading[heading.size() - 2] -= 1.0;
    heading.back() += 1.0;
    return root_radius(heading) < 1.0;
  });
}

double lagged_spectral_radius(int samples, double speed, double distance, double dt, double lag,
                              double k_theta, double turn_ratio) {
  check_loop(samples, speed, distance, dt);
  if (!(lag >= 0.0)) throw std::invalid_argument("a negative wheel lag");
  const double true_distance = distance - speed * samples * dt;
  const double a = speed * dt / true_distance;  // the plant's pull over a step
  const double c = speed * dt / distance;       // the controller's feedforward over a step
  const double b = k_theta * dt;
  // Over a held step of w from the rate omega: the turn is w dt + (omega - w) lag_turn, and
  // the integral of the turn over the step w dt^2 / 2 + (omega - w) lag_area.
  const double decay = lag > 0.0 ? std::exp(-dt / lag) : 0.0;
  const double lag_turn = lag * (1.0 - decay);
  const double lag_area = lag * (dt - lag_turn);
  // The commanded rate w = law . (s, phi) of the pose `samples` steps old.
  const double law_s = turn_ratio * (c - b) / dt;
  const double law_phi = -turn_ratio * b * (true_distance / distance) / dt;
  const auto n = static_cast<Eigen::Index>(samples);
  const Eigen::Index size = 3 + 2 * n;
  // The state: s, phi, omega, then (s, phi) of 1 ... n steps before.
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(size, size);
  const Eigen::Index oldest_s = n == 0 ? 0 : 3 + 2 * (n - 1);
  const Eigen::Index oldest_phi = oldest_s + 1;
  // s' = s - w (dt - lag_turn) - omega lag_turn
  m(0, 0) += 1.0;
  m(0, 2) -= lag_turn;
  m(0, oldest_s) -= law_s * (dt - lag_turn);
  m(0, oldest_phi) -= law_phi * (dt - lag_turn);
  // phi' = phi + a s - (a / dt) (w (dt^2 / 2 - lag_area) + omega lag_area)
  m(1, 1) += 1.0;
  m(1, 0) += a;
  m(1, 2) -= a / dt * lag_area;
  m(1, oldest_s) -= a / dt * law_s * (dt * dt / 2.0 - lag_area);
  m(1, oldest_phi) -= a / dt * law_phi * (dt * dt / 2.0 - lag_area);
  // omega' = decay omega + (1 - decay) w
  m(2, 2) += decay;
  m(2, oldest_s) += (1.0 - decay) * law_s;
  m(2, oldest_phi) += (1.0 - decay) * law_phi;
  for (Eigen::Index j = 1; j <= n; ++j) {
    const Eigen::Index to = 3 + 2 * (j - 1), from = j == 1 ? 0 : 3 + 2 * (j - 2);
    m(to, from) = 1.0;
    m(to + 1, from + 1) = 1.0;
  }
  std::vector<Eigen::Index> kept;
  for (Eigen::Index i = 0; i < size; ++i) {
    // At rest phi keeps its value (root 1 whatever the gain) and moves nothing else's rate
    // of growth: the radius is that of the rest.
    const bool hitch = i == 1 || (i >= 3 && (i - 3) % 2 == 1);
    if (!(speed == 0.0 && hitch)) kept.push_back(i);
  }
  const Eigen::MatrixXd reduced = m(kept, kept);
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(reduced, false);
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

DelayedLimit lagged_k_theta_limit(int samples, double speed, double distance, double dt, double lag,
                                  double turn_ratio) {
  return first_divergent_gain(dt, turn_ratio, [&](double k_theta) {
    return lagged_spectral_radius(samples, speed, distance, dt, lag, k_theta, turn_ratio) < 1.0;
  });
}

double delayed_recursion_limit(int samples, double dt) {
  return -2.0 * std::sin(std::numbers::pi / (4.0 * samples + 2.0)) / dt;
}

}  // namespace wmr
