#include <cmath>
#include <sstream>

#include "core/format.hpp"
#include "paper/report/report.hpp"
#include "paper/sampled_data.hpp"
#include "paper/stability_limit.hpp"

namespace wmr::reproduce {

namespace {

constexpr double kOnsetAfter = 1.0;  // [s]: the wheel limit acts in the start-up transient

struct PaperFormRun {
  Scenario scenario;
  RunLog log;
};

PaperFormRun paper_form_run(const ReportContext& ctx, const std::string& k_l,
                            const std::string& max_wheel_speed) {
  std::vector<Override> overrides{{"controller.derivative_form", "paper"},
                                  {"controller.k_theta", "-10"},
                                  {"controller.k_l", k_l}};
  if (!max_wheel_speed.empty())
    overrides.push_back({"controller.max_wheel_speed", max_wheel_speed});
  PaperFormRun r{load_scenario(ctx.scenarios / "mixed.yaml", overrides), {}};
  r.log = std::move(run_report_scenario(ctx, r.scenario, {"kinematic"}).plants[0].log);
  return r;
}

// The first time [s] after kOnsetAfter at which the wheel limit acts, or NaN.
double wheel_limit_onset(const RunLog& log) {
  for (const LogRow& row : log.rows) {
    if (row.t > kOnsetAfter && row.command.limited()) return row.t;
  }
  return std::nan("");
}

std::string time_text(double t) { return std::isnan(t) ? "never" : fixed(t, 2); }

}  // namespace

// The paper's form on the mixed path (k_theta = -10, Fig. 8's k_l values, kinematic plant): when
// e_l falls to the held step's limit, as its algebraic law predicts and as the runs show, and
// what sets the size of the chattering that follows.
TemplateValues paper_form_values(const ReportContext& ctx) {
  std::ostringstream onset, amplitude;
  onset << "| k_l [1/s] | e_l(0) [m] | predicted: time to e_l* [s] | measured: first e_l < e_l* "
           "[s] | wheel limit first acts [s] | rows after it with the wheel limit active [%] | "
           "rows after it with the cos guard active [%] | alternation after it [rad] | e_l at "
           "40 s [m] |\n|---|---|---|---|---|---|---|---|---|\n";
  double limit_e_l = std::nan("");
  for (const char* k_l : {"-0.1", "-0.2", "-0.5", "-1.0"}) {
    const PaperFormRun r = paper_form_run(ctx, k_l, "");
    const CarrotIolParams& p = r.scenario.controller.get<CarrotIolParams>();
    const double speed = std::get<MixedParams>(r.scenario.trajectory).speed;
    limit_e_l = paper_form_limit_e_l(p.k_theta, speed, p.rho, r.scenario.timing.dt);
    const double e_l0 = r.log.rows.front().command.errors.e_l;
    double crossed = std::nan("");
    for (const LogRow& row : r.log.rows) {
      if (row.command.errors.e_l < limit_e_l) {
        crossed = row.t;
        break;
      }
    }
    const double limit_from = wheel_limit_onset(r.log);
    const StabilityReading after = read_stability(r.log, std::isnan(limit_from) ? 0.0 : limit_from);
    onset << "| " << k_l << " | " << fixed(e_l0, 3) << " | "
          << time_text(paper_form_time_to(e_l0, limit_e_l, p.rho, p.k_l)) << " | "
          << time_text(crossed) << " | " << time_text(limit_from) << " | "
          << (std::isnan(limit_from) ? "-" : fixed(100.0 * after.limited_share, 1)) << " | "
          << (std::isnan(limit_from) ? "-" : fixed(100.0 * after.guard_share, 1)) << " | "
          << (std::isnan(limit_from)
                  ? "-"
                  : fixed(std::max(after.earlier_alternation, after.later_alternation), 3))
          << " | " << fixed(r.log.rows.back().command.errors.e_l, 4) << " |\n";
  }
  amplitude << "| wheel limit [rad/s] | predicted r w_max dt / b [rad] | alternation after the "
               "onset [rad] | run |\n|---|---|---|---|\n";
  for (const char* limit : {"15", "30", "60", "120"}) {
    const PaperFormRun r = paper_form_run(ctx, "-0.5", limit);
    const DiffDriveGeometry& robot = r.scenario.controller_geometry;
    const double w_max = std::stod(limit);
    // The limited yaw rate is 2 r w_max / b; alternating at it, e_theta swings by half a step.
    const double predicted = robot.wheel_radius * w_max * r.scenario.timing.dt / robot.track_width;
    const double limit_from = wheel_limit_onset(r.log);
    const StabilityReading after = read_stability(r.log, std::isnan(limit_from) ? 0.0 : limit_from);
    amplitude << "| " << limit << " | " << fixed(predicted, 3) << " | "
              << (r.log.failure
                      ? "-"
                      : fixed(std::max(after.earlier_alternation, after.later_alternation), 3))
              << " | " << (r.log.failure ? "stopped: " + *r.log.failure : std::string("to 40 s"))
              << " |\n";
  }
  return {{"paper_form_onset_table", as_block(onset.str())},
          {"paper_form_amplitude_table", as_block(amplitude.str())},
          {"paper_form_limit_e_l", fixed(limit_e_l, 4)}};
}

}  // namespace wmr::reproduce
