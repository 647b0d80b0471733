#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/format.hpp"
#include "paper/report/report.hpp"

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
// stability bound at rest [1/s].
struct SensorSetting {
  std::string key;  // names its placeholders: robustness_limit_<key>, robustness_rms_<key>
  std::string label;
  std::vector<Override> overrides;
  double analytic_bound = 0.0;
};

// The heading loop at rest with a latency of n samples, e[k+1] = e[k] + k_theta dt e[k-n], is
// stable iff k_theta dt > -2 sin(pi / (4 n + 2)) (Jury's test; tests/plant/sensed_plant_test).
// `dt` [s] is the controller period.
double latency_bound(int samples, double dt) {
  return -2.0 * std::sin(std::numbers::pi / (4.0 * samples + 2.0)) / dt;
}

// A controller that believes r' and b' commands the true robot to turn (r / r') (b' / b) as
// fast as it means to, which scales its k_theta by that factor when the true pose is fed back;
// odometry with the same belief undoes it.
double miscalibrated_bound(double radius_scale, double width_scale, bool odometry, double dt) {
  return odometry ? latency_bound(0, dt) : latency_bound(0, dt) * radius_scale / width_scale;
}

std::vector<SensorSetting> sensor_settings(double dt) {
  const Override odometry{"physics.feedback", "odometry"};
  std::vector<SensorSetting> settings{
      {"none", "none (the true pose)", {}, latency_bound(0, dt)},
      {"latency_1", "latency 1 sample", {{"sensors.latency", "1"}}, latency_bound(1, dt)},
      {"latency_2", "latency 2 samples", {{"sensors.latency", "2"}}, latency_bound(2, dt)},
      {"odometry", "odometry, ideal encoders", {odometry}, latency_bound(0, dt)},
      {"ticks_1024",
       "encoders 1024 ticks/rev",
       {{"sensors.encoder_resolution", "1024"}},
       latency_bound(0, dt)},
      {"ticks_4096",
       "encoders 4096 ticks/rev",
       {{"sensors.encoder_resolution", "4096"}},
       latency_bound(0, dt)},
      {"noise",
       "encoder noise 0.003 rad",
       {{"sensors.encoder_noise", "0.003"}},
       latency_bound(0, dt)},
  };
  for (const bool with_odometry : {false, true}) {
    for (const auto& [key, name] :
         {std::pair{"wheel_radius_scale", "r"}, std::pair{"track_width_scale", "b"}}) {
      for (const double scale : {1.02, 0.98}) {
        std::vector<Override> o{{std::string("robot.calibration.") + key, format_number(scale)}};
        if (with_odometry) o.push_back(odometry);
        const bool radius = std::string(key) == "wheel_radius_scale";
        settings.push_back(
            {std::string(name) + (scale > 1.0 ? "_plus" : "_minus") +
                 (with_odometry ? "_odometry" : "_true"),
             std::string(name) + (scale > 1.0 ? " +2 %" : " -2 %") +
                 (with_odometry ? ", odometry" : ", true pose"),
             std::move(o),
             miscalibrated_bound(radius ? scale : 1.0, radius ? 1.0 : scale, with_odometry, dt)});
      }
    }
  }
  return settings;
}

// The largest abs(e_theta) [rad] over from <= t < to [s].
double peak_e_theta(const RunLog& log, double from, double to) {
  double peak = 0.0;
  for (const LogRow& row : log.rows) {
    if (row.t >= from && row.t < to) peak = std::max(peak, std::abs(row.command.errors.e_theta));
  }
  return peak;
}

