#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/format.hpp"
#include "paper/report/report.hpp"

namespace wmr::reproduce {

std::string plant_title(std::size_t plant) {
  const std::string& name = kReportPlants.at(plant);
  if (name == "bullet") return "Bullet";
  if (name == "mujoco") return "MuJoCo";
  return name;
}

std::string fixed(double value, int digits) { return format_fixed(value, digits); }

double channel_mean(const PlantRun& run, std::string_view channel) {
  const ChannelSummary* c = run.channel(channel);
  return c ? c->mean : std::nan("");
}

double channel_max(const PlantRun& run, std::string_view channel) {
  const ChannelSummary* c = run.channel(channel);
  return c ? c->max_abs : std::nan("");
}

std::string metrics_table(const std::vector<Variant>& variants) {
  std::ostringstream md;
  md << "| run | plant | RMS cross-track after 10 s [m] | final e_l [m] | max abs e_theta after 1 "
        "s [rad] | RMS e_theta after 1 s [rad] | longest visible alternation after 5 s [steps] | "
        "e_l time "
        "constant [s] | motors saturated |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Variant& v : variants) {
    for (const PlantRun& p : v.run.plants) {
      const double saturation = channel_mean(p, "torque_saturation");
      md << "| " << v.label << " | " << p.log.plant << " | "
         << fixed(p.metrics.rms_cross_track_settled) << " | " << fixed(p.metrics.final_e_l) << " | "
         << fixed(max_abs_e_theta_from(p.log, 1.0)) << " | " << fixed(rms_e_theta_from(p.log, 1.0))
         << " | " << longest_alternation(p.log, 5.0, ClaimThresholds{}.visible_e_theta) << " | "
         << fixed(e_l_time_constant(p.log), 2) << " | "
         << (std::isnan(saturation) ? "-" : fixed(100 * saturation, 1) + " %") << " |\n";
    }
  }
  return as_block(md.str());
}

namespace {

// The heading's swing over [from, to) [s] of one plant's run: the RMS of e_theta about its mean
// [rad], its frequency from the zero crossings about that mean [Hz], and the share of rows in
// which a motor was at its torque limit (NaN without the channel).
struct Swing {
  double rms = 0.0;
  double frequency = 0.0;
  double saturated = std::nan("");
};

Swing swing_of(const RunLog& log, double from, double to) {
  std::vector<double> e_theta;
  std::vector<double> saturation;
  const std::size_t column = log.extra_column("torque_saturation");
  for (std::size_t k = 0; k < log.rows.size(); ++k) {
    if (log.rows[k].t < from || log.rows[k].t >= to) continue;
    e_theta.push_back(log.rows[k].command.errors.e_theta);
    if (column < log.extra_names.size()) saturation.push_back(log.extras_of(k)[column]);
  }
  Swing swing;
  if (e_theta.size() < 2) return swing;
  double mean = 0.0;
  for (const double e : e_theta) mean += e / static_cast<double>(e_theta.size());
  std::size_t crossings = 0;
  for (std::size_t k = 0; k < e_theta.size(); ++k) {
    swing.rms += (e_theta[k] - mean) * (e_theta[k] - mean) / static_cast<double>(e_theta.size());
    if (k > 0 && (e_theta[k] - mean) * (e_theta[k - 1] - mean) < 0.0) ++crossings;
  }
  swing.rms = std::sqrt(swing.rms);
  // Two crossings a cycle, over the rows read (a run that stopped early has fewer).
  const double step = log.rows.size() > 1 ? log.rows[1].t - log.rows[0].t : 0.0;  // [s]
  const double span = std::min(to - from, step * static_cast<double>(e_theta.size()));
  swing.frequency = span > 0.0 ? 0.5 * static_cast<double>(crossings) / span : 0.0;
  if (!saturation.empty()) {
    swing.saturated = 0.0;
    for (const double share : saturation) swing.saturated += share > 0.0 ? 1.0 : 0.0;
    swing.saturated /= static_cast<double>(saturation.size());
  }
  return swing;
}

}  // namespace

