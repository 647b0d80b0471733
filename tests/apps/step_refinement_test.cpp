// physics.step_refinement: a default physics step is checked at half of it and halved while
// the check fails. The runs are made through the command line, as a user makes them, and held
// to runs made by hand at the steps the refinement names.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/in_process_cli.hpp"
#include "core/format.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WMR_UNDER_SANITIZER 1
#endif
#endif

struct MixedRuns {
  test::TempDir tmp;

  test::CliResult run(const std::string& name, std::vector<std::string> settings,
                      const std::string& scenario = "") {
    std::vector<std::string> args = {
        "run",
        scenario.empty() ? (test::source_dir() / "scenarios/mixed.yaml").string() : scenario,
        "--plant",
        "bullet",
        "--no-plots",
        "-q",
        "--out",
        (tmp / name).string()};
    for (const std::string& s : settings) args.insert(args.end(), {"--set", s});
    return test::cli(args);
  }
  nlohmann::json summary(const std::string& name) const {
    return nlohmann::json::parse(test::read_file(tmp / name / "summary.json"));
  }
  std::string csv(const std::string& name) const {
    return test::read_file(tmp / name / "bullet.csv");
  }
};

// `settings` with physics.dt set to `step` [s], to the last bit.
std::vector<std::string> at_step(std::vector<std::string> settings, double step) {
  settings.push_back("physics.dt=" + format_significant(step, 17));
  return settings;
}

// 0.5 N m motors on the mixed path at friction 0.6: the motors are at their limit through the
// last corner, where Bullet's default 1/240 s damps a heading swing that a finer step lets
// grow; the run at 1/240 s is 36 mm RMS off one at a tenth of the step (docs/physics.md). The
// refinement must end on a step whose run is within the 2 mm tolerance of a run at a tenth of
// that step: the convergence target, checked by an independent run, not by the refinement's
// own half-step figure.
TEST(StepRefinement, KeepsAStepWithinTwoMillimetresOfATenTimesFinerRun) {
  WMR_NEEDS_BULLET();
#ifdef WMR_UNDER_SANITIZER
  // 63 runs' worth of physics steps before the checks: over a minute under the sanitizers, for
  // code paths that WarnsWhereItStopsUnconverged walks too. The dev build runs it whole.
  GTEST_SKIP() << "the refinement's convergence is checked in the dev build";
#endif
  MixedRuns runs;
  const std::vector<std::string> weak = {"physics.wheel_effort=0.5", "physics.friction=0.6"};
  const test::CliResult refined = runs.run("refined", weak);
  ASSERT_EQ(refined.code, 0) << refined.err;
  const nlohmann::json r = runs.summary("refined")["plants"]["bullet"]["step_refinement"];
  ASSERT_TRUE(r.is_object());
  EXPECT_TRUE(r["converged"].get<bool>());
  const double default_step = r["default_step"].get<double>();
  const double step = r["step"].get<double>();
  EXPECT_DOUBLE_EQ(default_step, 1.0 / 240.0);
  ASSERT_LT(step, default_step);
  // Each step tried is half the one before; every check but the last is over the tolerance.
  const nlohmann::json& checks = r["checks"];
  ASSERT_GE(checks.size(), 2u);
  for (std::size_t i = 0; i < checks.size(); ++i) {
    EXPECT_DOUBLE_EQ(checks[i]["step"].get<double>(), default_step / std::pow(2.0, i));
    const double gap = checks[i]["rms_position_gap"].get<double>();
    if (i + 1 < checks.size()) {
      EXPECT_GT(gap, 0.002) << i;
    } else {
      EXPECT_LE(gap, 0.002);
    }
  }
  EXPECT_DOUBLE_EQ(checks.back()["step"].get<double>(), step);

  // The resolved scenario leaves the step to its default (a comment shows it), so running it
  // refines it again, to the same step and the same bytes.
  const std::string resolved = test::read_file(runs.tmp / "refined" / "scenario.resolved.yaml");
  EXPECT_NE(resolved.find("\n  # dt: 0.004166666666666667  # the default"), std::string::npos)
      << resolved;
  const test::CliResult again =
      runs.run("again", {}, (runs.tmp / "refined" / "scenario.resolved.yaml").string());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(runs.csv("again"), runs.csv("refined"));
  EXPECT_EQ(runs.summary("again")["plants"]["bullet"]["step_refinement"], r);

  // The kept run is the run at that step: given, the step is not refined, and the bytes agree.
  ASSERT_EQ(runs.run("at_kept", at_step(weak, step)).code, 0);
  EXPECT_EQ(runs.csv("at_kept"), runs.csv("refined"));
  EXPECT_FALSE(runs.summary("at_kept")["plants"]["bullet"].contains("step_refinement"));

  // 1.5 million steps: seconds in the dev build.
  ASSERT_EQ(runs.run("tenth", at_step(weak, step / 10.0)).code, 0);
  EXPECT_LT(test::rms_position_gap(runs.tmp / "refined" / "bullet.csv",
                                   runs.tmp / "tenth" / "bullet.csv"),
            0.002);
  // And the default step alone is not (36 mm measured): the refinement is what converges it.
  std::vector<std::string> unrefined = weak;
  unrefined.push_back("physics.step_refinement=off");
  ASSERT_EQ(runs.run("default", unrefined).code, 0);
  ASSERT_EQ(runs.run("default_tenth", at_step(unrefined, default_step / 10.0)).code, 0);
  EXPECT_GT(test::rms_position_gap(runs.tmp / "default" / "bullet.csv",
                                   runs.tmp / "default_tenth" / "bullet.csv"),
            0.01);
}

