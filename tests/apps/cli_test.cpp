#include "apps/cli.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <tuple>

#include "apps/in_process_cli.hpp"
#include "apps/wmr_process.hpp"
#include "core/format.hpp"
#include "core/process.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace wmr {
namespace {

std::string frame_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05zu.png", index);
  return name;
}

using test::cli;
using test::CliResult;

std::string scenario(const char* name) {
  return (test::source_dir() / "scenarios" / (std::string(name) + ".yaml")).string();
}

TEST(CliRun, WritesTheLogAndSummaryByTheContract) {
  test::TempDir tmp;
  const CliResult r = cli({"run", scenario("circle"), "--out", (tmp / "out").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("rms_e_l [m]"), std::string::npos);
  const auto lines = test::lines_of(test::read_file(tmp / "out/kinematic.csv"));
  // N = round(40 / 0.05) = 800, so 801 rows after the header.
  ASSERT_EQ(lines.size(), 802u);
  EXPECT_EQ(lines[0].rfind("t,x,y,theta,x_ref,y_ref,e_l,e_theta,omega_r,omega_l", 0), 0u);
  EXPECT_EQ(test::cells_of(lines[1])[0], "0");
  EXPECT_EQ(test::cells_of(lines[801])[0], "40");
  EXPECT_TRUE(fs::exists(tmp / "out/summary.json"));
}

TEST(CliRun, TwoRunsGiveIdenticalBytes) {
  WMR_NEEDS_BULLET();
  test::TempDir tmp;
  ASSERT_EQ(cli({"run", scenario("mixed"), "--out", (tmp / "a").string(), "-q"}).code, 0);
  ASSERT_EQ(cli({"run", scenario("mixed"), "--out", (tmp / "b").string(), "-q"}).code, 0);
  for (const char* file : {"kinematic.csv", "bullet.csv", "comparison.csv", "summary.json"}) {
    EXPECT_EQ(test::read_file(tmp / "a" / file), test::read_file(tmp / "b" / file)) << file;
  }
}

TEST(CliRun, SetOverridesAKey) {
  test::TempDir tmp;
  ASSERT_EQ(cli({"run", scenario("mixed"), "--out", (tmp / "o").string(), "-q", "--set",
                 "controller.k_theta=-35"})
                .code,
            0);
  EXPECT_NE(test::read_file(tmp / "o/summary.json").find("\"k_theta\": -35"), std::string::npos);
}

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

// Every plant: each pair's gap, then one verdict line per gap metric.
TEST(CliRun, AllPlantsPrintEveryPairAndTheEnginesVerdict) {
  WMR_NEEDS_BULLET();
  WMR_NEEDS_MUJOCO();
  test::TempDir tmp;
  const CliResult r = cli({"run", scenario("line"), "--plant", "all", "--set", "duration=12",
                           "--out", (tmp / "o").string(), "--no-plots"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count_of(r.out, "gap between "), 3u) << r.out;
  const auto kb = r.out.find("gap between kinematic and bullet:");
  const auto km = r.out.find("gap between kinematic and mujoco:");
  const auto bm = r.out.find("gap between bullet and mujoco:");
  EXPECT_TRUE(kb < km && km < bm && bm != std::string::npos) << r.out;
  EXPECT_EQ(count_of(r.out, ": physics\n") + count_of(r.out, ": engine effect\n"), 6u) << r.out;
  EXPECT_NE(r.out.find("  rms_position_gap_settled: bullet "), std::string::npos) << r.out;
  EXPECT_GT(r.out.find("physics? (only if the engines are closer to each other than"), bm);
  for (const char* file : {"comparison.csv", "comparison_kinematic_bullet.csv",
                           "comparison_kinematic_mujoco.csv", "comparison_bullet_mujoco.csv"}) {
    EXPECT_TRUE(fs::exists(tmp / "o" / file)) << file;
  }
}

// At friction 0.3 on the mixed path both engines' robots slide in the corners, each about
// 10 cm RMS from the ideal one after the transient (Bullet 113 mm, MuJoCo 102 mm: they agree on
// the size of the gap), but 21 mm RMS from each other (33 mm before Bullet's friction became
// Coulomb's; at friction 0.15 they are 9 mm apart, physics, and at 0.5, 10 mm: just over). The
// verdict is physics only where the engines are closer to each other than max(5 mm or 5 mrad, 10 %
// of the larger gap); the rule is worked out here from summary.json's figures, and the printed line
// names the engines' gap.
TEST(CliRun, TheVerdictAsksTheEnginesToBeCloseToEachOther) {
  WMR_NEEDS_BULLET();
  WMR_NEEDS_MUJOCO();
  test::TempDir tmp;
  const CliResult r =
      cli({"run", (test::source_dir() / "scenarios/mixed.yaml").string(), "--plant", "all", "--set",
           "physics.friction=0.3", "--out", (tmp / "o").string(), "--no-plots"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(test::read_file(tmp / "o/summary.json"));
  const nlohmann::json& metrics = summary["engine_agreement"]["metrics"];
  ASSERT_EQ(metrics.size(), 6u);
  for (const auto& [name, m] : metrics.items()) {
    const double larger =
        std::max(m["values"]["bullet"].get<double>(), m["values"]["mujoco"].get<double>());
    const double tolerance = std::max(0.005, 0.1 * larger);
    EXPECT_NEAR(m["tolerance"].get<double>(), tolerance, 1e-15) << name;
    EXPECT_EQ(m["verdict"],
              m["engines_gap"].get<double>() < tolerance ? "physics" : "engine effect")
        << name;
  }
  const nlohmann::json& settled = metrics["rms_position_gap_settled"];
  EXPECT_NEAR(settled["values"]["bullet"].get<double>(), 0.113, 0.005);
  EXPECT_NEAR(settled["values"]["mujoco"].get<double>(), 0.102, 0.005);
  EXPECT_GT(settled["engines_gap"].get<double>(), 0.02);
  EXPECT_EQ(settled["verdict"], "engine effect");
  EXPECT_NE(r.out.find("  rms_position_gap_settled: bullet 0.113 m, mujoco 0.102 m; the engines "
                       "disagree, 0.0215 m apart, over 0.0113 m: engine effect\n"),
            std::string::npos)
      << r.out;
}

// --check-steps reruns each physics plant at half its step. The second method: the same run
// made by hand with that step set, and the RMS distance between the two logs' positions.
// Bullet at friction 0.3 with 0.5 N m motors is not converged at its default step (it moves by
// 4.1 mm RMS): a warning names physics.dt. (The check, not the refinement of a default step, is
// what this test is about: physics.step_refinement is off for it.) MuJoCo's step is its own key,
// mujoco.timestep.
TEST(CliRun, CheckStepsReportsWhatAHalfStepRunMoves) {
  WMR_NEEDS_BULLET();
  WMR_NEEDS_MUJOCO();
  test::TempDir tmp;
  const auto run = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = {"run", (test::source_dir() / "scenarios/mixed.yaml").string(),
                                     "--no-plots", "--out", (tmp / name).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return cli(args);
  };
  const std::vector<std::string> sliding = {"--plant", "bullet",
                                            "--set",   "physics.friction=0.3",
                                            "--set",   "physics.wheel_effort=0.5",
                                            "--set",   "physics.step_refinement=off"};
  const std::vector<std::string> short_run = {"--plant", "mujoco", "--set", "duration=10"};
  for (const auto& [name, settings] :
       {std::pair{"bullet", sliding}, std::pair{"mujoco", short_run}}) {
    std::vector<std::string> checked_args = settings;
    checked_args.push_back("--check-steps");
    const CliResult checked = run(std::string(name) + "_checked", checked_args);
    ASSERT_EQ(checked.code, 0) << checked.err;
    const nlohmann::json summary = nlohmann::json::parse(
        test::read_file(tmp / (std::string(name) + "_checked") / "summary.json"));
    ASSERT_EQ(summary["step_checks"].size(), 1u) << name;
    const nlohmann::json& c = summary["step_checks"][0];
    EXPECT_EQ(c["plant"], name);
    std::vector<std::string> half_args = settings;
    half_args.insert(half_args.end(),
                     {"--set", c["step_key"].get<std::string>() + "=" +
                                   format_significant(c["half_step"].get<double>(), 17)});
    ASSERT_EQ(run(std::string(name) + "_half", half_args).code, 0) << name;
    EXPECT_NEAR(c["rms_position_gap"].get<double>(),
                test::rms_position_gap(
                    tmp / (std::string(name) + "_checked") / (std::string(name) + ".csv"),
                    tmp / (std::string(name) + "_half") / (std::string(name) + ".csv")),
                1e-12)
        << name;
    if (std::string(name) == "bullet") {
      EXPECT_EQ(c["step_key"], "physics.dt");
      EXPECT_GT(c["rms_position_gap"].get<double>(), 0.002);
      EXPECT_NE(checked.err.find("wmr: warning: bullet: at half its step (physics.dt = 0.002083 "
                                 "s) the run moves by"),
                std::string::npos)
          << checked.err;
    } else {
      // The mixed path's first 10 s at the defaults: within the tolerance (0.28 mm on the whole
      // 40 s, measured 2026-12-24), so no warning.
      EXPECT_EQ(c["step_key"], "mujoco.timestep");
      EXPECT_LT(c["rms_position_gap"].get<double>(), 0.002);
      EXPECT_EQ(checked.err.find("at half its step"), std::string::npos) << checked.err;
      EXPECT_NE(checked.out.find("step check: mujoco at half its step (mujoco.timestep = "),
                std::string::npos)
          << checked.out;
    }
  }
}

TEST(CliRun, TwoPlantsPrintOneGapAndNoVerdict) {
  WMR_NEEDS_BULLET();
  test::TempDir tmp;
  const CliResult r = cli({"run", scenario("line"), "--plant", "both", "--set", "duration=1",
                           "--out", (tmp / "o").string(), "--no-plots"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count_of(r.out, "gap between kinematic and bullet:\n"), 1u) << r.out;
  EXPECT_EQ(count_of(r.out, "gap between "), 1u) << r.out;
  EXPECT_EQ(r.out.find("engines agree"), std::string::npos) << r.out;
}

TEST(CliSweep, WritesOneRowPerValue) {
  test::TempDir tmp;
  const CliResult r = cli({"sweep", scenario("mixed"), "--param", "controller.k_l", "--values",
                           "-0.1,-0.2,-0.5,-1.0", "--out", (tmp / "s").string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::lines_of(test::read_file(tmp / "s/sweep.csv")).size(), 5u);
}

// A value past the held step's limit at d = rho (-35 on the mixed path) warns in its run's
// summary.json, and the sweep counts it on stderr.
TEST(CliSweep, CountsTheRunsWithWarnings) {
  test::TempDir tmp;
  const CliResult r =
      cli({"sweep", scenario("mixed"), "--param", "controller.k_theta", "--values", "-2,-35.5",
           "--plant", "kinematic", "--no-plots", "--out", (tmp / "s").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("wmr: warning: 1 sweep runs have warnings"), std::string::npos) << r.err;
  const auto past =
      nlohmann::json::parse(test::read_file(tmp / "s/001_k_theta=-35.5/summary.json"));
  ASSERT_EQ(past["warnings"].size(), 1u);
  EXPECT_EQ(past["warnings"][0].get<std::string>().substr(0, 28), "scenario: controller.k_theta");
  const auto inside = nlohmann::json::parse(test::read_file(tmp / "s/000_k_theta=-2/summary.json"));
  EXPECT_TRUE(inside["warnings"].empty());
}

// The sweep's folder holds the scenario every run started from, before the swept key: read
// back, it has the --set value and the file's own k_l, and sweeping it again gives the same
// runs byte for byte.
TEST(CliSweep, TheFolderHoldsTheBaseScenarioThatSweepsAgain) {
  test::TempDir tmp;
  const std::vector<std::string> sweep_args{"--param", "controller.k_l", "--values",   "-0.3,-0.6",
                                            "--plant", "kinematic",      "--no-plots", "-q"};
  std::vector<std::string> first{"sweep",      scenario("mixed"), "--set",
                                 "duration=3", "--out",           (tmp / "a").string()};
  first.insert(first.end(), sweep_args.begin(), sweep_args.end());
  ASSERT_EQ(cli(first).code, 0);
  const fs::path base_file = tmp / "a/scenario.resolved.yaml";
  const Scenario base = load_scenario(base_file);
  const Scenario original = load_scenario(scenario("mixed"));
  EXPECT_EQ(base.timing.duration, 3.0);
  EXPECT_EQ(base.controller.get<CarrotIolParams>().k_l,
            original.controller.get<CarrotIolParams>().k_l);
  std::vector<std::string> again{"sweep", base_file.string(), "--out", (tmp / "b").string()};
  again.insert(again.end(), sweep_args.begin(), sweep_args.end());
  ASSERT_EQ(cli(again).code, 0);
  for (const char* run : {"000_k_l=-0.3", "001_k_l=-0.6"}) {
    EXPECT_EQ(test::read_file(tmp / "a" / run / "kinematic.csv"),
              test::read_file(tmp / "b" / run / "kinematic.csv"))
        << run;
  }
  EXPECT_EQ(test::read_file(tmp / "a/sweep.csv"), test::read_file(tmp / "b/sweep.csv"));
}

// A list of values that start with '-' is one argument, with or without '='; the table of
// runs, sorted and with its best marked, is printed and written to sweep.md.
TEST(CliSweep, NegativeValuesInOneListAndTheSortedTable) {
  for (const std::vector<std::string>& values :
       {std::vector<std::string>{"--values", "-1,-5"}, {"--values=-1,-5"}}) {
    test::TempDir tmp;
    std::vector<std::string> args{"sweep",
                                  scenario("line"),
                                  "--param",
                                  "controller.k_theta",
                                  "--plant",
                                  "kinematic",
                                  "--set",
                                  "duration=4",
                                  "--no-plots",
                                  "--out",
                                  (tmp / "s").string()};
    args.insert(args.end(), values.begin(), values.end());
    const CliResult r = cli(args);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(test::lines_of(test::read_file(tmp / "s/sweep.csv")).size(), 3u);
    EXPECT_TRUE(fs::exists(tmp / "s/000_k_theta=-1/kinematic.csv"));
    EXPECT_TRUE(fs::exists(tmp / "s/001_k_theta=-5/kinematic.csv"));
    EXPECT_NE(r.out.find("sorted by rms_cross_track_settled on kinematic [mm], smallest first"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(count_of(r.out, "<- best"), 1u) << r.out;
    EXPECT_EQ(count_of(test::read_file(tmp / "s/sweep.md"), "(best)"), 1u);
  }
}

TEST(CliHelp, EveryPageHasExamplesAndShowsTypesAndChoices) {
  for (const std::vector<std::string>& page : {std::vector<std::string>{"--help"},
                                               {"run", "--help"},
                                               {"sweep", "--help"},
                                               {"compare", "--help"},
                                               {"validate", "--help"},
                                               {"keys", "--help"}}) {
    const CliResult r = cli(page);
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("Example"), std::string::npos) << page.front() << r.out;
    EXPECT_NE(r.out.find("  wmr "), std::string::npos) << page.front() << r.out;
  }
  const std::string run = cli({"run", "--help"}).out;
  EXPECT_NE(run.find("--camera top|chase|follow"), std::string::npos) << run;
  EXPECT_NE(run.find("--fps NUMBER>0"), std::string::npos) << run;
  const std::string sweep = cli({"sweep", "--help"}).out;
  EXPECT_NE(sweep.find("--metric [PLANT.]METRIC"), std::string::npos) << sweep;
  EXPECT_NE(sweep.find("--values=-1,-5"), std::string::npos) << sweep;
}

// compare.csv's gains are one JSON object per row, with the scenario's gains as numbers; the
// settled maximum leaves out the start offset that the whole run's maximum is.
TEST(CliCompare, GainsAreJsonAndTheMaximumIsTakenAfterTheTransient) {
  test::TempDir tmp;
  const CliResult r =
      cli({"compare", scenario("mixed"), "--controllers", "carrot_iol,kanayama", "--plant",
           "kinematic", "--set", "duration=12", "--no-plots", "--out", (tmp / "c").string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto lines = test::lines_of(test::read_file(tmp / "c/compare.csv"));
  ASSERT_EQ(lines.size(), 3u);
  const auto header = test::cells_of(lines[0]);
  EXPECT_EQ(header.back(), "gains");
  const std::string& row = lines[1];
  ASSERT_EQ(row.back(), '"');
  std::string quoted = row.substr(row.find(",\"{") + 2);
  quoted = quoted.substr(0, quoted.size() - 1);
  std::string json;
  for (std::size_t i = 0; i < quoted.size(); ++i) {
    json += quoted[i];
    if (quoted[i] == '"') ++i;  // CSV doubles each quote
  }
  const auto gains = nlohmann::json::parse(json);
  const Scenario s = load_scenario(scenario("mixed"));
  EXPECT_DOUBLE_EQ(gains.at("k_l").get<double>(), s.controller.get<CarrotIolParams>().k_l);
  EXPECT_DOUBLE_EQ(gains.at("k_theta").get<double>(), s.controller.get<CarrotIolParams>().k_theta);
  const auto cells = test::cells_of(row);
  const auto at = [&](const char* name) {
    return std::stod(cells[static_cast<std::size_t>(std::find(header.begin(), header.end(), name) -
                                                    header.begin())]);
  };
  // The robot starts off the path: the whole run's maximum is at t = 0, the distance of the
  // initial pose from the path's start (the path begins at the origin along +x).
  const double start_offset = std::hypot(s.initial_pose.x, s.initial_pose.y);
  EXPECT_NEAR(at("max_cross_track"), start_offset, 1e-6);
  EXPECT_LT(at("max_cross_track_settled"), 0.5 * at("max_cross_track"));
  EXPECT_GE(at("max_cross_track_settled"), at("rms_cross_track_settled"));
}

// The comparison's folder holds the scenario every controller ran; comparing on it again
// gives the same table.
TEST(CliCompare, TheFolderHoldsTheBaseScenarioThatComparesAgain) {
  test::TempDir tmp;
  const std::vector<std::string> rest{
      "--controllers", "kanayama,pure_pursuit", "--plant", "kinematic", "--no-plots", "-q"};
  std::vector<std::string> first{"compare", scenario("circle"),  "--set", "duration=2",
                                 "--out",   (tmp / "a").string()};
  first.insert(first.end(), rest.begin(), rest.end());
  ASSERT_EQ(cli(first).code, 0);
  const fs::path base_file = tmp / "a/scenario.resolved.yaml";
  const Scenario base = load_scenario(base_file);
  EXPECT_EQ(base.timing.duration, 2.0);
  EXPECT_EQ(base.controller.type, "carrot_iol");  // the file's, not a compared controller's
  std::vector<std::string> again{"compare", base_file.string(), "--out", (tmp / "b").string()};
  again.insert(again.end(), rest.begin(), rest.end());
  ASSERT_EQ(cli(again).code, 0);
  EXPECT_EQ(test::read_file(tmp / "a/compare.csv"), test::read_file(tmp / "b/compare.csv"));
}

TEST(CliCompare, WritesOneRowPerControllerAndPlant) {
  WMR_NEEDS_BULLET();
  test::TempDir tmp;
  const CliResult r =
      cli({"compare", scenario("circle"), "--controllers", "kanayama,pure_pursuit,kanayama",
           "--plant", "both", "--set", "duration=2", "--out", (tmp / "c").string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto lines = test::lines_of(test::read_file(tmp / "c/compare.csv"));
  ASSERT_EQ(lines.size(), 5u);
  const std::vector<std::pair<std::string, std::string>> expected = {{"kanayama", "kinematic"},
                                                                     {"kanayama", "bullet"},
                                                                     {"pure_pursuit", "kinematic"},
                                                                     {"pure_pursuit", "bullet"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto cells = test::cells_of(lines[i + 1]);
    EXPECT_EQ(cells[0], expected[i].first);
    EXPECT_EQ(cells[1], expected[i].second);
    EXPECT_EQ(cells[2], "ok");
  }
  for (const char* controller : {"kanayama", "pure_pursuit"}) {
    const fs::path folder = tmp / "c" / controller;
    EXPECT_TRUE(fs::exists(folder / "kinematic.csv")) << controller;
    EXPECT_TRUE(fs::exists(folder / "bullet.csv")) << controller;
    EXPECT_NE(test::read_file(folder / "summary.json")
                  .find("\"type\": \"" + std::string(controller) + "\""),
              std::string::npos);
  }
  const std::string md = test::read_file(tmp / "c/compare.md");
  EXPECT_NE(md.find("| kanayama | bullet |"), std::string::npos);
  EXPECT_NE(md.find("| pure_pursuit | kinematic |"), std::string::npos);
}

TEST(CliRun, RenderWritesFramesAndPlots) {
  WMR_NEEDS_BULLET();
  WMR_NEEDS_FRAMES();
  test::TempDir tmp;
  const CliResult r =
      cli({"run", scenario("circle"), "--plant", "both", "--out", (tmp / "o").string(), "-q",
           "--render", "--set", "duration=1", "--fps", "10"});
  ASSERT_EQ(r.code, 0) << r.err;
  // Both plants in one scene: round(1 s * 10 fps) + 1 = 11 frames in both/.
  for (int k = 0; k <= 10; ++k) {
    EXPECT_TRUE(fs::exists(tmp / "o/both" / frame_name(static_cast<std::size_t>(k)))) << k;
  }
  EXPECT_FALSE(fs::exists(tmp / "o/both" / frame_name(11)));
  EXPECT_TRUE(fs::exists(tmp / "o/paths.png"));
  EXPECT_TRUE(fs::exists(tmp / "o/errors.png"));
  // Quiet: no progress lines.
  EXPECT_EQ(r.err, "");
}

TEST(CliRun, RenderOneFolderPerSinglePlant) {
  WMR_NEEDS_FRAMES();
  test::TempDir tmp;
  ASSERT_EQ(cli({"run", scenario("line"), "--out", (tmp / "o").string(), "-q", "--render",
                 "--plant", "kinematic", "--set", "duration=0.5", "--no-plots"})
                .code,
            0);
  EXPECT_TRUE(fs::exists(tmp / "o/kinematic/frame_00010.png"));
  EXPECT_FALSE(fs::exists(tmp / "o/paths.png"));
}

// A video without ffmpeg is refused before any work, with the command that installs it.
TEST(CliRun, AVideoWithoutFfmpegIsRefusedUpFront) {
  WMR_NEEDS_FRAMES();
  test::TempDir tmp;
  fs::create_directory(tmp / "bin");  // a PATH with nothing on it
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", (tmp / "bin").c_str(), 1);
  const CliResult r =
      cli({"run", scenario("line"), "--video", "--no-plots", "--out", (tmp / "o").string()});
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("ffmpeg is not installed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("apt-get install ffmpeg"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "o"));
}

// A gnuplot that fails (here a script first on PATH that complains and exits 3) costs the
// plots, not the run: exit 0, a line that says where gnuplot's messages are, and the output
// committed with its script and that log, both in the manifest (so that the next run may
// replace the folder).
TEST(CliRun, AFailingGnuplotIsNamedAndTheOutputKeptWithItsLog) {
  test::TempDir tmp;
  fs::create_directory(tmp / "bin");
  test::write_text(tmp / "bin/gnuplot",
                   "#!/bin/sh\necho \"gnuplot: no cairo today\" >&2\nexit 3\n");
  fs::permissions(tmp / "bin/gnuplot", fs::perms::owner_all);
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", ((tmp / "bin").string() + ":" + path).c_str(), 1);
  const CliResult r =
      cli({"run", scenario("line"), "--plant", "kinematic", "-q", "--out", (tmp / "o").string()});
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "wmr: gnuplot failed (see plots.gp.log in the output folder); no plots\n");
  EXPECT_EQ(test::read_file(tmp / "o/plots.gp.log"), "gnuplot: no cairo today\n");
  EXPECT_TRUE(fs::exists(tmp / "o/plots.gp"));
  EXPECT_TRUE(fs::exists(tmp / "o/summary.json"));
  EXPECT_FALSE(fs::exists(tmp / "o/paths.png"));
  const std::string manifest = test::read_file(tmp / "o/.wmr-manifest.json");
  EXPECT_NE(manifest.find("\"plots.gp.log\""), std::string::npos);
  EXPECT_EQ(cli({"run", scenario("line"), "--plant", "kinematic", "-q", "--no-plots", "--out",
                 (tmp / "o").string()})
                .code,
            0);
  EXPECT_FALSE(fs::exists(tmp / "o/plots.gp.log"));
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(tmp.path())) left.push_back(e.path().filename());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"bin", "o"}));
}

// A scenario in `dir` whose robot stays at the centre of a samples path of 24 laps of a 2 m
// circle that never quite close: each of its 5,001 rows' cross-track distance would test
// every one of the path's 20,000 segments, 100 million tests, past the metric's budget
// (2^26 in all for a run this short).
std::string centre_of_laps(const fs::path& dir) {
  std::string laps = "t,x,y\n";
  for (int k = 0; k <= 500; ++k) {
    const double angle = 2.0 * 3.14159265358979 * k / 20.5;
    laps += std::to_string(0.5 * k) + "," + std::to_string(2.0 * std::cos(angle)) + "," +
            std::to_string(2.0 * std::sin(angle)) + "\n";
  }
  test::write_text(dir / "laps.csv", laps);
  test::write_text(dir / "centre.yaml",
                   "duration: 250\ninitial_pose: [0, 0, 0]\n"
                   "controller: { max_wheel_speed: 0.000001 }\n"
                   "trajectory: { type: samples, file: laps.csv }\n");
  return (dir / "centre.yaml").string();
}

// Past its budget the cross-track metric is absent, never an estimate: the run is ok, its
// cross-track metrics are null and its column nan, and a warning line says why.
TEST(CliRun, CrossTrackPastItsBudgetIsAbsentWithAWarning) {
  test::TempDir tmp;
  const CliResult r = cli({"run", centre_of_laps(tmp.path()), "--plant", "kinematic", "--no-plots",
                           "--out", (tmp / "o").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("wmr: warning: kinematic: the cross-track distances are absent (null in "
                       "summary.json, nan in kinematic.csv)"),
            std::string::npos)
      << r.err;
  // The robot creeps at 1e-6 rad/s on purpose, which the checks before the run also say.
  EXPECT_NE(r.err.find("wmr: warning: the reference reaches"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
  const auto summary = nlohmann::json::parse(test::read_file(tmp / "o/summary.json"));
  const auto& kinematic = summary["plants"]["kinematic"];
  for (const char* metric : {"rms_cross_track", "max_cross_track", "rms_cross_track_settled",
                             "max_cross_track_settled"}) {
    EXPECT_TRUE(kinematic[metric].is_null()) << metric;
  }
  EXPECT_TRUE(kinematic["rms_e_l"].is_number());
  ASSERT_EQ(summary["warnings"].size(), 2u);
  EXPECT_EQ(summary["warnings"][0].get<std::string>().substr(0, 30),
            "scenario: the reference reache");
  const auto lines = test::lines_of(test::read_file(tmp / "o/kinematic.csv"));
  ASSERT_EQ(lines.size(), 5002u);
  const auto header = test::cells_of(lines[0]);
  const auto column = std::find(header.begin(), header.end(), "cross_track") - header.begin();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    ASSERT_EQ(test::cells_of(lines[i])[static_cast<std::size_t>(column)], "nan") << i;
  }
}

// The comparison's plots share one cross-track scale over every run; a run whose column is
// all nan once made gnuplot stop there, and the comparison lost its plots.
TEST(CliCompare, PlotsRunsWhoseCrossTrackIsAbsent) {
  if (!find_program("gnuplot")) GTEST_SKIP() << "no gnuplot";
  test::TempDir tmp;
  const CliResult r =
      cli({"compare", centre_of_laps(tmp.path()), "--controllers", "carrot_iol,kanayama", "--plant",
           "kinematic", "-q", "--out", (tmp / "o").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("gnuplot failed"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(tmp / "o/cross_track_kinematic.png"));
  EXPECT_TRUE(fs::exists(tmp / "o/paths_kinematic.png"));
}

// --video alone streams the frames into video.mp4 and writes no PNG; with --frames too, both.
TEST(CliRun, VideoAloneWritesNoPngs) {
  WMR_NEEDS_FRAMES();
  if (!find_program("ffmpeg")) GTEST_SKIP() << "no ffmpeg";
  test::TempDir tmp;
  const CliResult r = cli({"run", scenario("line"), "--video", "--plant", "kinematic", "-q",
                           "--no-plots", "--set", "duration=0.5", "--out", (tmp / "o").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(tmp / "o/kinematic/video.mp4"));
  EXPECT_FALSE(fs::exists(tmp / "o/kinematic" / frame_name(0)));
  const CliResult both =
      cli({"run", scenario("line"), "--video", "--frames", "--speed", "1", "--plant", "kinematic",
           "-q", "--no-plots", "--set", "duration=0.5", "--out", (tmp / "p").string()});
  ASSERT_EQ(both.code, 0) << both.err;
  EXPECT_TRUE(fs::exists(tmp / "p/kinematic/video.mp4"));
  EXPECT_TRUE(fs::exists(tmp / "p/kinematic" / frame_name(10)));
}

// An MP4 video is 720p, for a talk's screen, where the scenario sizes no frame; PNG frames alone
// and a GIF (held in memory whole by ffmpeg) stay 640 x 480; a size the scenario gives is kept,
// the other side at its plain default.
TEST(CliRun, AVideoIs720pUnlessTheScenarioSizesItsFrames) {
  WMR_NEEDS_FRAMES();
  if (!find_program("ffmpeg")) GTEST_SKIP() << "no ffmpeg";
  test::TempDir tmp;
  const auto frame_size = [&](const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> argv{
        "run",        scenario("line"), "--frames",     "--plant", "kinematic",         "-q",
        "--no-plots", "--set",          "duration=0.1", "--out",   (tmp / out).string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    const CliResult r = cli(argv);
    EXPECT_EQ(r.code, 0) << r.err;
    return test::png_size(tmp / out / "kinematic" / frame_name(0));
  };
  EXPECT_EQ(frame_size("video", {"--video"}), std::pair(1280u, 720u));
  EXPECT_EQ(frame_size("frames", {}), std::pair(640u, 480u));
  EXPECT_EQ(frame_size("gif", {"--gif"}), std::pair(640u, 480u));
  EXPECT_EQ(frame_size("wide", {"--video", "--set", "render.width=800"}), std::pair(800u, 480u));
  // ffmpeg's own reading of the video's size.
  const fs::path video = tmp / "video/kinematic/video.mp4";
  ASSERT_EQ(run_program({"ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries",
                         "stream=width,height", "-of", "csv=p=0", video.string()},
                        tmp.path(), tmp / "probe.txt"),
            0);
  EXPECT_EQ(test::read_file(tmp / "probe.txt"), "1280,720\n");
}

// A build without an optional part says so before any work: exit 2, nothing written.
TEST(CliRun, AMissingPartIsRefusedUpFront) {
  test::TempDir tmp;
  if (!WMR_WITH_FRAMES) {
    const CliResult r = cli({"run", scenario("line"), "--render", "--out", (tmp / "o").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("frames are not built into this wmr"), std::string::npos) << r.err;
  }
  if (!WMR_WITH_BULLET) {
    const CliResult r =
        cli({"run", scenario("line"), "--plant", "bullet", "--out", (tmp / "o").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("the bullet plant is not built into this wmr"), std::string::npos)
        << r.err;
  }
  if (WMR_WITH_FRAMES && WMR_WITH_BULLET) GTEST_SKIP() << "every part is built in";
  EXPECT_TRUE(fs::is_empty(tmp.path()));
}

TEST(CliValidate, ReportsOk) {
  const CliResult r = cli({"validate", scenario("spiral")});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find(": ok (spiral, 800 steps, trajectory spiral)"), std::string::npos);
}

// validate said ok for a scenario that `wmr run` refuses before its work: physics steps over
// the limit. It now refuses it too, exit 2, with the same one line; the kinematic plant alone
// steps no physics, and --plant kinematic is ok.
TEST(CliValidate, RefusesWhatRunRefusesBeforeItsWork) {
  WMR_NEEDS_BULLET();
  test::TempDir tmp;
  const std::string base = "duration: 10\ninitial_pose: [0, 0, 0]\ntrajectory: { type: line }\n";
  for (const auto& [name, physics, message] :
       {std::tuple{"dt.yaml", "physics: { dt: 1e-12 }\n",
                   "physics.dt: the bullet run needs 10200000000000 physics steps"},
        {"dt22.yaml", "physics: { dt: 1e-22 }\n", "the bullet run needs about 1.02e+23"},
        {"settle.yaml", "physics: { settle_time: 1e9 }\n",
         "the bullet run needs 240000002400 physics steps"}}) {
    const std::string file = (tmp / name).string();
    test::write_text(file, base + physics);
    const CliResult validated = cli({"validate", file});
    EXPECT_EQ(validated.code, 2) << name;
    EXPECT_EQ(validated.out, "") << name;
    EXPECT_NE(validated.err.find(message), std::string::npos) << validated.err;
    EXPECT_EQ(std::count(validated.err.begin(), validated.err.end(), '\n'), 1) << validated.err;
    const CliResult ran = cli({"run", file, "--out", (tmp / "out").string()});
    EXPECT_EQ(ran.code, 2) << name;
    EXPECT_EQ(validated.err, ran.err);
    EXPECT_EQ(cli({"validate", file, "--plant", "kinematic"}).code, 0) << name;
  }
  EXPECT_FALSE(fs::exists(tmp / "out"));
}

TEST(CliHelp, ExitsZero) {
  EXPECT_EQ(cli({"--help"}).code, 0);
  EXPECT_EQ(cli({"sweep", "--help"}).code, 0);
  EXPECT_NE(cli({"sweep", "--help"}).out.find("--shard"), std::string::npos);
}

// Each class of bad input: exit code 2, one line on stderr naming the problem, and nothing
// written to the output side.
struct BadCall {
  const char* label;
  std::vector<std::string> args;  // "@in" and "@out" stand for the two temporary folders
  std::string message;
};

void PrintTo(const BadCall& c, std::ostream* os) { *os << c.label; }

class CliBadInput : public ::testing::TestWithParam<BadCall> {};

TEST_P(CliBadInput, ExitsTwoWithOneLineAndWritesNothing) {
  test::TempDir in, out;
  test::write_text(in / "typo.yaml",
                   "duration: 10\ninitial_pose: [0, 0, 0]\ntrajectory: { type: line }\n"
                   "controller: { k_thetta: -2 }\n");
  test::write_text(in / "file.txt", "x");
  test::write_text(in / "bad.urdf", "<robot name=\"r\"><link name=\"a\"></robot>");
  test::write_text(in / "bad_model.yaml",
                   "duration: 10\ninitial_pose: [0, 0, 0]\ntrajectory: { type: line }\n"
                   "robot: { model: bad.urdf }\n");
  test::write_text(in / "no_wheels.urdf",
                   "<robot name=\"r\"><link name=\"base_link\"><inertial><mass value=\"1\"/>"
                   "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>"
                   "</inertial></link></robot>");
  test::write_text(in / "no_wheels.yaml",
                   "duration: 10\ninitial_pose: [0, 0, 0]\ntrajectory: { type: line }\n"
                   "robot: { model: no_wheels.urdf }\n");
  fs::create_directories(in / "occupied");
  test::write_text(in / "occupied/mine.txt", "keep");
  std::vector<std::string> args;
  for (std::string a : GetParam().args) {
    if (a.rfind("@in", 0) == 0) a = in.path().string() + a.substr(3);
    if (a.rfind("@out", 0) == 0) a = out.path().string() + a.substr(4);
    args.push_back(a);
  }
  const CliResult r = cli(args);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
  EXPECT_TRUE(fs::is_empty(out.path()));
  EXPECT_EQ(test::read_file(in / "occupied/mine.txt"), "keep");
  EXPECT_EQ(std::distance(fs::directory_iterator(in.path()), fs::directory_iterator()), 7);
}

INSTANTIATE_TEST_SUITE_P(
    AllClasses, CliBadInput,
    ::testing::Values(
        BadCall{"unknown_key",
                {"run", "@in/typo.yaml", "--out", "@out/r"},
                "typo.yaml:4:15: controller.k_thetta: unknown key; did you mean \"k_theta\"?"},
        BadCall{
            "missing_file", {"run", "@in/none.yaml", "--out", "@out/r"}, "none.yaml: no such file"},
        BadCall{"directory_as_scenario",
                {"run", "@in", "--out", "@out/r"},
                "is a directory, expected a file"},
        BadCall{"bad_set_value",
                {"run", scenario("line"), "--out", "@out/r", "--set", "controller.rho=-1"},
                "line.yaml: --set controller.rho: must be positive, got -1"},
        BadCall{"set_without_equals",
                {"run", scenario("line"), "--out", "@out/r", "--set", "rho"},
                "--set rho: expected KEY=VALUE"},
        BadCall{"unknown_option",
                {"run", scenario("line"), "--out", "@out/r", "--fast"},
                "wmr run: unknown option --fast (see `wmr run --help`)"},
        BadCall{"unknown_plant",
                {"run", scenario("line"), "--out", "@out/r", "--plant", "gazebo"},
                "--plant"},
        BadCall{"unknown_subcommand", {"simulate", scenario("line")}, "wmr: "},
        BadCall{"output_under_a_file",
                {"run", scenario("line"), "--out", "@in/file.txt/r"},
                "cannot create the output directory"},
        BadCall{"output_not_ours",
                {"run", scenario("line"), "--out", "@in/occupied"},
                "refusing to replace the output folder: it is not empty and has no wmr manifest"},
        BadCall{"malformed_urdf",
                {"run", "@in/bad_model.yaml", "--out", "@out/r"},
                "bad_model.yaml:4:17: robot.model: "},
        BadCall{"malformed_urdf_names_its_line",
                {"run", "@in/bad_model.yaml", "--out", "@out/r"},
                "bad.urdf:1: XML error: Error reading end tag."},
        BadCall{"urdf_without_wheels",
                {"validate", "@in/no_wheels.yaml"},
                "no_wheels.urdf: found 0 of the two drive wheels"},
        BadCall{"compare_unknown_controller",
                {"compare", scenario("line"), "--controllers", "carrot_iol,lqr", "--out", "@out/c"},
                "--controllers: unknown controller \"lqr\""},
        BadCall{
            "compare_bad_gain",
            {"compare", scenario("line"), "--out", "@out/c", "--set", "controller.kanayama.k_y=-1"},
            "--set controller.kanayama.k_y: must be positive for this controller to converge"},
        BadCall{"unknown_controller_type",
                {"run", scenario("line"), "--out", "@out/r", "--set", "controller.type=mpc"},
                "controller.type: expected one of carrot_iol, carrot_classic, pure_pursuit, "
                "point_offset_iol, kanayama; got \"mpc\""},
        BadCall{"bad_camera",
                {"run", scenario("line"), "--out", "@out/r", "--camera", "side"},
                "line.yaml: --set render.camera: expected one of top, chase, follow; got \"side\""},
        BadCall{"bad_fps",
                {"run", scenario("line"), "--out", "@out/r", "--fps", "0"},
                "line.yaml: --set render.fps: must be positive, got 0"},
        BadCall{"sweep_bad_value",
                {"sweep", scenario("line"), "--param", "controller.k_l", "--values", "-0.1,x",
                 "--out", "@out/s"},
                "line.yaml: --values controller.k_l: expected a number, got \"x\""},
        BadCall{"sweep_bad_shard",
                {"sweep", scenario("line"), "--param", "controller.k_l", "--values", "-0.1",
                 "--shard", "3/2", "--out", "@out/s"},
                "--shard 3/2: expected K/N"},
        BadCall{"sweep_unknown_param",
                {"sweep", scenario("line"), "--param", "controller.gain", "--values", "-1", "--out",
                 "@out/s"},
                "--values controller.gain: unknown key"},
        // CLI11's own messages, each replaced by one of ours that points to --help.
        BadCall{"values_split_by_a_space",
                {"sweep", scenario("line"), "--param", "controller.k_l", "--values", "-1", "-5",
                 "--out", "@out/s"},
                "wmr sweep: -5 is not an option: a list of values is one argument, values "
                "starting with '-' included; write --values -1,-5 or --values=-1,-5 (no spaces) "
                "(see `wmr sweep --help`)"},
        BadCall{"param_without_its_values",
                {"sweep", scenario("line"), "--param", "controller.k_l", "--values", "-1",
                 "--param", "controller.k_theta", "--out", "@out/s"},
                "wmr: --param and --values go in pairs: give one --values list after each --param "
                "(2 --param, 1 --values)"},
        BadCall{"no_command",
                {},
                "wmr: give a command: run, sweep, compare, validate or keys "
                "(see `wmr --help`)"},
        BadCall{"option_given_twice",
                {"run", scenario("line"), "--out", "@out/a", "--out", "@out/b"},
                "wmr run: --out is given more than once; give it once (see `wmr run --help`)"},
        BadCall{"option_without_its_value",
                {"run", scenario("line"), "--out"},
                "wmr run: --out needs a value (see `wmr run --help`)"},
        BadCall{
            "jobs_not_a_number",
            {"sweep", scenario("line"), "--param", "controller.k_l", "--values", "-1", "-j", "many",
             "--out", "@out/s"},
            "wmr sweep: --jobs: cannot read \"many\" as a whole number (see `wmr sweep --help`)"},
        BadCall{"missing_scenario",
                {"run"},
                "wmr run: give the scenario file (YAML) (see `wmr run --help`)"},
        BadCall{"missing_param",
                {"sweep", scenario("line"), "--values", "-1", "--out", "@out/s"},
                "wmr sweep: --param is missing (see `wmr sweep --help`)"},
        BadCall{"extra_argument",
                {"validate", scenario("line"), "again"},
                "wmr validate: unexpected argument again (see `wmr validate --help`)"},
        BadCall{"sweep_unknown_metric",
                {"sweep", scenario("line"), "--param", "controller.k_l", "--values", "-1",
                 "--metric", "speed", "--out", "@out/s"},
                "--metric: unknown metric \"speed\"; expected one of transient, rms_e_l,"}),
    [](const ::testing::TestParamInfo<BadCall>& param_info) {
      return std::string(param_info.param.label);
    });

// The validation of a large sweep once ignored Ctrl-C: a 100,000-run grid took 43-91 s to
// exit after SIGINT, then committed a folder of 0 finished runs. Every value is checked for a
// stop now, so it exits with 130 within the 2 s that any command has, leaving nothing.
TEST(CliSweep, CtrlCStopsTheValidationOfALargeSweep) {
  const test::TempDir dir;
  std::string first, second;
  for (int i = 0; i < 400; ++i) first += (i ? "," : "") + std::to_string(-1.0 - i / 1000.0);
  for (int i = 0; i < 250; ++i) second += (i ? "," : "") + std::to_string(-1.0 - i / 1000.0);
  test::WmrProcess sweep(
      {"sweep", scenario("mixed"), "--plant", "kinematic", "--param", "controller.k_l", "--values",
       first, "--param", "controller.k_theta", "--values", second, "--out", (dir / "s").string()},
      dir / "wmr.log");
  // Well into the validation (about a minute of it), past the start-up.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto sent = std::chrono::steady_clock::now();
  sweep.signal(SIGINT, true);
  EXPECT_EQ(sweep.wait(std::chrono::seconds(30)), 130) << test::read_file(dir / "wmr.log");
  EXPECT_LT(std::chrono::steady_clock::now() - sent, std::chrono::seconds(2));
  EXPECT_FALSE(fs::exists(dir / "s"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1)
      << "only the log";
}

// A 256-byte `--out` name (past NAME_MAX) was refused only after the whole run, at the commit
// ("cannot move the output into place: File name too long"). It is refused before any work,
// with exit 2, by run and sweep alike, and nothing is left.
TEST(CliRun, AnOutputNamePastNameMaxIsRefusedBeforeTheRun) {
  const test::TempDir dir;
  const std::string name(256, 'n');
  const std::string expected = ": the output path holds a name of 256 bytes (\"" +
                               std::string(80, 'n') + "...\"); the limit is 255\n";
  const CliResult r = cli({"run", scenario("line"), "--plant", "kinematic", "--no-plots", "-q",
                           "--out", (dir / name).string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(r.err.ends_with(expected)) << r.err;
  const CliResult s =
      cli({"sweep", scenario("line"), "--plant", "kinematic", "--param", "controller.k_l",
           "--values", "-1,-2", "--no-plots", "-q", "--out", (dir / name / "sweep").string()});
  EXPECT_EQ(s.code, 2) << s.err;
  EXPECT_TRUE(s.err.ends_with(expected)) << s.err;
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

}  // namespace
}  // namespace wmr