// Stable when the response to the mixed path's last corner (at 35 s) dies out: the peak of
// abs(e_theta) over the last 2.5 s is under half the peak of the 2.5 s before, or under
// kNoiseFloor. A growing oscillation, or one that the wheel-speed limit and the guards hold at
// a steady size, fails this; a large but decaying transient passes, which a fixed bound on
// e_theta would not tell apart once latency makes the corners' peaks larger; and the floor
// keeps encoder noise, which a loop near its limit amplifies but does not grow, from counting
// as instability. A run stopped by a fault is unstable.
constexpr double kNoiseFloor = 0.05;  // [rad]
bool stable_at(const ReportContext& ctx, const SensorSetting& setting, double k_theta) {
  std::vector<Override> o = setting.overrides;
  o.push_back({"controller.k_theta", format_number(k_theta)});
  const Scenario s = load_scenario(ctx.scenarios / "mixed.yaml", o);
  const ScenarioRun run = run_report_scenario(ctx, s, {"kinematic"});
  const RunLog& log = run.plants[0].log;
  if (log.failure) return false;
  const double end = s.timing.duration;
  const double late = peak_e_theta(log, end - 2.5, end + 1.0);
  return late < kNoiseFloor || late < 0.5 * peak_e_theta(log, end - 5.0, end - 2.5);
}

constexpr double kMostStable = -2.0;    // [1/s], Fig. 5's gain, far inside every bound
constexpr double kLeastStable = -80.0;  // [1/s], twice the ideal loop's bound at dt = 0.05 s
constexpr double kResolution = 0.1;     // [1/s]
constexpr int kMaxBisections = 12;      // (78 / 0.1) < 2^10

// The most negative stable k_theta on the kinematic plant, found by bisection to kResolution,
// as text: "< -80" when the whole range is stable, "> -2" when none of it is.
std::string stability_limit(const ReportContext& ctx, const SensorSetting& setting, double& limit) {
  if (!stable_at(ctx, setting, kMostStable)) {
    limit = std::nan("");
    return "> " + format_number(kMostStable);
  }
  if (stable_at(ctx, setting, kLeastStable)) {
    limit = std::nan("");
    return "< " + format_number(kLeastStable);
  }
  double stable = kMostStable, unstable = kLeastStable;
  for (int i = 0; i < kMaxBisections && stable - unstable > kResolution; ++i) {
    ctx.stop.throw_if_stopped();
    const double middle = 0.5 * (stable + unstable);
    (stable_at(ctx, setting, middle) ? stable : unstable) = middle;
  }
  limit = stable;
  return fixed(stable, 1);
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
  const double dt = load_scenario(ctx.scenarios / "mixed.yaml").timing.dt;
  const std::vector<SensorSetting> settings = sensor_settings(dt);
  std::ostringstream table;
  // The error columns are read after the metrics' transient (10 s of mixed.yaml's 40 s).
  table << "| sensors | kinematic: RMS cross-track [m] | kinematic: max abs(e_theta) [rad] | "
           "Bullet: RMS cross-track [m] | Bullet: max abs(e_theta) [rad] | k_theta limit, "
           "measured [1/s] | bound at rest [1/s] |\n|---|---|---|---|---|---|---|\n";
  TemplateValues values;
  double ideal_limit = std::nan("");
  std::vector<std::string> moved, kept;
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
          << fixed(setting.analytic_bound, 1) << " |\n";
    if (i > 0) {
      // An unmeasured limit (NaN) compares as moved: the prose then says so.
      (std::abs(limit - ideal_limit) <= moved_by ? kept : moved).push_back(setting.label);
    }
    if (std::find(kQuoted.begin(), kQuoted.end(), setting.key) != kQuoted.end()) {
      values["robustness_limit_" + setting.key] = limit_text;
      values["robustness_rms_" + setting.key] =
          fixed(100 * run.plants[0].metrics.rms_cross_track_settled, 2);
    }
  }
  values["robustness_table"] = as_block(table.str());
  values["robustness_moved"] = joined(moved);
  values["robustness_kept"] = joined(kept);
  for (const int samples : {0, 1, 2}) {
    values["robustness_bound_" + std::to_string(samples)] = fixed(latency_bound(samples, dt), 1);
  }
  values["robustness_moved_tolerance"] = format_number(100 * kMovedFraction) + " %";
  return values;
}

}  // namespace wmr::reproduce
