#include <cmath>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "core/format.hpp"
#include "experiment/parallel.hpp"
#include "paper/report/report.hpp"

namespace wmr::reproduce {

namespace {

// The grid of claim 8's swing experiment: gains from the first long swings to past the lagged
// loop's limit [1/s], heading kicks [rad] from a corner's smallest to well past its largest
// (0.1-0.65 rad at the mixed path's last corner).
constexpr double kGentlest = -31.0;
constexpr double kSteepest = -41.0;
constexpr double kGainStep = 1.0;
constexpr double kSmallestKick = 0.1;
constexpr double kLargestKick = 1.5;
constexpr double kKickStep = 0.1;
constexpr double kRun = 60.0;      // [s]
constexpr double kStartUp = 2.0;   // [s]: the motors' saturation while the robot speeds up
constexpr double kLasting = 20.0;  // [s]: as long as claim 8's convergence window
constexpr double kToTheEnd = 1.0;  // [s]: a swing still on this close to the run's end

std::size_t count_of(double from, double to, double step) {
  return static_cast<std::size_t>(std::llround((to - from) / step)) + 1;
}

}  // namespace

TemplateValues swing_lifetime_values(const ReportContext& ctx) {
  const ClaimThresholds th;
  const std::size_t gains = count_of(kSteepest, kGentlest, kGainStep);
  const std::size_t kicks = count_of(kSmallestKick, kLargestKick, kKickStep);
  const std::size_t plants = kReportPlants.size();
  const Scenario mixed = load_scenario(ctx.scenarios / "mixed.yaml");
  const double rho = mixed.controller.get<CarrotIolParams>().rho;  // [m]
  // [s] per run, how long its heading swung after the kick, by (gain, kick, plant).
  std::vector<double> lifetimes(gains * kicks * plants, std::nan(""));
  const int signal = parallel_for(lifetimes.size(), 0, [&](std::size_t i) {
    const std::size_t plant = i % plants;
    const std::size_t kick_index = (i / plants) % kicks;
    const std::size_t gain_index = i / (plants * kicks);
    const double k_theta = kGentlest - kGainStep * static_cast<double>(gain_index);
    const double kick = kSmallestKick + kKickStep * static_cast<double>(kick_index);
    // R at rest rho behind a straight carrot at the mixed path's speed, turned by the kick: the
    // controller's gains and limits are the mixed path's.
    const Scenario s = load_scenario(
        ctx.scenarios / "mixed.yaml",
        {{"duration", format_number(kRun)},
         {"initial_pose", "[" + format_number(-rho) + ", 0, " + format_number(kick) + "]"},
         {"trajectory.segments", "[{type: straight, duration: " + format_number(kRun) + "}]"},
         {"controller.k_theta", format_number(k_theta)},
         {"physics.step_refinement", "off"}});
    const ScenarioRun run = run_report_scenario(ctx, s, {kReportPlants[plant]});
    const RunLog& log = run.plants.at(0).log;
    if (!log.failure) lifetimes[i] = swing_end(log, 0.0, kStartUp, th.visible_e_theta);
  });
  if (signal != 0) throw Interrupted(signal);

  std::ostringstream md;
  md << "| k_theta [1/s] |";
  for (std::size_t p = 0; p < plants; ++p) {
    md << " " << plant_title(p) << ": over " << format_number(kLasting) << " s | " << plant_title(p)
       << ": to the end |";
  }
  md << "\n|---|";
  for (std::size_t p = 0; p < plants; ++p) md << "---|---|";
  md << "\n";
  for (std::size_t g = 0; g < gains; ++g) {
    md << "| " << format_number(kGentlest - kGainStep * static_cast<double>(g)) << " |";
    for (std::size_t p = 0; p < plants; ++p) {
      std::size_t lasting = 0;
      std::size_t to_the_end = 0;
      std::size_t failed = 0;
      for (std::size_t k = 0; k < kicks; ++k) {
        const double life = lifetimes[(g * kicks + k) * plants + p];
        if (std::isnan(life)) {
          ++failed;
          continue;
        }
        lasting += life > kLasting;
        to_the_end += life >= kRun - kToTheEnd;
      }
      // A run that stopped (a runaway) swung to its end.
      md << " " << lasting + failed << " of " << kicks << " | " << to_the_end + failed << " |";
    }
    md << "\n";
  }
  return {{"swing_lifetime_table", as_block(md.str())},
          {"swing_gains", format_number(kGentlest) + " to " + format_number(kSteepest) +
                              " 1/s in steps of " + format_number(kGainStep)},
          {"swing_kicks", std::to_string(kicks) + " heading kicks from " +
                              format_number(kSmallestKick) + " to " + format_number(kLargestKick) +
                              " rad in steps of " + format_number(kKickStep)},
          {"swing_run", format_number(kRun)},
          {"swing_start_up", format_number(kStartUp)},
          {"swing_lasting", format_number(kLasting)},
          {"swing_to_the_end", format_number(kToTheEnd)}};
}

}  // namespace wmr::reproduce