std::string corner_swing_table(const Variant& v, const std::vector<double>& corners) {
  const ClaimThresholds th;
  std::ostringstream md;
  md << "| plant | corner [s] | RMS of e_theta about its mean [rad] | its frequency [Hz] | rows "
        "with a motor at its torque limit |\n|---|---|---|---|---|\n";
  for (const PlantRun& p : v.run.plants) {
    for (const double corner : corners) {
      const Swing s = swing_of(p.log, corner + kSwingDelay, corner + kSwingDelay + kSwingWindow);
      // A frequency only where the swing is visible: a decaying error crosses its mean too.
      md << "| " << p.log.plant << " | " << format_number(corner) << " | " << fixed(s.rms) << " | "
         << (s.rms > th.visible_e_theta ? fixed(s.frequency, 2) : std::string("-")) << " | "
         << (std::isnan(s.saturated) ? "-" : fixed(100 * s.saturated, 0) + " %") << " |\n";
    }
  }
  return as_block(md.str());
}

std::string first_failures_table(const ConvergenceVariants& c) {
  std::ostringstream md;
  const double half_window = 0.5 * ClaimThresholds{}.convergence_window;  // [s]
  md << "| plant | run [s] | first failing k_theta [1/s] | heading swings after the last corner "
        "[s] | largest abs(e_l) over the last "
     << format_number(half_window)
     << " s [m] | gains failing | steepest converging [1/s] |\n|---|---|---|---|---|---|---|\n";
  const auto row = [&](std::size_t plant, const PlantLimit& limit) {
    md << "| " << plant_title(plant) << " | " << format_number(limit.duration) << " | ";
    if (limit.failing == 0) {
      md << "none | - | - | 0 of " << limit.scanned << " | "
         << format_number(limit.steepest_converging) << " |\n";
      return;
    }
    md << format_number(limit.first_failing) << " | "
       << (limit.failing_run.failed          ? std::string("stopped")
           : std::isnan(limit.failing_swing) ? std::string("-")
                                             : fixed(limit.failing_swing, 1))
       << " | " << fixed(limit.failing_run.final_e_l, 3) << " | " << limit.failing << " of "
       << limit.scanned << " | "
       << (limit.gentle_gain_fails ? std::string("-") : format_number(limit.steepest_converging))
       << " |\n";
  };
  for (std::size_t plant = 0; plant < c.limits.size(); ++plant) {
    row(plant, c.limits[plant]);
    if (plant < c.longer_limits.size()) row(plant, c.longer_limits[plant]);
  }
  return as_block(md.str());
}

namespace {

// The statement of each claim as the report prints it, in the paper's order. (One literal a
// line, however long: a literal split in two reads as a missing comma.)
// clang-format off
constexpr const char* kClaimStatements[] = {
    "1. All four Fig. 5 trajectories are tracked with K = diag(-0.1, -2).",
    "2. The mixed trajectory is tracked after a transient.",
    "3. The e_l curves are nearly the same for every k_theta: e_l is decoupled from e_theta.",
    "4. abs(e_theta) stays below 0.5 rad, grows with time, and oscillates at the sharp corners.",
    "5. A larger abs(k_theta) gives a smaller e_theta, but k_theta = -35 chatters.",
    "6. A larger abs(k_l) gives a faster e_l transient.",
    "7. A larger abs(k_l) gives a larger, oscillating e_theta, with chattering at k_l = -0.5 and -1.0.",
    "8. Eq. (11): the errors converge if and only if K < 0.",
    "9. The conclusion: the performance of e_theta gets worse as abs(k_theta) grows.",
};
// clang-format on

constexpr std::size_t kConvergenceClaim = 7;  // claim 8, which reads its own runs

}  // namespace

ClaimResult judge_claim(std::size_t claim, const FormResults& r, std::size_t plant,
                        const std::vector<double>& corners, const ClaimThresholds& th) {
  switch (claim) {
    case 0:
      return claim_all_tracked(labelled(r.fig5, plant), th);
    case 1:
      return claim_mixed_tracked(labelled(r.fig6, plant).front(), th);
    case 2:
      return claim_e_l_decoupled(labelled(r.fig7, plant), th);
    case 3:
      return claim_e_theta_small_growing_at_corners(labelled(r.fig7, plant, &r.fig7_halved_dt),
                                                    corners, th);
    case 4:
      return claim_k_theta_effect(labelled(r.fig7, plant, &r.fig7_halved_dt), corners, th);
    case 5:
      return claim_k_l_faster(labelled(r.fig8, plant));
    case 6:
      return claim_k_l_e_theta(labelled(r.fig8, plant, &r.fig8_halved_dt), corners, th);
    default:
      return claim_e_theta_worse_with_k_theta(labelled(r.fig7, plant));
  }
}

