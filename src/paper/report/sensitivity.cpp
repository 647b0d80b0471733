#include <algorithm>
#include <array>
#include <functional>
#include <sstream>

#include "core/format.hpp"
#include "paper/report/report.hpp"
#include "paper/sampled_data.hpp"
#include "paper/stability_limit.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr::reproduce {

namespace {

constexpr std::size_t kClaimsRead = 5;  // claims 3 to 7

std::array<Verdict, kClaimsRead> verdicts_3_to_7(const FormResults& r, std::size_t plant,
                                                 const std::vector<double>& corners,
                                                 const ClaimThresholds& th) {
  return {
      judge_claim(2, r, plant, corners, th).verdict, judge_claim(3, r, plant, corners, th).verdict,
      judge_claim(4, r, plant, corners, th).verdict, judge_claim(5, r, plant, corners, th).verdict,
      judge_claim(6, r, plant, corners, th).verdict};
}

// "no verdict changes with the speed" or "the verdicts of claims 4, 5 change with the speed".
std::string changes_text(const std::vector<std::array<Verdict, kClaimsRead>>& by_speed) {
  std::string changing;
  for (std::size_t c = 0; c < kClaimsRead; ++c) {
    const bool changes = std::any_of(by_speed.begin(), by_speed.end(),
                                     [&](const auto& v) { return v[c] != by_speed.front()[c]; });
    if (changes) changing += (changing.empty() ? "" : ", ") + std::to_string(c + 3);
  }
  return changing.empty() ? std::string("no verdict changes with the speed")
                          : "the verdicts of claims " + changing + " change with the speed";
}

// The sweep of rho, the distance the controller keeps: the held step's limit at d = rho moves
// by V/rho (analytic, and bisected on a straight carrot as the stability section does), and on
// the mixed path at the report's gains the corner peaks of e_theta, which a carrot closer to R
// turns by more.
std::string rho_table(const ReportContext& ctx) {
  const Scenario mixed = load_scenario(ctx.scenarios / "mixed.yaml");
  const double speed = std::get<MixedParams>(mixed.trajectory).speed;
  const double dt = mixed.timing.dt;
  std::ostringstream table;
  table << "| rho [m] | -2/dt + V/rho [1/s] | straight carrot: stable / unstable k_theta [1/s] | "
           "mixed path: mean corner peak of abs(e_theta), kinematic [rad] |";
  for (std::size_t p = 0; p < kReportPlants.size(); ++p) {
    table << " " << plant_title(p) << ": RMS cross-track [mm] |";
  }
  table << "\n|---|---|---|---|";
  for (std::size_t p = 0; p < kReportPlants.size(); ++p) table << "---|";
  table << "\n";
  constexpr double kCornerWindow = 1.0;  // [s], as corner_peak_ratio_on_halving reads them
  for (const double rho : {0.025, 0.05, 0.1, 0.2}) {
    ctx.stop.throw_if_stopped();
    const Scenario s =
        load_scenario(ctx.scenarios / "mixed.yaml", {{"controller.rho", format_number(rho)}});
    CarrotIolParams gains = s.controller.get<CarrotIolParams>();
    const StabilityBracket bracket = straight_carrot_limit(
        gains, s.controller.max_wheel_speed,
        {.speed = speed, .dt = dt, .duration = kStraightCarrotSteps * dt, .e_theta0 = 1e-9}, 0.01,
        ctx.stop);
    const ScenarioRun run = run_report_scenario(ctx, s);
    table << "| " << format_number(rho) << " | "
          << format_fixed(held_step_gain_bounds(speed, rho, dt).k_theta_lower, 2) << " | "
          << (bracket.valid
                  ? format_fixed(bracket.stable, 3) + " / " + format_fixed(bracket.unstable, 3) +
                        (bracket.monotone ? "" : " (not monotone)")
                  : std::string("no bracket"))
          << " | " << format_fixed(mean_corner_peak(s, dt, kCornerWindow, ctx.stop), 4) << " |";
    for (const PlantRun& p : run.plants) {
      table << " "
            << (p.log.failure ? std::string("failed")
                              : format_fixed(1e3 * p.metrics.rms_cross_track_settled, 1))
            << " |";
    }
    table << "\n";
  }
  return table.str();
}

}  // namespace

// Claims 3-7 read the mixed trajectory, whose shape is ours; rerun them with the carrot at other
// speeds (which scales the path and how hard its corners are) and tabulate the verdicts.
TemplateValues sensitivity_values(const ReportContext& ctx, const std::vector<double>& corners,
                                  const ClaimThresholds& thresholds) {
  std::ostringstream table;
  table << "| carrot speed [m/s] | plant | claim 3 | claim 4 | claim 5 | claim 6 | claim 7 |\n"
           "|---|---|---|---|---|---|---|\n";
  std::vector<std::vector<std::array<Verdict, kClaimsRead>>> by_plant(kReportPlants.size());
  for (const char* speed : {"0.15", "0.25", "0.4"}) {
    const FormResults r =
        run_form(ctx, ctx.data / (std::string("speed_") + speed), "exact",
                 {{"trajectory.speed", speed}}, {.figures_5_and_6 = false, .halved_dt = true});
    for (std::size_t plant = 0; plant < kReportPlants.size(); ++plant) {
      const auto verdicts = verdicts_3_to_7(r, plant, corners, thresholds);
      table << "| " << speed << " | " << plant_title(plant);
      for (const Verdict v : verdicts) table << " | " << verdict_text(v);
      table << " |\n";
      by_plant[plant].push_back(verdicts);
    }
  }
  return {{"sensitivity_table", as_block(table.str())},
          {"sensitivity_kinematic", changes_text(by_plant[0])},
          {"sensitivity_bullet", changes_text(by_plant[1])},
          {"sensitivity_mujoco", changes_text(by_plant[2])},
          {"rho_table", as_block(rho_table(ctx))}};
}

}  // namespace wmr::reproduce
