#include "experiment/run.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scenario/load.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

// "Converges" for a shipped scenario on the kinematic plant means, in numbers:
//  - e_l ends within 2 cm of zero. The exact form makes de_l/dt = k_l e_l, so e_l(40 s) is
//    e_l0 e^(-4) <= 1.25 cm for these starts (|e_l0| <= 0.66 m); the zero-order hold adds a
//    drift of about a_ref dt / (2 |k_l|) <= 0.5 cm on the curved paths.
//  - |e_theta| stays under 0.05 rad after the 10 s transient: with k_theta <= -2 its own
//    transient has decayed by e^-20, and what is left is the hold's lag on curves and the
//    kick of each sharp corner of the mixed path (about 0.02 rad at k_theta = -10).
//  - R stays within 2 cm RMS of the geometric path after the transient.
//  - Neither singularity guard acts and no NaN appears.
class ShippedScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScenario, ConvergesOnTheKinematicPlant) {
  const Scenario s =
      load_scenario(test::source_dir() / "scenarios" / (std::string(GetParam()) + ".yaml"));
  const ScenarioRun run = run_scenario(s, {PlantKind::kKinematic});
  ASSERT_EQ(run.plants.size(), 1u);
  const RunMetrics& m = run.plants[0].metrics;
  ASSERT_FALSE(run.failed());
  const double e_l0 = run.plants[0].log.rows.front().command.errors.e_l;
  EXPECT_LE(std::abs(e_l0) * std::exp(s.controller.k_l * s.timing.duration), 0.0125);
  EXPECT_LT(std::abs(m.final_e_l), 0.02);
  EXPECT_LT(m.max_abs_e_theta_settled, 0.05);
  EXPECT_LT(m.rms_cross_track_settled, 0.02);
  EXPECT_EQ(m.guarded_fraction, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Paper, ShippedScenario,
                         ::testing::Values("line", "circle", "sinusoid", "spiral", "mixed"));

TEST(SummaryJson, HoldsTheMetricsPerPlant) {
  const Scenario s = load_scenario(test::source_dir() / "scenarios/line.yaml");
  const ScenarioRun run = run_scenario(s, {PlantKind::kKinematic});
  const std::string json = summary_json(s, run);
  EXPECT_NE(json.find("\"status\": \"ok\""), std::string::npos);
  EXPECT_NE(json.find("\"kinematic\": {"), std::string::npos);
  EXPECT_NE(json.find("\"settling_time_e_l\": "), std::string::npos);
  EXPECT_NE(json.find("\"rms_cross_track\": "), std::string::npos);
}

}  // namespace
}  // namespace wmr
