#pragma once

#include <limits>
#include <string>
#include <vector>

#include "sim/metrics.hpp"
#include "sim/run_log.hpp"

namespace wmr {

/// Measures for turning the paper's prose claims into numbers. Each reads logs only.

/// The largest spread [m] between the e_l curves of several runs at the same t_k.
double e_l_spread(const std::vector<const RunLog*>& runs);

/// The largest |e_l| [m] of several runs.
double max_abs_e_l(const std::vector<const RunLog*>& runs);

/// The longest run of consecutive steps at or after `from` [s] in which e_theta's increment
/// changes sign each step (both increments above `floor` [rad]). A one-step map with a
/// negative ratio (1 + k dt < 0) makes such runs after every disturbance; a smooth decay makes
/// none. It is the measure of "chattering" below.
std::size_t longest_alternation(const RunLog& log, double from, double floor = 1e-4);

/// RMS of e_theta [rad] over t >= from.
double rms_e_theta_from(const RunLog& log, double from);

/// Largest |e_theta| [rad] over t >= from.
double max_abs_e_theta_from(const RunLog& log, double from);

/// The first time [s] at which |e_l| falls to |e_l(0)| / e, or NaN if it never does: the time
/// constant of e_l's start-up transient.
double e_l_time_constant(const RunLog& log);

/// The times [s] of the largest local peaks of |e_theta| over t >= from, largest first.
std::vector<double> e_theta_peak_times(const RunLog& log, double from, std::size_t count);

}  // namespace wmr

namespace wmr {

/// Whether e_theta changes sign at least twice within [from, to) [s], counting only excursions
/// beyond `floor` [rad] on each side: an oscillation, as opposed to a kick that decays on one
/// side of zero.
bool e_theta_oscillates(const RunLog& log, double from, double to, double floor);

/// The largest |e_theta| [rad] in [corner, corner + window) for each corner time [s].
std::vector<double> corner_peaks(const RunLog& log, const std::vector<double>& corners,
                                 double window = 2.0);

/// The carrot distance d [m] at each time [s] (the first row at or after it; NaN past the end).
std::vector<double> distances_at(const RunLog& log, const std::vector<double>& times);

}  // namespace wmr

