#pragma once

#include <complex>
#include <vector>

namespace wmr {

// The held heading-hitch loop of paper/sampled_data.hpp when the controller sees the pose
// `samples` controller periods late (sensors.latency) while the carrot it compares with is the
// current one. Linearised about the pulled equilibrium on a straight carrot at speed V, with
// s = e_theta - phi and the hitch angle phi, the plant's held step is
//   s' = s - u,   phi' = phi + a (s - u / 2),   u = w dt (the turn of one step),
// a = V dt / d with d the true distance. The controller computes u from the pose of n steps
// before and the carrot of now, which is V n dt further on: it measures the distance
// D = d + V n dt and the hitch angle phi_m = (d / D) phi (the sideways offset over the longer
// distance), s unchanged, so that u_k = g ((c - b) s_{k-n} - b (d / D) phi_{k-n}) with
// c = V dt / D, b = k_theta dt, and g the ratio of the turn the robot makes to the turn the
// controller asks for (1 when it knows its own geometry; b'/b when it believes the track
// width b'). Since a d / D = c, det(z^n (z I - A) - B K) = z^n P_n(z) with
//   P_n(z) = z^n (z - 1)^2 - g (b - c) (z - 1) - (g b c / 2) (z + 1),
// in which only what the controller measures (D) appears. At equilibrium the controller reads
// D = rho (e_l = 0), so the true distance is rho - V n dt. For n = 0 and g = 1 it is the
// characteristic polynomial of heading_hitch_map; for V = 0 it factors as
// (z - 1) (z^n (z - 1) - g b), the heading error alone at rest. docs/design.md derives it.

/// Coefficients of a polynomial in z, lowest power first.
using Polynomial = std::vector<double>;

/// P_n(z) with c = `feedforward` (V dt / D), b = `heading_gain` (k_theta dt) and g =
/// `turn_ratio`.
Polynomial delayed_heading_polynomial(int samples, double feedforward, double heading_gain,
                                      double turn_ratio = 1.0);

/// The polynomial's roots: the eigenvalues of its companion matrix. Its leading coefficient
/// must not be zero.
std::vector<std::complex<double>> polynomial_roots(const Polynomial& polynomial);

/// The largest magnitude of the polynomial's roots: below 1 iff the loop converges.
double root_radius(const Polynomial& polynomial);

/// The k_theta [1/s] at which the delayed loop stops converging, at carrot speed V [m/s],
/// measured distance D [m] (rho at the equilibrium), period dt [s] and turn ratio g: the
/// first gain below 0 at which a root of P_n reaches the unit circle (found on a grid of
/// 2000 gains over (0, -8/(g dt)], then bisected to 1e-10 1/s); NaN when no gain converges.
/// `reenters` says whether any more negative gain on the grid converges again (the stable
/// set would then not be one interval). Throws std::invalid_argument when the equilibrium does
/// not exist (D, dt not positive, or V n dt >= D: R would sit on the carrot).
/// At V = 0 the hitch root stays at 1 for every gain: the limit is then the heading factor's,
/// z^n (z - 1) - g b.
struct DelayedLimit {
  double k_theta = 0.0;   // [1/s]
  bool reenters = false;  // a gain past k_theta on the grid converges again
};
DelayedLimit delayed_k_theta_limit(int samples, double speed, double distance, double dt,
                                   double turn_ratio = 1.0);

/// The delayed loop with a wheel lag: the robot's turn rate follows the commanded one as a
/// first-order lag of time constant `lag` [s] (robot.motor_time_constant on the kinematic
/// plant; a physics plant's wheel servo, to first order). Over a held step of w the rate
/// omega goes to w + (omega - w) e^(-dt/tau), so the step turns the robot by
/// w dt + (omega - w) tau (1 - e^(-dt/tau)), and phi moves with the mean of s over the step
/// (docs/design.md). The state is (s, phi, omega) and the n delayed poses; its largest
/// eigenvalue magnitude [-] at gain k_theta [1/s].
double lagged_spectral_radius(int samples, double speed, double distance, double dt, double lag,
                              double k_theta, double turn_ratio = 1.0);

/// The first k_theta [1/s] below 0 at which the lagged loop stops converging, found as
/// delayed_k_theta_limit finds its own. With lag = 0 it is P_n's limit; at rest without delay,
/// for a lag up to about dt/4 (past it a complex pair leaves the unit circle first), it is
/// -2 (1 + q) / (g (dt (1 + q) - 2 tau (1 - q))), q = e^(-dt/tau): about -2/(g (dt - 2 tau))
/// for a lag much shorter than the step, further out than the unlagged -2/(g dt).
DelayedLimit lagged_k_theta_limit(int samples, double speed, double distance, double dt, double lag,
                                  double turn_ratio = 1.0);

/// The k_l [1/s] limit of the distance loop with the same delay, e_l[k+1] = e_l[k] + k_l dt
/// e_l[k-n]: stable iff k_l dt > -2 sin(pi / (4 n + 2)) (Jury's test; the heading error at rest
/// obeys the same recursion, with g k_theta for k_l).
double delayed_recursion_limit(int samples, double dt);

}  // namespace wmr
