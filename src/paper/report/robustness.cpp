#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/format.hpp"
#include "paper/delayed_loop.hpp"
#include "paper/report/report.hpp"
#include "paper/stability_limit.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr::reproduce {

namespace {

// The settings whose limit and kinematic RMS cross-track the prose quotes.
const std::vector<std::string> kQuoted{"none",         "latency_1",   "latency_2",
                                       "ticks_1024",   "noise",       "r_plus_true",
                                       "r_minus_true", "b_plus_true", "r_plus_odometry"};

// A limit has moved when it is more than this fraction of the ideal one away from it: several
// bisection resolutions, and more than a 2 % scaling of the gain moves it.
constexpr double kMovedFraction = 0.05;

// One sensor setting of the table: its overrides of mixed.yaml and the heading loop's analytic
// limit [1/s] at the pulled equilibrium (NaN where the linearisation has none to give).
struct SensorSetting {
  std::string key;  // names its placeholders: robustness_limit_<key>, robustness_rms_<key>
  std::string label;
  std::vector<Override> overrides;
  double analytic_limit = 0.0;
};

// The loop the mixed path settles to: its carrot speed [m/s], rho [m] and period [s], with
// P_n's limits at the table's latencies found once (each is a search over 2000 gains).
class PulledLoop {
 public:
  PulledLoop(double speed, double rho, double dt) : speed_(speed), rho_(rho), dt_(dt) {
    for (std::size_t n = 0; n < by_latency_.size(); ++n) {
      by_latency_[n] = delayed_k_theta_limit(static_cast<int>(n), speed, rho, dt).k_theta;
    }
  }
  double dt() const { return dt_; }
  // P_n's limit (paper/delayed_loop.hpp) with `samples` of latency and the turn ratio g.
  double limit(int samples, double turn_ratio = 1.0) const {
    if (turn_ratio == 1.0 && samples >= 0 && samples < static_cast<int>(by_latency_.size())) {
      return by_latency_[static_cast<std::size_t>(samples)];
    }
    return delayed_k_theta_limit(samples, speed_, rho_, dt_, turn_ratio).k_theta;
  }

 private:
  double speed_, rho_, dt_;
  std::array<double, 3> by_latency_{};  // n = 0, 1, 2
};

// A controller that believes the track width b' turns the true robot b'/b as fast as it means
// to (both its feedforward and its feedback), which is P_n's turn ratio when the true pose is
// fed back. A wrong r also makes it drive at r/r' of its command, which moves the equilibrium
// to D = rho + V (1 - r'/r) / k_l (0 or 2 rho here) and changes one feedforward term: no limit
// of this linearisation. Odometry with the same belief undoes either: it reports the motion the
// controller asked for.
double miscalibrated_limit(const PulledLoop& loop, bool radius, double scale, bool odometry) {
  if (odometry) return loop.limit(0);
  return radius ? std::nan("") : loop.limit(0, scale);
}

std::vector<SensorSetting> sensor_settings(const PulledLoop& loop) {
  const Override odometry{"physics.feedback", "odometry"};
  std::vector<SensorSetting> settings{
      {"none", "none (the true pose)", {}, loop.limit(0)},
      {"latency_1", "latency 1 sample", {{"sensors.latency", "1"}}, loop.limit(1)},
      {"latency_2", "latency 2 samples", {{"sensors.latency", "2"}}, loop.limit(2)},
      {"odometry", "odometry, ideal encoders", {odometry}, loop.limit(0)},
      {"ticks_1024",
       "encoders 1024 ticks/rev",
       {{"sensors.encoder_resolution", "1024"}},
       loop.limit(0)},
      {"ticks_4096",
       "encoders 4096 ticks/rev",
       {{"sensors.encoder_resolution", "4096"}},
       loop.limit(0)},
      {"noise", "encoder noise 0.003 rad", {{"sensors.encoder_noise", "0.003"}}, loop.limit(0)},
  };
  for (const bool with_odometry : {false, true}) {
    for (const auto& [key, name] :
         {std::pair{"wheel_radius_scale", "r"}, std::pair{"track_width_scale", "b"}}) {
      for (const double scale : {1.02, 0.98}) {
        std::vector<Override> o{{std::string("robot.calibration.") + key, format_number(scale)}};
        if (with_odometry) o.push_back(odometry);
        const bool radius = std::string(key) == "wheel_radius_scale";
        settings.push_back({std::string(name) + (scale > 1.0 ? "_plus" : "_minus") +
                                (with_odometry ? "_odometry" : "_true"),
                            std::string(name) + (scale > 1.0 ? " +2 %" : " -2 %") +
                                (with_odometry ? ", odometry" : ", true pose"),
                            std::move(o), miscalibrated_limit(loop, radius, scale, with_odometry)});
      }
    }
  }
  return settings;
}

// Stable by the report's one stability reading (StabilityReading, paper/stability_limit.hpp),
// the stability section's on the mixed path: over the run's final kSettledWindow, the
// alternating component of e_theta and e_l does not grow from the first half to the second,
// the wheel limit does not act in the second half, and the run does not stop. No size
// threshold is involved.
bool stable_at(const ReportContext& ctx, const SensorSetting& setting, double k_theta) {
  std::vector<Override> o = setting.overrides;
  o.push_back({"controller.k_theta", format_number(k_theta)});
  const Scenario s = load_scenario(ctx.scenarios / "mixed.yaml", o);
  const ScenarioRun run = run_report_scenario(ctx, s, {"kinematic"});
  return !read_stability(run.plants[0].log, s.timing.duration - kSettledWindow).unstable();
}

constexpr const char* kNoReading = "no reading (encoders)";
constexpr double kMostStable = -2.0;    // [1/s], Fig. 5's gain, far inside every bound
constexpr double kLeastStable = -80.0;  // [1/s], twice the ideal loop's bound at dt = 0.05 s
constexpr double kResolution = 0.1;     // [1/s]
constexpr int kMaxBisections = 12;      // (78 / 0.1) < 2^10
constexpr int kInteriorChecks = 8;      // gains judged on each side of the bracket

// The most negative k_theta that passes stable_at on the kinematic plant, found by bisection to
// kResolution, as text: "< -80" when the whole range passes, "> -2" when none of it does,
// "not monotone" when a gain checked inside the range reads as the other side of the bracket
// (the criterion then has no one boundary for a bisection to find), and kNoReading for a
// setting with encoders.
std::string stability_limit(const ReportContext& ctx, const SensorSetting& setting, double& limit) {
  limit = std::nan("");
  // Encoder ticks and noise keep an alternating component of e_theta alive at a steady size
  // (a tick's, the noise's) at any gain, which grows from one half of a window to the next
  // about as often as it shrinks: the growth reading has no verdict to give. (A twin run with
  // the same noise, started 1 um aside, does not cancel it either: the noise's products with
  // the twins' difference keep one alive in their difference.)
  if (load_scenario(ctx.scenarios / "mixed.yaml", setting.overrides).sensors.encoders()) {
    return kNoReading;
  }
  const StabilityBracket bracket = bisect_stability_limit(
      [&](double k_theta) { return !stable_at(ctx, setting, k_theta); }, kMostStable, kLeastStable,
      kResolution, kMaxBisections, ctx.stop, kInteriorChecks);
  if (!bracket.valid) {
    return stable_at(ctx, setting, kMostStable) ? "< " + format_number(kLeastStable)
                                                : "> " + format_number(kMostStable);
  }
  if (!bracket.monotone) return "not monotone";
  limit = bracket.stable;
  return fixed(bracket.stable, 1);
}

std::string error_cells(const PlantRun& p) {
  if (p.log.failure) return "failed | - ";
  return fixed(p.metrics.rms_cross_track_settled) + " | " +
         fixed(p.metrics.max_abs_e_theta_settled, 3);
}

// "a, b and c", or "none".
std::string joined(const std::vector<std::string>& labels) {
  std::string text;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == labels.size() ? " and " : ", ") + labels[i];
  }
  return text.empty() ? "none" : text;
}

}  // namespace

