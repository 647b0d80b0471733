#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>

#include "control/controllers/carrot_iol.hpp"
#include "core/stop.hpp"
#include "paper/sampled_data.hpp"
#include "scenario/scenario.hpp"
#include "sim/run_log.hpp"

namespace wmr {

// The measured side of the held step's stability limit (paper/sampled_data.hpp gives the
// analytic side): a reading of a run's settled part, a bisection over k_theta, and the ZOH
// size of the corner peaks.

/// The settled part [from, end] of a run, read in two halves. The alternating component at
/// step k of a signal x is (x[k+1] - 2 x[k] + x[k-1]) / 4, which is the amplitude of a mode with
/// eigenvalue -1 and nearly nothing of a slow one; it is read on e_theta and on e_l.
struct StabilityReading {
  double earlier_alternation = 0.0;  // [rad], its largest magnitude on e_theta in the first half
  double later_alternation = 0.0;    // [rad], ... in the second half
  double earlier_e_l_alternation = 0.0;  // [m], on e_l in the first half
  double later_e_l_alternation = 0.0;    // [m], ... in the second half
  double limited_share = 0.0;            // rows of [from, end] where the wheel-speed limit acted
  double guard_share = 0.0;              // rows of [from, end] where the cos e_theta guard acted
  bool failed = false;                   // the run stopped early (a fault, a runaway)
  /// Unstable: the run failed, or the alternating component grew from the first half to the
  /// second (a stable map shrinks it, an unstable one grows it until the wheel limit holds it),
  /// or the wheel limit acts in the second half (an oscillation the limit holds at its size).
  /// Below kRoundingAlternation [rad] the component is rounding noise and counts as no growth.
  /// The reading holds while the alternation is small (the linear map's regime): past a flip
  /// bifurcation a finite period-2 orbit, which it approaches from either side, can read as
  /// stable. Past the k_l limit e_l does that (d cannot go below 0), so k_l is checked from a
  /// small start (straight_carrot_run), not on the mixed path.
  bool unstable() const;
  /// The alternating component of e_theta or of e_l grew from the first half to the second
  /// (above kRoundingAlternation): the growth part of unstable().
  bool grows() const;
  double later_limited_share = 0.0;  // rows of the second half where the wheel limit acted
};
constexpr double kRoundingAlternation = 1e-12;  // [rad] on e_theta, [m] on e_l
constexpr double kLinearHeading = 1e-3;         // [rad], where a straight-carrot reading stops
/// The steps of a straight-carrot run that straight_carrot_limit reads: near the limit a mode
/// grows by a part in 10^4 a step, and at 600 steps a wheel lag's limits read 0.01-0.06 1/s
/// too far out; at 2400 they are within 0.006.
constexpr int kStraightCarrotSteps = 2400;

/// Reads the rows from `from` to `to` [s].
StabilityReading read_stability(const RunLog& log, double from,
                                double to = std::numeric_limits<double>::infinity());

/// A bracket of the k_theta limit [1/s]: `stable` is stable, `unstable` is not, and they are
/// at most the asked tolerance apart (unless `iterations` ran out).
struct StabilityBracket {
  double stable = 0.0;
  double unstable = 0.0;
  int iterations = 0;
  bool valid = false;     // the starting ends were stable and unstable as given
  bool monotone = false;  // interior gains were checked, and each read as its side of the bracket
  double midpoint() const { return 0.5 * (stable + unstable); }
};

/// Bisects between a stable and an unstable k_theta until they are `tolerance` apart, at most
/// `max_iterations` times; `unstable_at(k)` runs and judges one gain. A bisection finds a
/// boundary only if the verdict changes once: with `interior_checks` > 0 it then judges that
/// many evenly spaced gains between the stable start and the bracket (each must be stable)
/// and as many between the bracket and the unstable start (each must be unstable), and says
/// in `monotone` whether they all were. Checks `stop` before each run (Interrupted).
StabilityBracket bisect_stability_limit(const std::function<bool(double)>& unstable_at,
                                        double stable, double unstable, double tolerance,
                                        int max_iterations, const StopToken& stop = {},
                                        int interior_checks = 0);

/// A straight carrot moving east at `speed` [m/s] from the origin, R at the pulled equilibrium
/// (trailing it, aligned: at the distance rho that the controller measures, which with a
/// feedback latency of n samples puts R at rho - V n dt, paper/delayed_loop.hpp) but for a
/// distance error `e_l0` [m] and a heading error `e_theta0` [rad]: the linearised map's own
/// setting, on the kinematic plant.
struct StraightCarrot {
  double speed = 0.0;     // [m/s]
  double dt = 0.0;        // [s]
  double duration = 0.0;  // [s]
  double e_l0 = 0.0;      // [m]
  double e_theta0 = 0.0;  // [rad]
  int latency = 0;        // [controller samples] of the pose fed back (sensors.latency)
  std::optional<double> motor_time_constant;  // [s], the wheels' first-order lag, if any
};
RunLog straight_carrot_run(const CarrotIolParams& params,
                           const std::optional<double>& max_wheel_speed,
                           const StraightCarrot& setting, const StopToken& stop = {});

/// The k_theta limit of the straight carrot `setting` (its gain is the bisected one; the
/// others are `params`'s), bisected to `tolerance` [1/s] between -0.5 and -8/dt (a lag moves the
/// limit out, to about -2/(dt - 2 tau) at rest), with 8 interior checks per side. Each run is read
/// in the linear map's regime only: from a third of its duration on (read_stability), up to the
/// first row where abs(e_theta) exceeds kLinearHeading; a run that exceeds it before a third of its
/// duration has grown from its start (give `setting` a start far below it, such as 1e-9 rad) and is
/// unstable. Read past that point, a loop that has grown onto a bounded nonlinear orbit would pass
/// for stable.
StabilityBracket straight_carrot_limit(const CarrotIolParams& params,
                                       const std::optional<double>& max_wheel_speed,
                                       const StraightCarrot& setting, double tolerance,
                                       const StopToken& stop = {});

/// The mean distance d [m] from R to the carrot over the rows at t >= `from` [s]; NaN without any.
double mean_distance_from(const RunLog& log, double from);

/// The mean of the largest |e_theta| [rad] over the first `window` [s] after each corner of a
/// mixed-trajectory scenario, on the kinematic plant at controller period dt.
double mean_corner_peak(const Scenario& mixed, double dt, double window,
                        const StopToken& stop = {});

/// The ratio of the corner peaks at dt / 2 to those at dt (about 1/2 if the peaks are the
/// held step's, which are of order dt; 1 if they were the continuous loop's).
double corner_peak_ratio_on_halving(const Scenario& mixed, double dt, const StopToken& stop = {});

/// The held step's limits at carrot speed V and period dt, kinematic plant: the bisection of
/// k_theta (at the scenario's k_l) to 0.1 1/s on the mixed-trajectory scenario (the path
/// scaled with V), read over the run's final kSettledWindow; the bisection of k_l (at the
/// scenario's k_theta) to 0.1 1/s on a straight carrot at V from e_l0 = 1 mm (see
/// StabilityReading); and the analytic bounds at the distance d the mixed run settles to (the
/// mean d over that window at the last stable k_theta).
struct LimitCheck {
  double speed = 0.0;             // [m/s]
  double dt = 0.0;                // [s]
  double settled_distance = 0.0;  // [m]
  GainBounds analytic;            // -2/dt + V/d < k_theta < 0, -2/dt < k_l < 0
  StabilityBracket k_theta;
  StabilityBracket k_l;
};
constexpr double kSettledWindow = 4.0;  // [s]: the mixed path's final straight is 5 s long
constexpr int kMaxBisections = 40;
LimitCheck mixed_path_limits(const Scenario& mixed, double speed, double dt,
                             const StopToken& stop = {});

/// The mixed-trajectory scenario at carrot speed V [m/s], period dt [s] and gains (the path
/// scales with V, as the `trajectory.speed` key does).
Scenario mixed_variant(const Scenario& mixed, double speed, double dt, double k_theta, double k_l);

}  // namespace wmr
