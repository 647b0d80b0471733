#include "paper/claims.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

#include "core/format.hpp"
#include "paper/stability_limit.hpp"

namespace wmr {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

double e_l_spread(const std::vector<const RunLog*>& runs) {
  if (runs.empty()) return kNaN;
  std::size_t rows = runs.front()->rows.size();
  for (const RunLog* r : runs) rows = std::min(rows, r->rows.size());
  double spread = 0.0;
  for (std::size_t k = 0; k < rows; ++k) {
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    for (const RunLog* r : runs) {
      low = std::min(low, r->rows[k].command.errors.e_l);
      high = std::max(high, r->rows[k].command.errors.e_l);
    }
    spread = std::max(spread, high - low);
  }
  return spread;
}

double max_abs_e_l(const std::vector<const RunLog*>& runs) {
  double m = 0.0;
  for (const RunLog* r : runs) {
    for (const LogRow& row : r->rows) m = std::max(m, std::abs(row.command.errors.e_l));
  }
  return m;
}

std::size_t longest_alternation(const RunLog& log, double from, double floor) {
  std::size_t longest = 0;
  std::size_t run = 0;
  for (std::size_t k = 1; k + 1 < log.rows.size(); ++k) {
    if (log.rows[k].t < from) continue;
    const double before =
        log.rows[k].command.errors.e_theta - log.rows[k - 1].command.errors.e_theta;
    const double after =
        log.rows[k + 1].command.errors.e_theta - log.rows[k].command.errors.e_theta;
    const bool flip = std::abs(before) > floor && std::abs(after) > floor && before * after < 0.0;
    run = flip ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return longest;
}

namespace {

RmsAndMax e_theta_from(const RunLog& log, double from) {
  RmsAndMax e_theta;
  for (const LogRow& row : log.rows) {
    if (row.t >= from) e_theta.add(row.command.errors.e_theta);
  }
  return e_theta;
}

}  // namespace

double rms_e_theta_from(const RunLog& log, double from) { return e_theta_from(log, from).rms(); }

double max_abs_e_theta_from(const RunLog& log, double from) {
  const double m = e_theta_from(log, from).max();
  return std::isnan(m) ? 0.0 : m;
}

double e_l_time_constant(const RunLog& log) {
  if (log.rows.empty()) return kNaN;
  const double target = std::abs(log.rows.front().command.errors.e_l) / std::exp(1.0);
  for (const LogRow& row : log.rows) {
    if (std::abs(row.command.errors.e_l) <= target) return row.t;
  }
  return kNaN;
}

std::vector<double> e_theta_peak_times(const RunLog& log, double from, std::size_t count) {
  std::vector<std::pair<double, double>> peaks;  // |e_theta|, t
  for (std::size_t k = 1; k + 1 < log.rows.size(); ++k) {
    if (log.rows[k].t < from) continue;
    const double here = std::abs(log.rows[k].command.errors.e_theta);
    if (here > std::abs(log.rows[k - 1].command.errors.e_theta) &&
        here >= std::abs(log.rows[k + 1].command.errors.e_theta)) {
      peaks.emplace_back(here, log.rows[k].t);
    }
  }
  std::sort(peaks.begin(), peaks.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<double> times;
  for (std::size_t i = 0; i < std::min(count, peaks.size()); ++i) times.push_back(peaks[i].second);
  return times;
}

}  // namespace wmr

namespace wmr {

bool e_theta_oscillates(const RunLog& log, double from, double to, double floor) {
  int side = 0;  // the sign of the last excursion beyond the floor
  int changes = 0;
  for (const LogRow& row : log.rows) {
    if (row.t < from || row.t >= to) continue;
    const double e = row.command.errors.e_theta;
    const int here = e > floor ? 1 : (e < -floor ? -1 : 0);
    if (here != 0 && side != 0 && here != side) ++changes;
    if (here != 0) side = here;
  }
  return changes >= 2;
}

std::vector<double> corner_peaks(const RunLog& log, const std::vector<double>& corners,
                                 double window) {
  std::vector<double> peaks;
  peaks.reserve(corners.size());
  for (const double c : corners) {
    double peak = 0.0;
    for (const LogRow& row : log.rows) {
      if (row.t >= c && row.t < c + window) {
        peak = std::max(peak, std::abs(row.command.errors.e_theta));
      }
    }
    peaks.push_back(peak);
  }
  return peaks;
}

std::vector<double> distances_at(const RunLog& log, const std::vector<double>& times) {
  std::vector<double> d;
  d.reserve(times.size());
  for (const double t : times) {
    const auto row = std::find_if(log.rows.begin(), log.rows.end(),
                                  [&](const LogRow& r) { return r.t >= t - 1e-9; });
    d.push_back(row == log.rows.end() ? kNaN : row->command.errors.distance);
  }
  return d;
}

}  // namespace wmr

namespace wmr {

namespace {

std::string number(double value, int digits = 3) { return format_significant(value, digits); }

Verdict combine(int held, int parts) {
  if (held == parts) return Verdict::kHolds;
  return held == 0 ? Verdict::kDoesNotHold : Verdict::kQualified;
}

// Compares measures with their thresholds and remembers the ones a few per cent would flip.
class Judge {
 public:
  explicit Judge(const ClaimThresholds& th) : band_(th.marginal_band) {}

  bool below(const std::string& what, double value, double threshold) {
    if (std::abs(value - threshold) <= band_ * std::abs(threshold)) {
      marginal_.push_back(what + " " + number(value) + " against " + number(threshold));
    }
    return value < threshold;
  }
  std::vector<std::string> take() { return std::move(marginal_); }

 private:
  double band_;
  std::vector<std::string> marginal_;
};

double first_corner(const std::vector<double>& corners) {
  return corners.empty() ? 0.0 : corners.front();
}

// Longest visible alternation after the first corner: past the start pose's own transient, so
// that only what the path's disturbances excite is counted.
std::size_t visible_alternation(const RunLog& log, const std::vector<double>& corners,
                                const ClaimThresholds& th) {
  return longest_alternation(log, first_corner(corners), th.visible_e_theta);
}

// Whether e_theta oscillates after every corner.
bool oscillates_at_every_corner(const RunLog& log, const std::vector<double>& corners,
                                const ClaimThresholds& th) {
  return !corners.empty() && std::all_of(corners.begin(), corners.end(), [&](double c) {
    return e_theta_oscillates(log, c, c + th.corner_window, th.visible_e_theta);
  });
}

// The ratio of a measure at dt / 2 to its value at dt, or NaN without the halved run.
using LogMeasure = std::function<double(const RunLog&)>;

double halving_ratio(const LabelledRun& r, const LogMeasure& measure) {
  if (r.halved_dt == nullptr) return kNaN;
  const double at_dt = measure(*r.log);
  return at_dt > 0.0 ? measure(*r.halved_dt) / at_dt : kNaN;
}

// The ratios over runs, and whether every one of them marks a sampling effect.
struct Halving {
  std::vector<double> ratios;
  bool all_sampling = false;
};

Halving halving(const std::vector<LabelledRun>& runs, const LogMeasure& measure,
                const ClaimThresholds& th) {
  Halving h;
  h.all_sampling = !runs.empty();
  for (const LabelledRun& r : runs) {
    h.ratios.push_back(halving_ratio(r, measure));
    h.all_sampling &= h.ratios.back() <= th.halved_ratio;  // false for NaN too
  }
  return h;
}

std::string ratios_text(const std::vector<double>& ratios) {
  std::string text;
  for (const double r : ratios) text += (text.empty() ? "" : ", ") + number(r, 2);
  return text;
}

}  // namespace

const char* verdict_text(Verdict verdict) {
  switch (verdict) {
    case Verdict::kHolds:
      return "holds";
    case Verdict::kQualified:
      return "holds with qualification";
    case Verdict::kDoesNotHold:
      return "does not hold";
  }
  return "";
}

std::string verdict_label(const ClaimResult& result) {
  std::string label = verdict_text(result.verdict);
  std::string notes;
  for (const std::string& m : result.marginal) notes += (notes.empty() ? "" : "; ") + m;
  if (!notes.empty()) notes = "marginal: " + notes;
  std::string sampling;
  for (const std::string& e : result.sampling_effects) {
    sampling += (sampling.empty() ? "" : "; ") + e;
  }
  if (!sampling.empty()) {
    notes += (notes.empty() ? "" : "; ") + std::string("sampling effect, not counted: ") + sampling;
  }
  return notes.empty() ? label : label + " (" + notes + ")";
}

ClaimResult claim_all_tracked(const std::vector<LabelledRun>& runs, const ClaimThresholds& th) {
  Judge judge(th);
  int held = 0;
  std::string evidence = "RMS cross-track after the transient / final |e_l|:";
  for (const LabelledRun& r : runs) {
    const double rms = r.metrics->rms_cross_track_settled;
    const double final = std::abs(r.metrics->final_e_l);
    const bool tracked = judge.below(r.label + " RMS cross-track [m]", rms, th.tracked_cross_track);
    held += judge.below(r.label + " final |e_l| [m]", final, th.tracked_final_e_l) && tracked;
    evidence += " " + r.label + " " + number(rms) + " / " + number(final) + " m;";
  }
  return {combine(held, static_cast<int>(runs.size())), evidence, judge.take(), {}};
}

ClaimResult claim_mixed_tracked(const LabelledRun& run, const ClaimThresholds& th) {
  Judge judge(th);
  const double rms = run.metrics->rms_cross_track_settled;
  const double final = std::abs(run.metrics->final_e_l);
  const bool tracked = judge.below("RMS cross-track [m]", rms, th.tracked_cross_track);
  const bool held = judge.below("final |e_l| [m]", final, th.tracked_final_e_l) && tracked;
  return {held ? Verdict::kHolds : Verdict::kDoesNotHold,
          "RMS cross-track after " + number(run.metrics->transient) + " s " + number(rms) +
              " m, final |e_l| " + number(final) + " m",
          judge.take(),
          {}};
}

ClaimResult claim_e_l_decoupled(const std::vector<LabelledRun>& runs, const ClaimThresholds& th) {
  Judge judge(th);
  std::vector<const RunLog*> logs;
  logs.reserve(runs.size());
  for (const LabelledRun& r : runs) logs.push_back(r.log);
  const double ratio = e_l_spread(logs) / max_abs_e_l(logs);
  const bool holds = judge.below("spread over |e_l|", ratio, th.decoupled_spread);
  const bool qualified = judge.below("spread over |e_l|", ratio, th.decoupled_qualified);
  const Verdict v = holds       ? Verdict::kHolds
                    : qualified ? Verdict::kQualified
                                : Verdict::kDoesNotHold;
  return {v,
          "the e_l curves differ by at most " + number(e_l_spread(logs)) + " m, " +
              number(100 * ratio, 2) + " % of the largest |e_l| (" + number(max_abs_e_l(logs)) +
              " m)",
          judge.take(),
          {}};
}

ClaimResult claim_e_theta_small_growing_at_corners(const std::vector<LabelledRun>& runs,
                                                   const std::vector<double>& corners,
                                                   const ClaimThresholds& th) {
  Judge judge(th);
  int small = 0, growing = 0, oscillating = 0;
  std::string evidence;
  for (const LabelledRun& r : runs) {
    const double peak = max_abs_e_theta_from(*r.log, 1.0);
    small += judge.below(r.label + " max |e_theta| [rad]", peak, th.small_e_theta);
    const std::vector<double> peaks = corner_peaks(*r.log, corners, th.corner_window);
    growing += std::is_sorted(peaks.begin(), peaks.end());
    oscillating += oscillates_at_every_corner(*r.log, corners, th);
    evidence += " " + r.label + ": max " + number(peak) + " rad, corner peaks";
    for (const double p : peaks) evidence += " " + number(p, 2);
    evidence += ";";
  }
  const int n = static_cast<int>(runs.size());
  const auto last_peak = [&](const RunLog& log) {
    const std::vector<double> peaks = corner_peaks(log, corners, th.corner_window);
    return peaks.empty() ? 0.0 : peaks.back();
  };
  const Halving h = halving(runs, last_peak, th);
  std::vector<std::string> sampling;
  const bool growth_is_sampling = h.all_sampling && growing == n;
  if (growth_is_sampling) {
    sampling.push_back("the corner peaks halve with dt (last peak at dt/2 over at dt: " +
                       ratios_text(h.ratios) + "); they grow as d shrinks");
  }
  std::string d_text;
  if (!runs.empty()) {
    for (const double d : distances_at(*runs.front().log, corners)) {
      d_text += (d_text.empty() ? "" : ", ") + number(d, 2);
    }
  }
  // A part that is the hold's error is reported, but is not the law's and does not count.
  const int parts = (small == n) + (growing == n && !growth_is_sampling) + (oscillating == n);
  return {combine(parts, 3),
          "below 0.5 rad in " + std::to_string(small) + "/" + std::to_string(n) +
              " runs, corner peaks growing in " + std::to_string(growing) + "/" +
              std::to_string(n) + ", oscillating after every corner in " +
              std::to_string(oscillating) + "/" + std::to_string(n) + "; d at the corners " +
              d_text + " m;" + evidence,
          judge.take(), sampling};
}

namespace {

// RMS e_theta after the first second, per run, with the evidence sentence for claims 5, 7, 9.
std::vector<double> heading_rms(const std::vector<LabelledRun>& runs,
                                const std::vector<double>& corners, const ClaimThresholds& th,
                                std::string& evidence) {
  std::vector<double> rms;
  evidence = "RMS e_theta after 1 s / longest visible alternation after the first corner:";
  for (const LabelledRun& r : runs) {
    rms.push_back(rms_e_theta_from(*r.log, 1.0));
    evidence += " " + r.label + " " + number(rms.back()) + " rad / " +
                std::to_string(visible_alternation(*r.log, corners, th)) + " steps;";
  }
  return rms;
}

bool chatters(const LabelledRun& r, const std::vector<double>& corners, const ClaimThresholds& th) {
  return visible_alternation(*r.log, corners, th) >= th.chatter_run;
}

// Whether chattering at dt is gone at dt / 2 (the step-to-step alternation of a held step);
// if so, it is noted for the verdict.
bool note_chatter_halving(const LabelledRun& r, const std::vector<double>& corners,
                          const ClaimThresholds& th, std::vector<std::string>& sampling) {
  if (r.halved_dt == nullptr || !chatters(r, corners, th)) return false;
  const std::size_t halved = visible_alternation(*r.halved_dt, corners, th);
  if (halved >= th.chatter_run) return false;
  sampling.push_back(r.label + "'s chattering is gone at dt/2 (" + std::to_string(halved) +
                     " steps)");
  return true;
}

}  // namespace

ClaimResult claim_k_theta_effect(const std::vector<LabelledRun>& runs,
                                 const std::vector<double>& corners, const ClaimThresholds& th) {
  std::string evidence;
  const std::vector<double> rms = heading_rms(runs, corners, th, evidence);
  const bool smaller = std::is_sorted(rms.rbegin(), rms.rend());
  bool others_smooth = true;
  for (std::size_t i = 0; i + 1 < runs.size(); ++i)
    others_smooth &= !chatters(runs[i], corners, th);
  const bool largest_chatters = !runs.empty() && chatters(runs.back(), corners, th);
  std::vector<std::string> sampling;
  const bool chatter_is_sampling =
      !runs.empty() && note_chatter_halving(runs.back(), corners, th, sampling);
  return {combine(smaller + (largest_chatters && others_smooth && !chatter_is_sampling), 2),
          evidence,
          {},
          sampling};
}

ClaimResult claim_k_l_faster(const std::vector<LabelledRun>& runs) {
  std::vector<double> tau;
  std::string evidence = "time for e_l to fall to 1/e:";
  for (const LabelledRun& r : runs) {
    tau.push_back(e_l_time_constant(*r.log));
    evidence += " " + r.label + " " + number(tau.back()) + " s;";
  }
  bool faster = std::none_of(tau.begin(), tau.end(), [](double t) { return std::isnan(t); });
  for (std::size_t i = 0; faster && i + 1 < tau.size(); ++i) faster = tau[i + 1] < tau[i];
  return {faster ? Verdict::kHolds : Verdict::kDoesNotHold, evidence, {}, {}};
}

ClaimResult claim_k_l_e_theta(const std::vector<LabelledRun>& runs,
                              const std::vector<double>& corners, const ClaimThresholds& th) {
  std::string evidence;
  const std::vector<double> rms = heading_rms(runs, corners, th, evidence);
  const bool larger = std::is_sorted(rms.begin(), rms.end());
  int oscillating = 0;
  for (const LabelledRun& r : runs) oscillating += oscillates_at_every_corner(*r.log, corners, th);
  const bool all_oscillate = oscillating == static_cast<int>(runs.size());
  const std::size_t n = runs.size();
  const bool chatter =
      n >= 2 && chatters(runs[n - 1], corners, th) && chatters(runs[n - 2], corners, th);
  std::vector<std::string> sampling;
  const auto rms_after_1s = [](const RunLog& log) { return rms_e_theta_from(log, 1.0); };
  const Halving h = halving(runs, rms_after_1s, th);
  const bool growth_is_sampling = larger && h.all_sampling;
  if (growth_is_sampling) {
    sampling.push_back("RMS e_theta halves with dt (at dt/2 over at dt: " + ratios_text(h.ratios) +
                       ")");
  }
  bool chatter_is_sampling = false;
  for (std::size_t i = n >= 2 ? n - 2 : 0; i < n; ++i) {
    chatter_is_sampling |= note_chatter_halving(runs[i], corners, th, sampling);
  }
  evidence += " oscillating after every corner in " + std::to_string(oscillating) + "/" +
              std::to_string(n) + ";";
  // Parts that are the hold's errors are reported, but are not the law's and do not count.
  return {
      combine((larger && !growth_is_sampling) + all_oscillate + (chatter && !chatter_is_sampling),
              3),
      evidence,
      {},
      sampling};
}

namespace {

// A share of rows as a percentage: whole per cent, with a decimal below 10 %.
std::string percent_text(double share) {
  return format_fixed(100 * share, 100 * share < 10 ? 1 : 0);
}

}  // namespace

bool ConvergenceReading::converged(const ClaimThresholds& th) const { return why_not(th).empty(); }

std::string ConvergenceReading::why_not(const ClaimThresholds& th) const {
  std::vector<std::string> reasons;
  if (failed) reasons.push_back("the run stopped");
  if (limited_share > 0.0) {
    reasons.push_back("the wheel limit acts in " + percent_text(limited_share) + " % of the rows");
  }
  if (saturated_share > 0.0) {
    reasons.push_back("the motors are at their torque limit in " + percent_text(saturated_share) +
                      " % of the rows");
  }
  if (!(final_e_l < th.tracked_final_e_l)) {
    reasons.push_back("|e_l| reaches " + number(final_e_l) + " m");
  }
  if (!(final_e_theta < th.settled_e_theta)) {
    reasons.push_back("|e_theta| reaches " + number(final_e_theta) + " rad");
  }
  if (e_l_trend > th.visible_e_l)
    reasons.push_back("mean |e_l| grows by " + number(e_l_trend) + " m");
  if (e_theta_trend > th.visible_e_theta) {
    reasons.push_back("mean |e_theta| grows by " + number(e_theta_trend) + " rad");
  }
  if (alternation >= th.convergence_window / 4) {
    reasons.push_back("e_theta alternates visibly for " + number(alternation) + " s");
  }
  if (alternation_grows) {
    // Named on the error it grew on (e_theta's first, when both did).
    const bool on_heading = later_alternation > earlier_alternation;
    reasons.push_back("its alternating component grows (on " +
                      (on_heading ? "e_theta from " + number(earlier_alternation) + " to " +
                                        number(later_alternation) + " rad)"
                                  : "e_l from " + number(earlier_e_l_alternation) + " to " +
                                        number(later_e_l_alternation) + " m)"));
  }
  std::string text;
  for (std::size_t i = 0; i < reasons.size(); ++i) text += (i ? ", " : "") + reasons[i];
  return text;
}

ConvergenceReading read_convergence(const RunLog& log, const ClaimThresholds& th) {
  ConvergenceReading r;
  r.failed = log.failure.has_value();
  if (log.rows.empty()) {
    r.failed = true;
    return r;
  }
  const double end = log.rows.back().t;
  const double from = end - th.convergence_window;
  const double middle = end - th.convergence_window / 2;
  const std::size_t saturation = log.extra_column("torque_saturation");
  double sum_e_l[2] = {0, 0}, sum_e_theta[2] = {0, 0};
  std::size_t rows[2] = {0, 0}, limited = 0, saturated = 0;
  for (std::size_t k = 0; k < log.rows.size(); ++k) {
    const LogRow& row = log.rows[k];
    if (row.t < from) continue;
    if (!std::isfinite(row.command.errors.e_l) || !std::isfinite(row.command.errors.e_theta)) {
      r.failed = true;  // a NaN would slip through every comparison below
      return r;
    }
    const int half = row.t >= middle ? 1 : 0;
    ++rows[half];
    sum_e_l[half] += std::abs(row.command.errors.e_l);
    sum_e_theta[half] += std::abs(row.command.errors.e_theta);
    if (half == 0) continue;
    r.final_e_l = std::max(r.final_e_l, std::abs(row.command.errors.e_l));
    r.final_e_theta = std::max(r.final_e_theta, std::abs(row.command.errors.e_theta));
    limited += row.command.limited() ? 1 : 0;
    if (saturation < log.extra_names.size()) saturated += log.extras_of(k)[saturation] > 0.0;
  }
  if (rows[0] == 0 || rows[1] == 0) {
    r.failed = true;  // too short to read
    return r;
  }
  const auto mean = [&](const double* sums, int half) {
    return sums[half] / static_cast<double>(rows[half]);
  };
  r.e_l_trend = mean(sum_e_l, 1) - mean(sum_e_l, 0);
  r.e_theta_trend = mean(sum_e_theta, 1) - mean(sum_e_theta, 0);
  r.limited_share = static_cast<double>(limited) / static_cast<double>(rows[1]);
  r.saturated_share = static_cast<double>(saturated) / static_cast<double>(rows[1]);
  const double dt = log.rows.size() > 1 ? log.rows[1].t - log.rows[0].t : 0.0;
  r.alternation = dt * static_cast<double>(longest_alternation(log, from, th.visible_e_theta));
  const StabilityReading growth = read_stability(log, from);
  r.earlier_alternation = growth.earlier_alternation;
  r.later_alternation = growth.later_alternation;
  r.earlier_e_l_alternation = growth.earlier_e_l_alternation;
  r.later_e_l_alternation = growth.later_e_l_alternation;
  r.alternation_grows = growth.grows();
  return r;
}

double swing_end(const RunLog& log, double from, double saturation_from, double visible) {
  const std::size_t saturation = log.extra_column("torque_saturation");
  const bool has_saturation = saturation < log.extra_names.size();
  double end = from;
  for (std::size_t i = 0; i < log.rows.size(); ++i) {
    const LogRow& row = log.rows[i];
    if (row.t < from) continue;
    const bool saturated =
        has_saturation && row.t >= saturation_from && log.extras_of(i)[saturation] > 0.0;
    if (std::abs(row.command.errors.e_theta) > visible || saturated) end = row.t;
  }
  return end;
}

ClaimResult claim_converges_iff_negative(const ConvergenceRuns& runs, const ClaimThresholds& th) {
  const ConvergenceReading inside = read_convergence(*runs.inside.log, th);
  const ConvergenceReading outside = read_convergence(*runs.outside.log, th);
  const auto verdict_of = [&](const std::string& label, const ConvergenceReading& r) {
    return label + (r.converged(th) ? " converges" : " does not converge (" + r.why_not(th) + ")");
  };
  // Pushed, R starts ahead of the carrot (hitch angle pi); the robot has turned round once R
  // trails it again.
  double trails_again = kNaN;
  for (const LogRow& row : runs.pushed.log->rows) {
    if (row.t > runs.reversal && std::abs(hitch_angle(row)) < 0.1) {
      trails_again = row.t;
      break;
    }
  }
  const double e_after = max_abs_e_theta_from(*runs.pushed.log, runs.reversal + 1.0);
  std::string evidence = "analytic discrete-time limit k_theta > " + number(runs.limit) +
                         " 1/s at d = rho; over the last " + number(th.convergence_window) +
                         " s of " + number(runs.inside.log->rows.back().t) + ": " +
                         verdict_of(runs.inside.label, inside) + ", " +
                         verdict_of(runs.outside.label, outside) + "; ";
  bool refuted = !outside.converged(th);
  if (const PlantLimit* p = runs.plant_limit; p != nullptr && p->scanned > 0) {
    const std::string scan = "scanned in steps of " + format_number(p->step) + " from " +
                             format_number(p->gentlest) + " on";
    if (p->gentle_gain_fails) {
      refuted = true;
      evidence += "on this plant even k_theta = " + format_number(p->first_failing) +
                  " does not converge (" + p->failing_run.why_not(th) + "); ";
    } else if (p->failing == 0) {
      evidence += "every gain " + scan + " converges; ";
    } else {
      refuted = true;
      evidence += "on this plant's own scan the first gain that does not converge is " +
                  format_number(p->first_failing) + " (" + p->failing_run.why_not(th) +
                  "), the one before it converging with d settling at " +
                  number(p->settled_distance) + " m, where the held step's limit is " +
                  number(p->pulled_limit);
      if (p->wheel_lag > 0.0) {
        evidence += " and, with the wheels' " + number(1000 * p->wheel_lag, 2) + " ms lag, " +
                    number(p->lagged_limit);
      }
      evidence += p->monotone()
                      ? "; every steeper gain of the scan fails too; "
                      : "; past it " + std::to_string(p->failing) + " of " +
                            std::to_string(p->scanned) + " gains fail, and gains as steep as " +
                            format_number(p->steepest_converging) +
                            " converge again: a chaotic band, not a boundary; ";
    }
  }
  evidence += "pushed by the reversed carrot, the errors stay converged (max |e_theta| " +
              number(e_after) +
              " rad after the reversal) while the hitch angle leaves pi: R, ahead of the carrot "
              "at the reversal (" +
              number(runs.reversal) + " s), trails it again from " + number(trails_again) +
              " s, the robot having turned round";
  // The claim says every negative K converges: a negative K that does not converge refutes
  // its "if"; a converging run inside the limit is what its "only if" direction leaves intact.
  const Verdict v = refuted ? Verdict::kDoesNotHold
                            : (inside.converged(th) ? Verdict::kHolds : Verdict::kQualified);
  return {v, evidence, {}, {}};
}

ClaimResult claim_e_theta_worse_with_k_theta(const std::vector<LabelledRun>& runs) {
  std::vector<double> rms;
  std::string evidence = "RMS e_theta after 1 s:";
  int worse = 0;
  for (const LabelledRun& r : runs) {
    rms.push_back(rms_e_theta_from(*r.log, 1.0));
    evidence += " " + r.label + " " + number(rms.back()) + " rad;";
    if (rms.size() >= 2) worse += rms.back() > rms[rms.size() - 2];
  }
  const int steps = static_cast<int>(runs.size()) - 1;
  evidence += " it grows in " + std::to_string(worse) + " of " + std::to_string(steps) +
              " steps of |k_theta|";
  return {combine(worse, std::max(steps, 1)), evidence, {}, {}};
}

}  // namespace wmr

namespace wmr {

double hitch_angle(const LogRow& row) {
  const Vec2 offset = row.pose.position() - row.reference.position;
  const Vec2 behind = -row.reference.velocity;
  return std::atan2(behind.x() * offset.y() - behind.y() * offset.x(), behind.dot(offset));
}

double exponential_rate(const RunLog& log, double from, double to, double lower, double upper,
                        double (*x)(const LogRow&)) {
  double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (const LogRow& row : log.rows) {
    if (row.t < from || row.t > to) continue;
    const double value = std::abs(x(row));
    if (!(value > lower && value < upper)) continue;
    const double y = std::log(value);
    n += 1;
    st += row.t;
    sy += y;
    stt += row.t * row.t;
    sty += row.t * y;
  }
  if (n < 3) return kNaN;
  return (n * sty - st * sy) / (n * stt - st * st);
}

}  // namespace wmr
