#include <algorithm>
#include <array>
#include <functional>
#include <sstream>

#include "paper/report/report.hpp"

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
          {"sensitivity_mujoco", changes_text(by_plant[2])}};
}

}  // namespace wmr::reproduce
