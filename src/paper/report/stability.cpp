#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/format.hpp"
#include "output/output_dir.hpp"
#include "paper/delayed_loop.hpp"
#include "paper/report/report.hpp"
#include "paper/sampled_data.hpp"
#include "paper/stability_limit.hpp"

namespace wmr::reproduce {

namespace {

constexpr double kMixedSpeed = 0.25;  // [m/s], scenarios/mixed.yaml's

// The boundary figure: one data block per speed (0.15, 0.25, 0.4 m/s), rows of dt, the analytic
// limit and the bisection's stable and unstable ends, each plus 2/dt (so the analytic one is
// V/d, the moving carrot's shift from the resting carrot's -2/dt).
constexpr const char* kBoundaryScript =
    "set title 'Stability limit of k_{θ} on the mixed path (kinematic plant), shifted by "
    "2/dt'\n"
    "set xlabel 'controller period dt [s]'\n"
    "set ylabel 'limit of k_{θ} + 2/dt [1/s]: 0 for a resting carrot'\n"
    "set logscale x\nset xrange [0.02:0.12]\nset xtics (0.025, 0.05, 0.1)\nset yrange [0:*]\nset "
    "grid\n"
    "set key outside right noenhanced\n"
    // Each speed in its own colour (Okabe-Ito's, which colour-blind readers tell apart): the
    // analytic V/d as open circles on a dashed line, the bisection as filled squares with its
    // bracket, drawn 4 % to the right so that the two never hide each other.
    "plot 'stability.dat' index 0 using 1:2 with linespoints dt 2 lw 2 pt 6 ps 1.3 "
    "lc rgb '#0072b2' title 'V = 0.15 m/s: V/d (analytic)', \\\n"
    "     '' index 0 using ($1 * 1.04):(($3 + $4) / 2):4:3 with yerrorbars lw 2 pt 5 "
    "lc rgb '#0072b2' title 'V = 0.15 m/s: bisection', \\\n"
    "     '' index 1 using 1:2 with linespoints dt 2 lw 2 pt 6 ps 1.3 lc rgb '#d55e00' "
    "title 'V = 0.25 m/s: V/d (analytic)', \\\n"
    "     '' index 1 using ($1 * 1.04):(($3 + $4) / 2):4:3 with yerrorbars lw 2 pt 5 "
    "lc rgb '#d55e00' title 'V = 0.25 m/s: bisection', \\\n"
    "     '' index 2 using 1:2 with linespoints dt 2 lw 2 pt 6 ps 1.3 lc rgb '#009e73' "
    "title 'V = 0.4 m/s: V/d (analytic)', \\\n"
    "     '' index 2 using ($1 * 1.04):(($3 + $4) / 2):4:3 with yerrorbars lw 2 pt 5 "
    "lc rgb '#009e73' title 'V = 0.4 m/s: bisection'\n";

// The share of rows [percent] as the report prints it.
std::string percent(double share) { return fixed(100.0 * share, 1); }

// Runs past (and at) the limit on the mixed path: what bounds the oscillation.
std::string bound_table(const ReportContext& ctx, const Scenario& mixed) {
  struct Case {
    double speed, dt, k_theta;
  };
  const std::vector<Case> cases{{0.25, 0.05, -35.0}, {0.25, 0.05, -37.0}, {0.25, 0.05, -40.0},
                                {0.25, 0.05, -45.0}, {0.25, 0.05, -60.0}, {0.4, 0.05, -35.0},
                                {0.25, 0.1, -20.0}};
  const double k_l = mixed.controller.get<CarrotIolParams>().k_l;
  std::ostringstream table;
  table << "| carrot speed [m/s] | dt [s] | k_theta [1/s] | verdict | rows with the wheel limit "
           "active [%] | rows with the cos guard active [%] | max abs(e_theta) [rad] |\n"
           "|---|---|---|---|---|---|---|\n";
  for (const Case& c : cases) {
    ctx.stop.throw_if_stopped();
    const Scenario s = mixed_variant(mixed, c.speed, c.dt, c.k_theta, k_l);
    const ScenarioRun run = run_report_scenario(ctx, s, {"kinematic"});
    const RunLog& log = run.plants[0].log;
    const double settled_from = s.timing.duration - kSettledWindow;
    constexpr double kAfterStart = 5.0;  // [s]: past the start-up transient
    const StabilityReading settled = read_stability(log, settled_from);
    const StabilityReading after_start = read_stability(log, kAfterStart);
    table << "| " << format_number(c.speed) << " | " << format_number(c.dt) << " | "
          << format_number(c.k_theta) << " | " << (settled.unstable() ? "unstable" : "stable")
          << " | " << percent(after_start.limited_share) << " | "
          << percent(after_start.guard_share) << " | "
          << fixed(max_abs_e_theta_from(log, kAfterStart), 3) << " |\n";
  }
  return table.str();
}

// The straight carrot at d = rho, where the linearisation is exact to first order: P_n's limit
// against the simulator's bisection, with its pose fed back 0, 1 and 2 samples late, at three
// speeds and periods. A setting whose latency would put R on the carrot (V n dt >= rho) has no
// equilibrium and is said so.
struct StraightCarrotTable {
  std::string table;
  double worst_difference = 0.0;  // [1/s], of a midpoint from P_n's limit
  bool every_bracket_monotone = true;
};
StraightCarrotTable straight_carrot_table(const ReportContext& ctx, const Scenario& mixed) {
  const CarrotIolParams& gains = mixed.controller.get<CarrotIolParams>();
  constexpr double kTolerance = 0.01;     // [1/s]
  constexpr double kStartHeading = 1e-9;  // [rad]: far inside the linear map's regime
  StraightCarrotTable out;
  std::ostringstream table;
  table << "| latency [samples] | carrot speed V [m/s] | dt [s] | P_n limit [1/s] | bisection: "
           "stable / unstable k_theta [1/s] | midpoint - P_n [1/s] |\n|---|---|---|---|---|---|\n";
  for (const int latency : {0, 1, 2}) {
    for (const double speed : {0.15, kMixedSpeed, 0.4}) {
      for (const double dt : {0.1, 0.05, 0.025}) {
        ctx.stop.throw_if_stopped();
        table << "| " << latency << " | " << format_number(speed) << " | " << format_number(dt)
              << " | ";
        if (speed * latency * dt >= gains.rho) {
          table << "- | no equilibrium: R would sit on the carrot (V n dt >= rho) | - |\n";
          continue;
        }
        const double analytic = delayed_k_theta_limit(latency, speed, gains.rho, dt).k_theta;
        const StabilityBracket bracket =
            straight_carrot_limit(gains, mixed.controller.max_wheel_speed,
                                  {.speed = speed,
                                   .dt = dt,
                                   .duration = kStraightCarrotSteps * dt,
                                   .e_theta0 = kStartHeading,
                                   .latency = latency},
                                  kTolerance, ctx.stop);
        if (!bracket.valid) {
          throw std::runtime_error(
              "the straight carrot's bisection ends are not stable and unstable");
        }
        out.every_bracket_monotone = out.every_bracket_monotone && bracket.monotone;
        const double difference = bracket.midpoint() - analytic;
        out.worst_difference = std::max(out.worst_difference, std::abs(difference));
        table << fixed(analytic, 3) << " | " << fixed(bracket.stable, 3) << " / "
              << fixed(bracket.unstable, 3) << (bracket.monotone ? "" : " (not monotone)") << " | "
              << fixed(difference, 4) << " |\n";
      }
    }
  }
  out.table = table.str();
  return out;
}

}  // namespace

// The held step's stability limit: bisected on the simulator against -2/dt + V/d, at three
// carrot speeds and three periods, and what bounds the loop past it.
TemplateValues stability_values(const ReportContext& ctx) {
  const Scenario mixed = load_scenario(ctx.scenarios / "mixed.yaml");
  std::ostringstream table, points;
  table << "| carrot speed V [m/s] | dt [s] | resting carrot -2/dt [1/s] | settled d [m] | "
           "analytic -2/dt + V/d [1/s] | bisection: stable / unstable k_theta [1/s] | bisection "
           "midpoint - analytic [1/s] | k_l: analytic -2/dt / bisection stable, unstable [1/s] |\n"
           "|---|---|---|---|---|---|---|---|\n";
  double worst_difference = 0.0;
  double limit_at_mixed_speed = std::nan("");
  for (const double speed : {0.15, kMixedSpeed, 0.4}) {
    for (const double dt : {0.1, 0.05, 0.025}) {
      const LimitCheck c = mixed_path_limits(mixed, speed, dt, ctx.stop);
      if (!c.k_theta.valid || !c.k_l.valid) {
        throw std::runtime_error("the stability bisection's ends are not stable and unstable");
      }
      const double difference = c.k_theta.midpoint() - c.analytic.k_theta_lower;
      worst_difference = std::max(worst_difference, std::abs(difference));
      if (speed == kMixedSpeed && dt == mixed.timing.dt) limit_at_mixed_speed = c.k_theta.stable;
      table << "| " << format_number(speed) << " | " << format_number(dt) << " | "
            << format_number(-2.0 / dt) << " | " << fixed(c.settled_distance, 4) << " | "
            << fixed(c.analytic.k_theta_lower, 2) << " | " << fixed(c.k_theta.stable, 2) << " / "
            << fixed(c.k_theta.unstable, 2) << (c.k_theta.monotone ? "" : " (not monotone)")
            << " | " << fixed(difference, 2) << " | " << format_number(c.analytic.k_l_lower)
            << " / " << fixed(c.k_l.stable, 2) << ", " << fixed(c.k_l.unstable, 2)
            << (c.k_l.monotone ? "" : " (not monotone)") << " |\n";
      const double shift = 2.0 / dt;
      points << dt << " " << c.analytic.k_theta_lower + shift << " " << c.k_theta.stable + shift
             << " " << c.k_theta.unstable + shift << "\n";
    }
    points << "\n\n";
  }
  const StraightCarrotTable straight = straight_carrot_table(ctx, mixed);
  write_file(ctx.data / "stability.dat", points.str());
  draw_figure(ctx, ctx.data, "stability_map", 800, 550, kBoundaryScript);
  return {{"stability_table", as_block(table.str())},
          {"stability_worst_difference", fixed(worst_difference, 2)},
          {"stability_limit_mixed", fixed(limit_at_mixed_speed, 1)},
          {"stability_bound_table", as_block(bound_table(ctx, mixed))},
          {"straight_carrot_table", as_block(straight.table)},
          {"straight_carrot_steps", std::to_string(kStraightCarrotSteps)},
          {"straight_carrot_worst_difference", fixed(straight.worst_difference, 4)},
          {"straight_carrot_monotone", straight.every_bracket_monotone
                                           ? "at the 8 gains judged on each side of every bracket, "
                                             "each read as its side"
                                           : "in some brackets the verdict did not change once "
                                             "(marked)"}};
}

}  // namespace wmr::reproduce
