#include <algorithm>
#include <cmath>
#include <sstream>

#include "apps/reproduce/report.hpp"
#include "core/format.hpp"
#include "output/output_dir.hpp"

namespace fs = std::filesystem;

namespace wmr::reproduce {

namespace {

// Whether the mixed run at this dt and k_theta is stable, and the max |e_theta| [rad] after 5 s.
struct StabilityPoint {
  bool stable = false;
  double worst_e_theta = 0.0;
};

StabilityPoint measure_stability(const ReportContext& ctx, double dt, double k_theta) {
  const Scenario s = load_scenario(
      ctx.scenarios / "mixed.yaml",
      {{"controller.dt", format_number(dt)}, {"controller.k_theta", format_number(k_theta)}});
  const ScenarioRun run = run_report_scenario(ctx, s, {"kinematic"});
  const double worst = max_abs_e_theta_from(run.plants[0].log, 5.0);
  // Unstable: the one-step map's alternation never dies out (it lasts 5 s or more; a stable
  // ratio of -0.95 dies out within 80 steps), or e_theta grows past 0.3 rad. The wheel-speed
  // limit bounds an unstable alternation to about w_max dt / 2, which at small dt stays below
  // any fixed size, so the alternation is the better sign.
  const double alternating = dt * static_cast<double>(longest_alternation(run.plants[0].log, 5.0));
  return {worst < 0.3 && alternating < 5.0, worst};
}

constexpr const char* kStabilityScript =
    "set terminal pngcairo size 800,600 font 'Sans,10'\nset output 'stability.png'\n"
    "set title 'Max |e_theta| after 5 s on the mixed trajectory (log10 rad), kinematic plant' "
    "noenhanced\n"
    "set xlabel 'controller dt [s]'\nset ylabel 'k_theta [1/s]' noenhanced\nset logscale x\n"
    "set xrange [0.008:0.12]\nset yrange [-260:0]\nset cblabel 'log10 max |e_theta| [rad]' "
    "noenhanced\n"
    "set palette defined (-4 '#1a9850', -2 '#fee08b', 0 '#d73027')\nset grid\n"
    "plot 'stability.dat' using 1:2:3 with points pt 7 ps 2.5 palette title 'runs', \\\n"
    "     -2/x with lines lw 2 lc rgb 'black' title 'bound k_theta = -2/dt'\n";

}  // namespace

// Max |e_theta| after 5 s on the mixed trajectory over a grid of dt and k_theta (kinematic).
TemplateValues stability_values(const ReportContext& ctx) {
  const std::vector<double> dts{0.01, 0.02, 0.025, 0.05, 0.1};
  const std::vector<double> gains{-2,  -5,  -10, -15, -20,  -30,  -35,  -40,
                                  -45, -50, -60, -80, -100, -150, -200, -250};
  std::ostringstream table, points;
  table << "| dt [s] | bound -2/dt [1/s] | last stable k_theta measured | first unstable |\n"
           "|---|---|---|---|\n";
  for (const double dt : dts) {
    double stable = 0.0, unstable = std::nan("");
    for (const double k : gains) {
      const StabilityPoint point = measure_stability(ctx, dt, k);
      points << dt << " " << k << " " << std::log10(std::max(point.worst_e_theta, 1e-6)) << "\n";
      if (std::isnan(unstable)) (point.stable ? stable : unstable) = k;
    }
    table << "| " << format_number(dt) << " | " << format_number(-2.0 / dt) << " | "
          << format_number(stable) << " | "
          << (std::isnan(unstable) ? "-" : format_number(unstable)) << " |\n";
  }
  write_file(ctx.data / "stability.dat", points.str());
  draw_figure(ctx, ctx.data, "stability", kStabilityScript, "stability_map.png");
  return {{"stability_table", as_block(table.str())}};
}

}  // namespace wmr::reproduce