namespace {

// Whether the two engines' verdicts agree: where they do not, the physics robot's verdict is an
// engine's, and neither can be taken for the robot's.
std::string engines_line(const std::vector<Verdict>& verdicts) {
  std::vector<std::size_t> engines;
  for (std::size_t plant = 0; plant < kReportPlants.size(); ++plant) {
    if (kReportPlants[plant] != "kinematic") engines.push_back(plant);
  }
  if (engines.size() < 2) return "";
  const bool agree = std::all_of(engines.begin(), engines.end(), [&](std::size_t p) {
    return verdicts[p] == verdicts[engines.front()];
  });
  return agree ? "- the engines agree on the physics robot's verdict.\n"
               : "- the engines disagree: the physics robot's verdict here is an engine effect, "
                 "not the robot's.\n";
}

// Whether the engines' scans fail first at the same gain: a verdict both share can still
// rest on limits an engine moves.
// "Bullet -36.75, MuJoCo -33.75": each engine's first failing gain in `limits`, "none" where
// every gain converged.
std::string engines_first_failing(const std::vector<PlantLimit>& limits) {
  std::string text;
  for (std::size_t plant = 0; plant < kReportPlants.size() && plant < limits.size(); ++plant) {
    if (kReportPlants[plant] == "kinematic") continue;
    const PlantLimit& limit = limits[plant];
    text += (text.empty() ? "" : ", ") + std::string(plant_title(plant)) + " " +
            (limit.failing == 0 ? std::string("none") : format_number(limit.first_failing));
  }
  return text;
}

std::string engine_limits_line(const ConvergenceVariants& c) {
  std::vector<const PlantLimit*> engines;
  bool chaotic = false;
  for (std::size_t plant = 0; plant < kReportPlants.size() && plant < c.limits.size(); ++plant) {
    if (kReportPlants[plant] == "kinematic") continue;
    const PlantLimit& limit = c.limits[plant];
    if (limit.gentle_gain_fails || limit.failing == 0) return "";
    engines.push_back(&limit);
    chaotic = chaotic || !limit.monotone();
  }
  if (engines.size() != 2) return "";
  const std::string text = engines_first_failing(c.limits);
  const double gap = std::abs(engines[0]->first_failing - engines[1]->first_failing);
  std::string line = gap <= engines[0]->step
                         ? "- the engines' scans fail first at the same gain (" + text + ")"
                         : "- the engines' scans fail first " + format_significant(gap, 2) +
                               " 1/s apart (" + text + ")";
  if (chaotic) {
    line +=
        "; past it the verdicts interleave, so neither gain is a limit: where the loop "
        "gives way on the physics robot is not a number this reading can give";
    const std::string longer = engines_first_failing(c.longer_limits);
    if (!longer.empty()) {
      line += "; over " + format_number(c.longer_limits.front().duration) +
              " s the scans fail first at " + longer +
              " (the first failures are long swings, not limits: see below)";
    }
  } else if (gap > engines[0]->step) {
    line += ": where the limit lies is an engine effect until the difference is explained";
  }
  return line + ".\n";
}

ClaimResult judge_convergence(const ConvergenceVariants& c, std::size_t plant,
                              const ClaimThresholds& th) {
  const std::vector<LabelledRun> straddling = labelled(c.straddling, plant);
  return claim_converges_iff_negative(
      {straddling.at(0), straddling.at(1), labelled(c.pushed, plant).at(0), c.limit, c.reversal,
       plant < c.limits.size() ? &c.limits[plant] : nullptr},
      th);
}

}  // namespace

std::string claims_table(const FormResults& results, const ConvergenceVariants& convergence,
                         const std::vector<double>& corners, const ClaimThresholds& thresholds) {
  std::ostringstream md;
  for (std::size_t claim = 0; claim < std::size(kClaimStatements); ++claim) {
    md << "**" << kClaimStatements[claim] << "**\n\n";
    std::vector<Verdict> verdicts;
    for (std::size_t plant = 0; plant < kReportPlants.size(); ++plant) {
      const ClaimResult result = claim == kConvergenceClaim
                                     ? judge_convergence(convergence, plant, thresholds)
                                     : judge_claim(claim < kConvergenceClaim ? claim : claim - 1,
                                                   results, plant, corners, thresholds);
      md << "- " << plant_title(plant) << ": **" << verdict_label(result) << "**. "
         << result.evidence << "\n";
      verdicts.push_back(result.verdict);
    }
    md << engines_line(verdicts);
    if (claim == kConvergenceClaim) md << engine_limits_line(convergence);
    md << "\n";
  }
  return as_block(md.str());
}

}  // namespace wmr::reproduce