namespace wmr {

/// A claim's verdict on one plant, with the numbers behind it.
enum class Verdict { kHolds, kQualified, kDoesNotHold };
const char* verdict_text(Verdict verdict);

struct ClaimResult {
  Verdict verdict = Verdict::kDoesNotHold;
  std::string evidence;  // one sentence of numbers, for the report
  /// The measures that fell within the marginal band of their threshold, each as "what,
  /// value against threshold": a verdict that a few per cent would flip.
  std::vector<std::string> marginal;
  /// The effects of the runs that shrink to about half when dt halves: errors of the
  /// zero-order hold, which vanish in continuous time, as "what (ratio at dt/2)". They are
  /// reported, but the part of the claim they would make hold does not count as held.
  std::vector<std::string> sampling_effects;
};

/// The verdict with its labels: "holds", "holds (marginal: ...)", "does not hold (sampling
/// effect, not counted: ...)".
std::string verdict_label(const ClaimResult& result);

/// A run labelled by what differs between the runs of a figure (a trajectory, a gain value),
/// with the same run at half the controller period where the claim needs it.
struct LabelledRun {
  std::string label;
  const RunLog* log = nullptr;
  const RunMetrics* metrics = nullptr;
  const RunLog* halved_dt = nullptr;  // the same scenario at dt / 2, or null
};

/// The thresholds of the verdicts, in one place; the report prints them.
struct ClaimThresholds {
  double tracked_cross_track = 0.05;  // [m], RMS distance to the path after the transient
  double tracked_final_e_l = 0.05;    // [m]
  double decoupled_spread = 0.10;     // e_l spread over max |e_l|: holds below
  double decoupled_qualified = 0.30;  //   ... holds with qualification below
  double small_e_theta = 0.5;         // [rad], the paper's bound, after the first second
  std::size_t chatter_run = 5;        // steps of visible alternation that count as chattering
  // [rad] The smallest step of e_theta that counts as visible: two counts of heading on a
  // 4096-count encoder of this robot (one count turns it by 2 pi r / (4096 b) = 0.5 mrad).
  // A robot cannot see a smaller chatter in its own heading, nor a reader in a figure.
  double visible_e_theta = 1e-3;
  double marginal_band = 0.05;  // a measure within 5 % of its threshold marks the verdict
  double halved_ratio = 0.6;    // at most this share left at dt / 2: a sampling effect
  double corner_window = 2.0;   // [s] after each corner in which its peak and oscillation are read
  // Claim 8 reads a run's convergence over its last convergence_window, in two halves.
  double convergence_window = 20.0;  // [s]
  double settled_e_theta = 0.05;     // [rad], a tenth of the paper's bound: the largest of a
                                     // converged run's second half
  double visible_e_l = 1e-3;         // [m], the smallest growth of mean |e_l| that is a trend
};

/// Claim 1: every Fig. 5 trajectory is tracked (cross-track and final e_l below thresholds).
ClaimResult claim_all_tracked(const std::vector<LabelledRun>& runs, const ClaimThresholds& th);
/// Claim 2: the mixed trajectory is tracked after its transient.
ClaimResult claim_mixed_tracked(const LabelledRun& run, const ClaimThresholds& th);
/// Claim 3: the e_l curves of the Fig. 7 runs (k_theta varied) nearly coincide.
ClaimResult claim_e_l_decoupled(const std::vector<LabelledRun>& runs, const ClaimThresholds& th);
/// Claim 4: |e_theta| < 0.5 rad, growing with time, oscillating at the sharp corners. With
/// halved-dt runs, growing corner peaks that halve with dt are marked as a sampling effect.
ClaimResult claim_e_theta_small_growing_at_corners(const std::vector<LabelledRun>& runs,
                                                   const std::vector<double>& corners,
                                                   const ClaimThresholds& th);
/// Claim 5: a larger |k_theta| gives a smaller e_theta, but the largest chatters (visible
/// alternation after the first corner, that is past the start pose's transient). `runs` are
/// ordered by increasing |k_theta|.
ClaimResult claim_k_theta_effect(const std::vector<LabelledRun>& runs,
                                 const std::vector<double>& corners, const ClaimThresholds& th);
/// Claim 6: a larger |k_l| gives a faster e_l transient. `runs` by increasing |k_l|.
ClaimResult claim_k_l_faster(const std::vector<LabelledRun>& runs);
/// Claim 7: a larger |k_l| gives a larger, oscillating e_theta, chattering at the two largest.
/// `runs` by increasing |k_l|.
ClaimResult claim_k_l_e_theta(const std::vector<LabelledRun>& runs,
                              const std::vector<double>& corners, const ClaimThresholds& th);

/// How a run ends, for claim 8: its last convergence window, read in two halves.
struct ConvergenceReading {
  bool failed = false;           // the run stopped early (a fault, a runaway)
  double limited_share = 0.0;    // rows of the second half where the wheel-speed limit acted
  double saturated_share = 0.0;  // rows of the second half with a motor at its torque limit
                                 // (the torque_saturation channel; 0 without it)
  double final_e_l = 0.0;        // [m], the largest |e_l| over the second half
  double final_e_theta = 0.0;    // [rad], the largest |e_theta| over the second half
  double e_l_trend = 0.0;        // [m], mean |e_l| over the second half minus over the first
  double e_theta_trend = 0.0;    // [rad], the same for |e_theta|
  double alternation = 0.0;      // [s], the longest visible alternation over the window
  // The report's stability reading over the window (StabilityReading, stability_limit.hpp):
  // the alternating component's largest size on e_theta [rad] in each half, and whether it
  // (or e_l's) grew from the first half to the second.
  double earlier_alternation = 0.0;
  double later_alternation = 0.0;
  double earlier_e_l_alternation = 0.0;  // [m], the same on e_l
  double later_e_l_alternation = 0.0;
  bool alternation_grows = false;
  /// Converged: the run did not stop; in the second half neither the wheel limit nor a torque
  /// limit acted, |e_l| stayed below tracked_final_e_l and |e_theta| below settled_e_theta;
  /// neither mean grew from the first half by more than its visible step; no visible
  /// alternation lasted a quarter of the window; and the alternating component did not grow,
  /// however small (the one stability reading of the report, so that a loop past its limit
  /// whose alternation has not yet grown to a visible size is not taken for converged).
  bool converged(const ClaimThresholds& th) const;
  /// What kept it from converging, in words; "" when it converged.
  std::string why_not(const ClaimThresholds& th) const;
};
ConvergenceReading read_convergence(const RunLog& log, const ClaimThresholds& th);

/// A plant's own verdicts on negative gains, scanned from a gentle gain to steeper ones in
/// fixed steps (a bisection would assume that the verdict changes once, and past the limit on
/// a physics robot it does not: converging and failing gains interleave).
struct PlantLimit {
  std::size_t scanned = 0;           // gains run
  std::size_t failing = 0;           // of which did not converge
  bool gentle_gain_fails = false;    // the scan's first gain did not converge
  double last_converging = 0.0;      // [1/s], the last gain before the first failing one
  double first_failing = 0.0;        // [1/s], NaN when every gain converged
  double steepest_converging = 0.0;  // [1/s], the steepest gain of the scan that converged
  double gentlest = 0.0;             // [1/s], the scan's first gain
  double step = 0.0;                 // [1/s], between scanned gains
  double settled_distance = 0.0;     // [m], mean d over the last window at last_converging
  double duration = 0.0;             // [s], of each scanned run
  // [s], how long the heading swung after the last corner in the first failing run
  // (swing_end), NaN without one.
  double failing_swing = std::numeric_limits<double>::quiet_NaN();
  ConvergenceReading failing_run;  // the reading at first_failing
  // What explains the first failure: the held step's limit -2/dt + V/d at the settled d, and
  // the same with the plant's wheel lag (its servo's time constant; 0 on the ideal robot).
  double pulled_limit = 0.0;  // [1/s]
  double wheel_lag = 0.0;     // [s]
  double lagged_limit = 0.0;  // [1/s]
  /// Every gain past the first failing one fails too: the converging gains are one interval.
  bool monotone() const { return failing > 0 && steepest_converging > first_failing; }
};

/// The end [s] of the heading's swing that starts at `from` [s]: the last row from `from` on
/// where abs(e_theta) exceeds `visible` [rad], or, from `saturation_from` on, a motor is at its
/// torque limit (the plant's torque_saturation channel, where it has one). `from` when the
/// heading is still from the start.
double swing_end(const RunLog& log, double from, double saturation_from, double visible);

/// What claim 8 reads: runs at a k_theta just inside and just outside the discrete-time
/// stability limit (both negative), a run whose carrot reverses and pushes the robot, and,
/// where the report bisected it, the plant's own limit.
struct ConvergenceRuns {
  LabelledRun inside, outside, pushed;
  double limit = 0.0;     // [1/s], the analytic limit on k_theta the two gains straddle
  double reversal = 0.0;  // [s], when the pushed run's carrot reverses
  const PlantLimit* plant_limit = nullptr;
};
/// Claim 8, eq. (11): the errors converge if and only if K < 0. Does not hold when a negative K
/// fails to converge (the gain past the discrete-time limit, or the plant's bisected limit);
/// the pushed run shows what converging errors leave free.
ClaimResult claim_converges_iff_negative(const ConvergenceRuns& runs, const ClaimThresholds& th);
/// Claim 9, the conclusion: e_theta's performance worsens (RMS e_theta grows) with |k_theta|.
/// `runs` by increasing |k_theta|.
ClaimResult claim_e_theta_worse_with_k_theta(const std::vector<LabelledRun>& runs);

}  // namespace wmr

namespace wmr {

/// The hitch angle [rad] of R around the carrot: the angle of (R - carrot) from the direction
/// opposite to the carrot's motion. 0 when R trails the carrot, +-pi when R is ahead of it.
double hitch_angle(const LogRow& row);

/// The exponential rate [1/s] at which |x| changes over the rows where lower < |x| < upper
/// (t in [from, to]), from a least-squares line through ln|x|; `x` gives the value per row.
double exponential_rate(const RunLog& log, double from, double to, double lower, double upper,
                        double (*x)(const LogRow&));

}  // namespace wmr
