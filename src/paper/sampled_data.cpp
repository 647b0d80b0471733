#include "paper/sampled_data.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace wmr {

HeldStep exact_form_step(double speed, double distance, double dt, double k_theta, double k_l) {
  const double pull = speed * dt / distance;
  return {pull, pull, k_theta * dt, k_l * dt};
}

HeldStep paper_form_step(double speed, double distance, double e_l, double dt, double k_theta,
                         double k_l) {
  return {speed * dt / distance, speed * distance * dt / (e_l * e_l), k_theta * dt, k_l * dt};
}

Eigen::Matrix2d heading_hitch_map(const HeldStep& step) {
  const double a = step.pull;
  const double b = step.heading_gain;
  const double c = step.feedforward;
  // Over the step, w dt = (c - b) s - b phi turns R; R's lateral drift V (theta t + w t^2 / 2)
  // over d moves phi by a (s - w dt / 2).
  Eigen::Matrix2d m;
  m << 1.0 - c + b, b, a - a * c / 2.0 + a * b / 2.0, 1.0 + a * b / 2.0;
  return m;
}

Eigen::Matrix3d held_step_map(const HeldStep& step) {
  // (s, phi) = T (e_theta, phi) with T = [[1, -1], [0, 1]]; the map in (e_theta, phi) is
  // T^-1 M T.
  Eigen::Matrix2d to_s;
  to_s << 1.0, -1.0, 0.0, 1.0;
  Eigen::Matrix2d from_s;
  from_s << 1.0, 1.0, 0.0, 1.0;
  const Eigen::Matrix2d heading = from_s * heading_hitch_map(step) * to_s;
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  m(0, 0) = 1.0 + step.distance_gain;
  m.block<2, 2>(1, 1) = heading;
  return m;
}

std::array<std::complex<double>, 2> heading_hitch_eigenvalues(const HeldStep& step) {
  const Eigen::Matrix2d m = heading_hitch_map(step);
  const double trace = m.trace();
  const double det = m.determinant();
  const std::complex<double> root = std::sqrt(std::complex<double>(trace * trace / 4.0 - det));
  return {trace / 2.0 + root, trace / 2.0 - root};
}

double heading_hitch_spectral_radius(const HeldStep& step) {
  const auto eig = heading_hitch_eigenvalues(step);
  return std::max(std::abs(eig[0]), std::abs(eig[1]));
}

bool jury_stable(const HeldStep& step) {
  // For z^2 - T z + D: 1 - T + D = -a b > 0, 1 + T + D = 4 - 2c + 2b > 0, and |D| < 1, which
  // the first two imply for 0 < a and c < 2.
  return step.heading_gain < 0.0 && step.heading_gain > step.feedforward - 2.0;
}

GainBounds held_step_gain_bounds(double speed, double distance, double dt) {
  return {-2.0 / dt + speed / distance, 0.0, -2.0 / dt, 0.0};
}

double paper_form_effective_heading_gain(double k_theta, double speed, double distance,
                                         double e_l) {
  return k_theta - speed * distance * (1.0 / (e_l * e_l) - 1.0 / (distance * distance));
}

double paper_form_limit_e_l(double k_theta, double speed, double rho, double dt) {
  const double margin = k_theta + 2.0 / dt;  // [1/s]
  if (margin <= 0.0) return std::nan("");
  // margin e^2 - V e - V rho = 0.
  return (speed + std::sqrt(speed * speed + 4.0 * margin * speed * rho)) / (2.0 * margin);
}

double paper_form_time_to(double e_l0, double e_l, double rho, double k_l) {
  return (rho / e_l0 - rho / e_l + std::log(e_l / e_l0)) / k_l;
}

double paper_form_e_l_at(double t, double e_l0, double rho, double k_l) {
  // The time to reach e grows monotonically as e falls from e_l0 toward 0 (k_l < 0).
  double high = e_l0;
  double low = e_l0;
  constexpr int kMaxHalvings = 200;
  for (int i = 0; i < kMaxHalvings && paper_form_time_to(e_l0, low, rho, k_l) < t; ++i) {
    low /= 2.0;
  }
  constexpr int kBisections = 100;
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (low + high);
    (paper_form_time_to(e_l0, mid, rho, k_l) < t ? high : low) = mid;
  }
  return 0.5 * (low + high);
}

}  // namespace wmr
