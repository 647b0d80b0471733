#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/angles.hpp"
#include "output/output_dir.hpp"
#include "paper/report/report.hpp"
#include "trajectory/mixed.hpp"

namespace wmr::reproduce {

namespace {

constexpr double kPi = 3.141592653589793;

double hitch_offset_from_ahead(const LogRow& row) { return wrap_angle(hitch_angle(row) - kPi); }

// The mean carrot distance d [m] over the pulled stretch the pull rate is fitted on.
double mean_distance_while_pulled(const RunLog& log) {
  double sum = 0.0;
  int count = 0;
  for (const LogRow& row : log.rows) {
    if (row.t >= 0.5 && row.t <= 5.0) {
      sum += row.command.errors.distance;
      ++count;
    }
  }
  return sum / count;
}

// The first time [s] after the reversal at 10 s at which R trails the carrot again.
double trails_again_from(const RunLog& log) {
  for (const LogRow& row : log.rows) {
    if (row.t > 10.0 && std::abs(hitch_angle(row)) < 0.1) return row.t;
  }
  return std::nan("");
}

// t and each plant's hitch angle [rad], one row per step, for gnuplot.
std::string hitch_data(const ScenarioRun& run) {
  std::ostringstream dat;
  for (std::size_t i = 0; i < run.plants[0].log.rows.size(); ++i) {
    dat << run.plants[0].log.rows[i].t;
    for (const PlantRun& p : run.plants) {
      dat << " " << hitch_angle(p.log.rows[std::min(i, p.log.rows.size() - 1)]);
    }
    dat << "\n";
  }
  return dat.str();
}

constexpr const char* kHitchScript =
    "set title 'Size of the hitch angle φ of R around the reversing carrot (0: trailing, π: "
    "pushed ahead)'\n"
    "set xlabel 't [s]'\nset ylabel '|φ| [rad]'\nset grid\nset key top left\n"
    "set yrange [0:3.3]\nset ytics ('0' 0, 'π/4' pi/4, 'π/2' pi/2, '3π/4' 3*pi/4, 'π' pi)\n"
    // |phi|: phi wraps at +-pi, where a swing through the pushed position would draw a jump.
    "plot 'hitch.dat' using 1:(abs($2)) with lines lw 2 dt 2 lc rgb '#9a4dcc' title 'kinematic', "
    "'' using 1:(abs($3)) with lines lw 2 lc rgb '#1a40f2' title 'bullet', "
    "'' using 1:(abs($4)) with lines lw 2 lc rgb '#e08214' title 'mujoco'\n";

}  // namespace

TemplateValues internal_dynamics_values(const ReportContext& ctx) {
  const Scenario s = load_scenario(ctx.scenarios / "reversing.yaml");
  const ScenarioRun run = run_report_scenario(ctx, s);
  const double speed = std::get<MixedParams>(s.trajectory).speed;  // [m/s]
  std::ostringstream table;
  std::string rates;
  table << "| plant | pulling: rate of phi [1/s] | v / mean d [1/s] | pushing: rate of phi - pi "
           "[1/s] | v / rho [1/s] | R trails again from [s] |\n|---|---|---|---|---|---|\n";
  for (const PlantRun& p : run.plants) {
    const double pull = exponential_rate(p.log, 0.5, 5.0, 1e-12, 0.3, hitch_angle);
    const double push = exponential_rate(p.log, 10.0, 25.0, 1e-15, 0.1, hitch_offset_from_ahead);
    const double pull_expected = -speed / mean_distance_while_pulled(p.log);       // [1/s]
    const double push_expected = speed / s.controller.get<CarrotIolParams>().rho;  // [1/s]
    table << "| " << p.log.plant << " | " << fixed(pull, 2) << " | " << fixed(pull_expected, 2)
          << " | " << fixed(push, 2) << " | " << fixed(push_expected, 2) << " | "
          << fixed(trails_again_from(p.log), 2) << " |\n";
    const auto off = [](double measured, double expected) {
      return fixed(100 * (measured - expected) / expected, 0) + " %";
    };
    rates += (rates.empty() ? "" : "; ") + p.log.plant + ": pulled " + off(pull, pull_expected) +
             ", pushed " + off(push, push_expected);
  }
  write_file(ctx.data / "hitch.dat", hitch_data(run));
  draw_figure(ctx, ctx.data, "hitch_angle", 800, 400, kHitchScript);
  return {{"internal_dynamics_table", as_block(table.str())}, {"internal_dynamics_rates", rates}};
}

}  // namespace wmr::reproduce
