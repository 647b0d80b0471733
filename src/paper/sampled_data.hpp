#pragma once

#include <Eigen/Core>
#include <array>
#include <complex>

namespace wmr {

// The Follow-the-Carrot loop as the simulation runs it: the command is computed at t_k and held
// (zero-order hold) for dt. Linearised about the pulled equilibrium (a straight carrot at speed
// V, R trailing it at d = rho, e = 0, hitch angle phi = 0), with s = e_theta - phi (minus R's
// heading from the carrot's direction), held v = V - k_l e_l and w = (V/D) s - k_theta e_theta
// (D = d in the exact form), one held step maps
//   e_l' = (1 + k_l dt) e_l                       (decoupled)
//   s'   = (1 - c + b) s + b phi
//   phi' = (a - a c / 2 + a b / 2) s + (1 + a b / 2) phi
// with a = V dt / d (the hitch mode's rate times dt), b = k_theta dt and c the feedforward's
// rate times dt: c = a in the exact form, c = V d dt / e_l^2 in the paper's form, where w
// divides by e_l^2 in place of d^2. Jury's test gives stability iff c - 2 < b < 0 (with a > 0),
// i.e. -2/dt + V/d < k_theta < 0 in the exact form. The derivation is in docs/design.md's
// notation; tests/paper/sampled_data_test.cpp checks the map against a finite-difference
// Jacobian of the simulator's own step.

/// The dimensionless numbers of one held step.
struct HeldStep {
  double pull = 0.0;           // a = V dt / d: the hitch mode's rate V/d times dt
  double feedforward = 0.0;    // c: the rate of the s term of w, times dt (a in the exact form)
  double heading_gain = 0.0;   // b = k_theta dt
  double distance_gain = 0.0;  // k_l dt
};

/// The step numbers of the exact form at speed V [m/s], distance d [m] and period dt [s].
HeldStep exact_form_step(double speed, double distance, double dt, double k_theta, double k_l);

/// The step numbers of the paper's form, whose w divides by e_l^2: c = V d dt / e_l^2.
HeldStep paper_form_step(double speed, double distance, double e_l, double dt, double k_theta,
                         double k_l);

/// The 2x2 map of (s, phi) over one held step.
Eigen::Matrix2d heading_hitch_map(const HeldStep& step);

/// The 3x3 map of (e_l, e_theta, phi) over one held step (e_theta = s + phi).
Eigen::Matrix3d held_step_map(const HeldStep& step);

/// The eigenvalues of the (s, phi) map, from its trace and determinant.
std::array<std::complex<double>, 2> heading_hitch_eigenvalues(const HeldStep& step);

/// The larger eigenvalue magnitude of the (s, phi) map: below 1 iff the held loop is stable.
double heading_hitch_spectral_radius(const HeldStep& step);

/// Jury's conditions for the (s, phi) map: c - 2 < b < 0 (for a > 0).
bool jury_stable(const HeldStep& step);

/// The gains for which the held loop converges at speed V [m/s], distance d [m], period dt [s]:
/// k_theta in (-2/dt + V/d, 0) and k_l in (-2/dt, 0). The k_theta interval is empty (lower
/// >= 0) once V dt / d >= 2. At V = 0 the hitch mode is neutral (eigenvalue 1): the
/// continuous-time "converges iff K < 0" then only holds for e_theta and e_l, not phi.
struct GainBounds {
  double k_theta_lower = 0.0;  // [1/s], exclusive
  double k_theta_upper = 0.0;  // [1/s], exclusive
  double k_l_lower = 0.0;      // [1/s], exclusive
  double k_l_upper = 0.0;      // [1/s], exclusive
};
GainBounds held_step_gain_bounds(double speed, double distance, double dt);

/// The paper's form: the gain on e_theta that the division by e_l^2 in place of d^2 leaves,
/// k_theta - V d (1/e_l^2 - 1/d^2) [1/s], at distance d = rho + e_l [m].
double paper_form_effective_heading_gain(double k_theta, double speed, double distance, double e_l);

/// The e_l [m] below which the paper's form is past the held step's limit at gain k_theta:
/// where V d / e_l^2 = k_theta + 2/dt with d = rho + e_l (the positive root), i.e. where the
/// effective gain reaches -2/dt + V/d. NaN when k_theta <= -2/dt (unstable at any e_l).
double paper_form_limit_e_l(double k_theta, double speed, double rho, double dt);

/// The paper's form makes de_l/dt = k_l e_l^2 / d exactly (continuous time, d = rho + e_l):
/// its solution from e_l0 > 0 reaches e_l after t = (rho/e_l0 - rho/e_l + ln(e_l/e_l0)) / k_l.
double paper_form_time_to(double e_l0, double e_l, double rho, double k_l);

/// The inverse: e_l [m] at time t [s] from e_l0 > 0, by bisection on the monotone time above.
double paper_form_e_l_at(double t, double e_l0, double rho, double k_l);

}  // namespace wmr