// The mixed path at the report's gains under each sensor setting: the tracking error on the
// report plants and the stability limit in k_theta on the kinematic plant.
TemplateValues robustness_values(const ReportContext& ctx) {
  const Scenario mixed = load_scenario(ctx.scenarios / "mixed.yaml");
  const PulledLoop loop{std::get<MixedParams>(mixed.trajectory).speed,
                        mixed.controller.get<CarrotIolParams>().rho, mixed.timing.dt};
  const std::vector<SensorSetting> settings = sensor_settings(loop);
  std::ostringstream table;
  // The error columns are read after the metrics' transient (10 s of mixed.yaml's 40 s).
  table << "| sensors | kinematic: RMS cross-track [m] | kinematic: max abs(e_theta) [rad] | "
           "Bullet: RMS cross-track [m] | Bullet: max abs(e_theta) [rad] | limit of k_theta by the "
           "growth reading, kinematic plant [1/s] | analytic limit at D = rho (P_n) [1/s] "
           "|\n|---|---|---|---|---|---|---|\n";
  TemplateValues values;
  double ideal_limit = std::nan("");
  std::vector<std::string> moved, kept, unmeasured;
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const SensorSetting& setting = settings[i];
    const Scenario s = load_scenario(ctx.scenarios / "mixed.yaml", setting.overrides);
    const ScenarioRun run = run_report_scenario(ctx, s);
    double limit = 0.0;
    const std::string limit_text = stability_limit(ctx, setting, limit);
    if (i == 0) ideal_limit = limit;
    const double moved_by = kMovedFraction * std::abs(ideal_limit);
    table << "| " << setting.label << " | " << error_cells(run.plants[0]) << " | "
          << error_cells(run.plants[1]) << " | " << limit_text << " | "
          << (std::isnan(setting.analytic_limit) ? "-" : fixed(setting.analytic_limit, 2))
          << " |\n";
    if (i > 0) {
      if (std::isnan(limit) || std::isnan(ideal_limit)) {
        unmeasured.push_back(setting.label);  // no single boundary to compare
      } else {
        (std::abs(limit - ideal_limit) <= moved_by ? kept : moved).push_back(setting.label);
      }
    }
    if (std::find(kQuoted.begin(), kQuoted.end(), setting.key) != kQuoted.end()) {
      // The encoders' settings have no reading to quote (kNoReading).
      if (limit_text != kNoReading) values["robustness_limit_" + setting.key] = limit_text;
      values["robustness_rms_" + setting.key] =
          fixed(100 * run.plants[0].metrics.rms_cross_track_settled, 2);
    }
  }
  values["robustness_table"] = as_block(table.str());
  values["robustness_moved"] = joined(moved);
  values["robustness_kept"] = joined(kept);
  values["robustness_unmeasured"] = joined(unmeasured);
  for (const int samples : {0, 1, 2}) {
    values["robustness_bound_" + std::to_string(samples)] =
        fixed(delayed_recursion_limit(samples, loop.dt()), 1);
    values["robustness_pn_" + std::to_string(samples)] = fixed(loop.limit(samples), 2);
  }
  values["robustness_moved_tolerance"] = format_number(100 * kMovedFraction) + " %";
  return values;
}

}  // namespace wmr::reproduce
