#include <cmath>
#include <sstream>

#include "paper/report/report.hpp"

namespace wmr::reproduce {

namespace {

// The first time [s] after which |e_theta| stays below `band` [rad] to the end.
double heading_settled(const RunLog& log, double band) {
  return settling_time(log, band, [](const LogRow& row) { return row.command.errors.e_theta; });
}

std::string singularity_row(const char* guard, const char* limit, const PlantRun& p) {
  std::ostringstream row;
  row << "| " << guard << " | " << (std::string(limit) == "1e9" ? "none" : limit) << " | "
      << p.log.plant << " | " << fixed(100 * p.metrics.guarded_fraction, 1) << " % | "
      << fixed(100 * p.metrics.limited_fraction, 1) << " % | "
      << fixed(p.metrics.peak_wheel_speed, 1) << " | " << fixed(heading_settled(p.log, 0.1), 2)
      << " | " << fixed(p.metrics.max_cross_track, 3) << " | "
      << (p.log.plant == "bullet" ? fixed(100 * channel_mean(p, "torque_saturation"), 1) + " %"
                                  : "-")
      << " |\n";
  return row.str();
}

}  // namespace

TemplateValues singularity_values(const ReportContext& ctx) {
  std::ostringstream table;
  table << "| guard_min_cos | max_wheel_speed [rad/s] | plant | guarded rows | limited rows | "
           "peak wheel speed [rad/s] | e_theta within 0.1 rad from [s] | max cross-track [m] | "
           "motors saturated |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const char* guard : {"0.1", "0.01"}) {
    for (const char* limit : {"30", "1e9"}) {
      // The runaway limits are lifted: the table shows what the law asks for, which would
      // stop the unlimited ideal robot as a runaway on its first step.
      const Scenario s =
          load_scenario(ctx.scenarios / "abeam.yaml", {{"controller.guard_min_cos", guard},
                                                       {"controller.max_wheel_speed", limit},
                                                       {"physics.max_speed", "1e6"},
                                                       {"physics.max_spin", "1e6"}});
      const ScenarioRun run = run_report_scenario(ctx, s);
      for (const PlantRun& p : run.plants) table << singularity_row(guard, limit, p);
    }
  }
  return {{"singularity_table", as_block(table.str())}};
}

}  // namespace wmr::reproduce
