#include "experiment/claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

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

namespace {

std::string number(double value, int digits = 3) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

Verdict combine(int held, int parts) {
  if (held == parts) return Verdict::kHolds;
  return held == 0 ? Verdict::kDoesNotHold : Verdict::kQualified;
}

// The largest |e_theta| in [corner, corner + 2 s) for each corner.
std::vector<double> corner_peaks(const RunLog& log, const std::vector<double>& corners) {
  std::vector<double> peaks;
  for (const double c : corners) {
    double peak = 0.0;
    for (const LogRow& row : log.rows) {
      if (row.t >= c && row.t < c + 2.0)
        peak = std::max(peak, std::abs(row.command.errors.e_theta));
    }
    peaks.push_back(peak);
  }
  return peaks;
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

ClaimResult claim_all_tracked(const std::vector<LabelledRun>& runs, const ClaimThresholds& th) {
  int held = 0;
  std::string evidence = "RMS cross-track after the transient / final |e_l|:";
  for (const LabelledRun& r : runs) {
    const double rms = r.metrics->rms_cross_track_settled;
    const double final = std::abs(r.metrics->final_e_l);
    held += rms < th.tracked_cross_track && final < th.tracked_final_e_l;
    evidence += " " + r.label + " " + number(rms) + " / " + number(final) + " m;";
  }
  return {combine(held, static_cast<int>(runs.size())), evidence};
}

ClaimResult claim_mixed_tracked(const LabelledRun& run, const ClaimThresholds& th) {
  const double rms = run.metrics->rms_cross_track_settled;
  const double final = std::abs(run.metrics->final_e_l);
  const bool held = rms < th.tracked_cross_track && final < th.tracked_final_e_l;
  return {held ? Verdict::kHolds : Verdict::kDoesNotHold,
          "RMS cross-track after " + number(run.metrics->transient) + " s " + number(rms) +
              " m, final |e_l| " + number(final) + " m"};
}

ClaimResult claim_e_l_decoupled(const std::vector<LabelledRun>& runs, const ClaimThresholds& th) {
  std::vector<const RunLog*> logs;
  logs.reserve(runs.size());
  for (const LabelledRun& r : runs) logs.push_back(r.log);
  const double ratio = e_l_spread(logs) / max_abs_e_l(logs);
  const Verdict v = ratio < th.decoupled_spread      ? Verdict::kHolds
                    : ratio < th.decoupled_qualified ? Verdict::kQualified
                                                     : Verdict::kDoesNotHold;
  return {v, "the e_l curves differ by at most " + number(e_l_spread(logs)) + " m, " +
                 number(100 * ratio, 2) + " % of the largest |e_l| (" + number(max_abs_e_l(logs)) +
                 " m)"};
}

ClaimResult claim_e_theta_small_growing_at_corners(const std::vector<LabelledRun>& runs,
                                                   const std::vector<double>& corners,
                                                   const ClaimThresholds& th) {
  int small = 0, growing = 0, at_corners = 0;
  std::string evidence;
  for (const LabelledRun& r : runs) {
    const double peak = max_abs_e_theta_from(*r.log, 1.0);
    small += peak < th.small_e_theta;
    const std::vector<double> peaks = corner_peaks(*r.log, corners);
    growing += std::is_sorted(peaks.begin(), peaks.end());
    // The four largest peaks after the first second come within 2 s after a corner.
    bool near = true;
    for (const double t : e_theta_peak_times(*r.log, 1.0, corners.size())) {
      near &= std::any_of(corners.begin(), corners.end(),
                          [&](double c) { return t >= c && t < c + 2.0; });
    }
    at_corners += near;
    evidence += " " + r.label + ": max " + number(peak) + " rad, corner peaks";
    for (const double p : peaks) evidence += " " + number(p, 2);
    evidence += ";";
  }
  const int n = static_cast<int>(runs.size());
  const int parts = (small == n) + (growing == n) + (at_corners == n);
  return {combine(parts, 3), "below 0.5 rad in " + std::to_string(small) + "/" + std::to_string(n) +
                                 " runs, corner peaks growing in " + std::to_string(growing) + "/" +
                                 std::to_string(n) + ", largest peaks at corners in " +
                                 std::to_string(at_corners) + "/" + std::to_string(n) + ";" +
                                 evidence};
}

namespace {

// RMS e_theta after the first second, per run, with the evidence sentence for claims 5 and 7.
std::vector<double> heading_rms(const std::vector<LabelledRun>& runs, std::string& evidence) {
  std::vector<double> rms;
  evidence = "RMS e_theta after 1 s / longest alternation:";
  for (const LabelledRun& r : runs) {
    rms.push_back(rms_e_theta_from(*r.log, 1.0));
    evidence += " " + r.label + " " + number(rms.back()) + " rad / " +
                std::to_string(longest_alternation(*r.log, 1.0)) + " steps;";
  }
  return rms;
}

}  // namespace

ClaimResult claim_k_theta_effect(const std::vector<LabelledRun>& runs, const ClaimThresholds& th) {
  std::string evidence;
  const std::vector<double> rms = heading_rms(runs, evidence);
  const bool smaller = std::is_sorted(rms.rbegin(), rms.rend());
  bool others_smooth = true;
  for (std::size_t i = 0; i + 1 < runs.size(); ++i) {
    others_smooth &= longest_alternation(*runs[i].log, 1.0) < th.chatter_run;
  }
  const bool largest_chatters = longest_alternation(*runs.back().log, 1.0) >= th.chatter_run;
  return {combine(smaller + (largest_chatters && others_smooth), 2), evidence};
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
  return {faster ? Verdict::kHolds : Verdict::kDoesNotHold, evidence};
}

ClaimResult claim_k_l_e_theta(const std::vector<LabelledRun>& runs, const ClaimThresholds& th) {
  std::string evidence;
  const std::vector<double> rms = heading_rms(runs, evidence);
  const bool larger = std::is_sorted(rms.begin(), rms.end());
  const std::size_t n = runs.size();
  const bool chatter = n >= 2 && longest_alternation(*runs[n - 1].log, 1.0) >= th.chatter_run &&
                       longest_alternation(*runs[n - 2].log, 1.0) >= th.chatter_run;
  return {combine(larger + chatter, 2), evidence};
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