// Where the default step passes its check, the run kept is the run at the default step, byte
// for byte; a step the scenario gives is not checked at all.
TEST(StepRefinement, KeepsAConvergedDefaultAndLeavesAGivenStepAlone) {
  WMR_NEEDS_BULLET();
  MixedRuns runs;
  ASSERT_EQ(runs.run("auto", {}).code, 0);
  const nlohmann::json r = runs.summary("auto")["plants"]["bullet"]["step_refinement"];
  ASSERT_TRUE(r.is_object());
  EXPECT_TRUE(r["converged"].get<bool>());
  EXPECT_EQ(r["checks"].size(), 1u);
  EXPECT_DOUBLE_EQ(r["step"].get<double>(), r["default_step"].get<double>());
  ASSERT_EQ(runs.run("off", {"physics.step_refinement=off"}).code, 0);
  EXPECT_EQ(runs.csv("auto"), runs.csv("off"));
  EXPECT_FALSE(runs.summary("off")["plants"]["bullet"].contains("step_refinement"));
  ASSERT_EQ(runs.run("given", {"physics.dt=0.004166666666666667"}).code, 0);
  EXPECT_FALSE(runs.summary("given")["plants"]["bullet"].contains("step_refinement"));
  EXPECT_EQ(runs.csv("given"), runs.csv("off"));
}

// A refinement that may not halve the step keeps the default and says that the step is not
// converged, naming the key that would let it go on.
TEST(StepRefinement, WarnsWhereItStopsUnconverged) {
  WMR_NEEDS_BULLET();
  MixedRuns runs;
  const test::CliResult capped =
      runs.run("capped",
               {"physics.wheel_effort=0.5", "physics.friction=0.6", "physics.max_step_halvings=0"});
  ASSERT_EQ(capped.code, 0) << capped.err;
  const nlohmann::json bullet = runs.summary("capped")["plants"]["bullet"];
  const nlohmann::json& r = bullet["step_refinement"];
  EXPECT_FALSE(r["converged"].get<bool>());
  EXPECT_EQ(r["checks"].size(), 1u);
  EXPECT_GT(r["checks"][0]["rms_position_gap"].get<double>(), 0.002);
  EXPECT_EQ(r["stopped"], "physics.max_step_halvings = 0 reached");
  bool warned = false;
  for (const auto& w : bullet["warnings"]) {
    warned = warned || w.get<std::string>().find("physics.max_step_halvings = 0 reached") !=
                           std::string::npos;
  }
  EXPECT_TRUE(warned) << bullet["warnings"].dump();
}

}  // namespace
}  // namespace wmr
