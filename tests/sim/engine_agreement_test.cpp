#include "sim/engine_agreement.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wmr {
namespace {

// A run of `rows` rows at 0.05 s holding R at (0, y) with heading `theta`.
PlantRun still_run(const std::string& name, bool physics, double y, double theta = 0.0) {
  PlantRun run;
  run.log.plant = name;
  run.physics = physics;
  for (int i = 0; i < 40; ++i) {
    LogRow row;
    row.t = 0.05 * i;
    row.pose = {0.0, y, theta};
    run.log.rows.push_back(row);
  }
  return run;
}

ScenarioRun three_plants(double bullet_y, double mujoco_y) {
  ScenarioRun run;
  run.plants = {still_run("kinematic", false, 0.0), still_run("bullet", true, bullet_y),
                still_run("mujoco", true, mujoco_y)};
  run.pairs = compare_all(run.plants, 0.5);
  return run;
}

const MetricAgreement& metric(const EngineAgreement& a, const std::string& name) {
  for (const MetricAgreement& m : a.metrics) {
    if (m.name == name) return m;
  }
  throw std::runtime_error("no metric " + name);
}

TEST(ComparePairs, EveryPairInThePlantsOrder) {
  const ScenarioRun run = three_plants(0.1, 0.25);
  ASSERT_EQ(run.pairs.size(), 3u);
  EXPECT_EQ(run.pair_name(run.pairs[0], '_'), "kinematic_bullet");
  EXPECT_EQ(run.pair_name(run.pairs[1], '_'), "kinematic_mujoco");
  EXPECT_EQ(run.pair_name(run.pairs[2], '-'), "bullet-mujoco");
  EXPECT_EQ(run.gap(), &run.pairs[0].gap);
  EXPECT_DOUBLE_EQ(run.gap_between("bullet", "mujoco")->position[3], 0.15);
  EXPECT_EQ(run.gap_between("mujoco", "bullet"), nullptr);
}

// Bullet 0.1 m and MuJoCo 0.095 m from the ideal plant: 5 mm apart, under max(5 mm, 10 % of
// 0.1 m) = 1 cm: the gap is the physics'. The heading gaps are 0 for all: they agree too.
TEST(EngineAgreement, EnginesThatAgreeGivePhysics) {
  const auto a = engine_agreement(three_plants(0.1, 0.095));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->reference, "kinematic");
  EXPECT_EQ(a->engines, (std::vector<std::string>{"bullet", "mujoco"}));
  ASSERT_EQ(a->metrics.size(), PlantGap{}.fields().size());
  const MetricAgreement& rms = metric(*a, "rms_position_gap_settled");
  ASSERT_EQ(rms.engines.size(), 2u);
  EXPECT_EQ(rms.engines[0].first, "bullet");
  EXPECT_NEAR(rms.engines[0].second, 0.1, 1e-12);
  EXPECT_NEAR(rms.engines[1].second, 0.095, 1e-12);
  EXPECT_NEAR(rms.tolerance, 0.01, 1e-12);
  EXPECT_NEAR(rms.difference, 0.005, 1e-12);
  EXPECT_NEAR(rms.engines_gap, 0.005, 1e-12);
  EXPECT_EQ(rms.unit, "m");
  for (const MetricAgreement& m : a->metrics) EXPECT_EQ(m.verdict, "physics") << m.name;
  EXPECT_EQ(metric(*a, "max_heading_gap").tolerance, kEngineAgreementTolerance.angle);
}

// MuJoCo 5 cm from the ideal plant, Bullet 10 cm: the gap depends on the engine.
TEST(EngineAgreement, EnginesThatDisagreeGiveAnEngineEffect) {
  const auto a = engine_agreement(three_plants(0.1, 0.05));
  ASSERT_TRUE(a);
  for (const char* name : {"rms_position_gap", "max_position_gap", "rms_position_gap_settled"}) {
    EXPECT_EQ(metric(*a, name).verdict, "engine effect") << name;
    EXPECT_NEAR(metric(*a, name).difference, 0.05, 1e-12) << name;
  }
  EXPECT_EQ(metric(*a, "rms_heading_gap").verdict, "physics");
}

// Bullet 10 cm to one side of the ideal robot and MuJoCo 10 cm to the other: equal gaps (a
// difference of 0), but the engines are 20 cm apart, twice the effect: an engine effect.
TEST(EngineAgreement, EqualGapsOnEitherSideAreAnEngineEffect) {
  const auto a = engine_agreement(three_plants(0.1, -0.1));
  ASSERT_TRUE(a);
  const MetricAgreement& rms = metric(*a, "rms_position_gap_settled");
  EXPECT_NEAR(rms.difference, 0.0, 1e-12);
  EXPECT_NEAR(rms.engines_gap, 0.2, 1e-12);
  EXPECT_NEAR(rms.tolerance, 0.01, 1e-12);
  EXPECT_EQ(rms.verdict, "engine effect");
}

// The engines' own gap "less than" the tolerance: exactly the tolerance is an engine effect,
// whatever the difference of the two gaps to the ideal plant.
TEST(EngineAgreement, TheBoundaryIsAnEngineEffect) {
  EXPECT_EQ(agree_on("g", "m", {{"bullet", 0.0}, {"mujoco", 0.005}}, 0.005).verdict,
            "engine effect");
  EXPECT_EQ(agree_on("g", "m", {{"bullet", 0.0}, {"mujoco", 0.0049}}, 0.0049).verdict, "physics");
  EXPECT_EQ(agree_on("g", "rad", {{"bullet", 0.005}, {"mujoco", 0.0}}, 0.005).verdict,
            "engine effect");
  // The relative part, with a tolerance of 25 % (exact in binary) and no floor.
  const AgreementTolerance quarter{0.25, 0.0, 0.0};
  EXPECT_EQ(agree_on("g", "m", {{"bullet", 1.0}, {"mujoco", 0.75}}, 0.25, quarter).verdict,
            "engine effect");
  EXPECT_EQ(agree_on("g", "m", {{"bullet", 1.0}, {"mujoco", 0.8}}, 0.2, quarter).verdict,
            "physics");
  // The default: 10 % of the larger once that exceeds the 5 mm floor.
  EXPECT_DOUBLE_EQ(agreement_tolerance("m", 0.2), 0.02);
  EXPECT_DOUBLE_EQ(agreement_tolerance("m", 0.02), 0.005);
  EXPECT_DOUBLE_EQ(agreement_tolerance("rad", 0.01), 0.005);
}

TEST(EngineAgreement, AnAbsentValueIsUnknown) {
  const MetricAgreement m = agree_on("g", "m", {{"bullet", NAN}, {"mujoco", 0.1}}, 0.1);
  EXPECT_EQ(m.verdict, "unknown");
  EXPECT_TRUE(std::isnan(m.tolerance));
  EXPECT_EQ(agree_on("g", "m", {{"bullet", 0.1}, {"mujoco", 0.1}}, NAN).verdict, "unknown");
}

TEST(EngineAgreement, NeedsTheIdealPlantAndTwoEngines) {
  ScenarioRun two;
  two.plants = {still_run("kinematic", false, 0.0), still_run("bullet", true, 0.1)};
  two.pairs = compare_all(two.plants, 0.5);
  EXPECT_FALSE(engine_agreement(two));
  ScenarioRun engines_only;
  engines_only.plants = {still_run("bullet", true, 0.1), still_run("mujoco", true, 0.1)};
  engines_only.pairs = compare_all(engines_only.plants, 0.5);
  EXPECT_FALSE(engine_agreement(engines_only));
}

}  // namespace
}  // namespace wmr
