#include "experiment/sweep.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/format.hpp"
#include "experiment/run.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

TEST(Sweep, WritesOneRowAndOneFolderPerValue) {
  test::TempDir tmp;
  SweepOptions options;
  options.axes = {{"controller.k_theta", {"-1", "-5", "-10", "-35"}}};
  options.jobs = 2;
  const auto points = prepare_sweep(test::source_dir() / "scenarios/mixed.yaml", {}, options);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(run_sweep(points, options, tmp.path()).failed, 0u);
  const auto lines = test::lines_of(test::read_file(tmp / "sweep.csv"));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].rfind("index,controller.k_theta,kinematic.transient,", 0), 0u);
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string& value = options.axes[0].values[i];
    EXPECT_EQ(test::cells_of(lines[i + 1])[1], value);
    // Zero-padded, so that the folders sort by index: 000_, 001_, ... not -1, -10, -35, -5.
    EXPECT_TRUE(std::filesystem::exists(tmp / ("00" + std::to_string(i) + "_k_theta=" + value) /
                                        "kinematic.csv"));
  }
  // Each row is the same run as a plain `run` with that value: compare one metric.
  const Scenario single =
      load_scenario(test::source_dir() / "scenarios/mixed.yaml", {{"controller.k_theta", "-35"}});
  const ScenarioRun reference = run_scenario(single, {"kinematic"});
  EXPECT_EQ(test::cells_of(lines[4])[3], format_number(reference.plants[0].metrics.rms_e_l));
}

// The header of a sweep of `plants` over two values of k_theta, 2 s each.
std::string sweep_header(const std::vector<std::string>& plants) {
  test::TempDir tmp;
  SweepOptions options;
  options.axes = {{"controller.k_theta", {"-5", "-10"}}};
  options.jobs = 1;
  options.plants = plants;
  const auto points =
      prepare_sweep(test::source_dir() / "scenarios/line.yaml", {{"duration", "2"}}, options);
  run_sweep(points, options, tmp.path());
  return test::lines_of(test::read_file(tmp / "sweep.csv")).at(0);
}

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// Two plants keep the gap columns they always had: gap.<metric>.
TEST(Sweep, TwoPlantsKeepTheGapColumns) {
  WMR_NEEDS_BULLET();
  const std::string header = sweep_header({"kinematic", "bullet"});
  EXPECT_TRUE(ends_with(header,
                        ",bullet.guarded_fraction,gap.rms_position_gap,gap.max_position_gap,"
                        "gap.rms_heading_gap,gap.max_heading_gap,gap.rms_position_gap_settled,"
                        "gap.max_position_gap_settled,status"))
      << header;
}

// Three plants: gap.<a>_<b>.<metric> for every pair, in the plants' order.
TEST(Sweep, ThreePlantsNameTheGapColumnsByPair) {
  WMR_NEEDS_BULLET();
  WMR_NEEDS_MUJOCO();
  const std::string header = sweep_header({"kinematic", "bullet", "mujoco"});
  const auto a = header.find(",gap.kinematic_bullet.rms_position_gap,");
  const auto b = header.find(",gap.kinematic_mujoco.rms_position_gap,");
  const auto c = header.find(",gap.bullet_mujoco.rms_position_gap,");
  ASSERT_NE(a, std::string::npos) << header;
  EXPECT_TRUE(a < b && b < c && c != std::string::npos) << header;
  EXPECT_TRUE(ends_with(header, ",gap.bullet_mujoco.max_position_gap_settled,status")) << header;
  EXPECT_EQ(header.find(",gap.rms_position_gap"), std::string::npos) << header;
}

TEST(Sweep, ShardTakesEveryNthValue) {
  SweepOptions options;
  options.axes = {{"controller.k_l", {"-0.1", "-0.2", "-0.5", "-1.0", "-2"}}};
  parse_shard("1/2", options);
  const auto points = prepare_sweep(test::source_dir() / "scenarios/line.yaml", {}, options);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].index, 1u);
  EXPECT_EQ(points[1].index, 3u);
  EXPECT_DOUBLE_EQ(points[1].scenario.controller.get<CarrotIolParams>().k_l, -1.0);
}

TEST(Sweep, RejectsBadShardsAndValuesBeforeRunning) {
  SweepOptions options;
  EXPECT_THROW(parse_shard("2/2", options), InputError);
  EXPECT_THROW(parse_shard("a/2", options), InputError);
  EXPECT_THROW(parse_shard("1", options), InputError);
  options.axes = {{"controller.k_l", {"-0.1", "oops"}}};
  EXPECT_THROW(prepare_sweep(test::source_dir() / "scenarios/line.yaml", {}, options), InputError);
  options.axes[0].values = {"-0.1", "-0.1"};
  EXPECT_THROW(prepare_sweep(test::source_dir() / "scenarios/line.yaml", {}, options), InputError);
}

// Two keys: every combination, the first key varying slowest, each run with both values set,
// and the shard taken on the global index.
TEST(Sweep, AGridRunsTheCartesianProduct) {
  SweepOptions options;
  options.axes = {{"controller.k_theta", {"-1", "-5"}},
                  {"controller.k_l", {"-0.1", "-0.2", "-0.5"}}};
  const auto points = prepare_sweep(test::source_dir() / "scenarios/line.yaml", {}, options);
  ASSERT_EQ(points.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    const std::string& k_theta = options.axes[0].values[i / 3];
    const std::string& k_l = options.axes[1].values[i % 3];
    EXPECT_EQ(points[i].index, i);
    EXPECT_EQ(points[i].values, (std::vector<std::string>{k_theta, k_l}));
    EXPECT_EQ(points[i].folder, "00" + std::to_string(i) + "_k_theta=" + k_theta + "_k_l=" + k_l);
    const auto& gains = points[i].scenario.controller.get<CarrotIolParams>();
    EXPECT_DOUBLE_EQ(gains.k_theta, std::stod(k_theta));
    EXPECT_DOUBLE_EQ(gains.k_l, std::stod(k_l));
  }
  EXPECT_EQ(points[4].label(options), "k_theta = -5, k_l = -0.2");
  parse_shard("1/4", options);
  const auto shard = prepare_sweep(test::source_dir() / "scenarios/line.yaml", {}, options);
  ASSERT_EQ(shard.size(), 2u);
  EXPECT_EQ(shard[0].index, 1u);
  EXPECT_EQ(shard[1].index, 5u);
  EXPECT_EQ(shard[1].values, (std::vector<std::string>{"-5", "-0.5"}));
}

TEST(Sweep, IndexWidthGrowsWithTheRunCount) {
  SweepOptions options;
  std::vector<std::string> values;
  for (int i = 0; i < 1001; ++i) values.push_back(std::to_string(-1 - i));
  options.axes = {{"controller.k_theta", values}};
  options.shard_count = 1000;  // validates all 1001, keeps runs 0 and 1000
  const auto points =
      prepare_sweep(test::source_dir() / "scenarios/line.yaml", {{"duration", "1"}}, options);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].folder, "0000_k_theta=-1");
  EXPECT_EQ(points[1].folder, "1000_k_theta=-1001");
}

TEST(Sweep, RefusesAProductPastTheLimitAndRepeatedKeysBeforeLoading) {
  SweepOptions options;
  std::vector<std::string> values;
  for (int i = 0; i < 1000; ++i) values.push_back(std::to_string(i));
  // 1000^2 = 10^6 runs: refused from the counts alone, before any scenario is loaded.
  options.axes = {{"controller.k_theta", values}, {"controller.k_l", values}};
  EXPECT_THROW(prepare_sweep(test::source_dir() / "scenarios/line.yaml", {}, options), InputError);
  options.axes = {{"controller.k_l", {"-1"}}, {"controller.k_l", {"-2"}}};
  EXPECT_THROW(prepare_sweep(test::source_dir() / "scenarios/line.yaml", {}, options), InputError);
}

TEST(Sweep, MetricNamesAFieldAndOptionallyAPlant) {
  SweepOptions options;
  options.plants = {"kinematic", "bullet"};
  const SweepMetric fallback = parse_sweep_metric(options);
  EXPECT_EQ(fallback.name, "rms_cross_track_settled");
  EXPECT_EQ(fallback.unit, "m");
  EXPECT_EQ(fallback.plant, 1u);  // the last plant: the physics one
  options.metric = "kinematic.peak_wheel_speed";
  const SweepMetric named = parse_sweep_metric(options);
  EXPECT_EQ(named.name, "peak_wheel_speed");
  EXPECT_EQ(named.unit, "rad/s");
  EXPECT_EQ(named.plant, 0u);
  options.metric = "rms_everything";
  EXPECT_THROW(parse_sweep_metric(options), InputError);
  options.metric = "mujoco.rms_e_l";
  EXPECT_THROW(parse_sweep_metric(options), InputError);
}

// Smallest first; failed, interrupted and absent values last in index order; the best marked.
TEST(Sweep, TheTableIsSortedByTheMetricWithTheBestMarked) {
  const double nan = std::nan("");
  const std::vector<SweepRow> rows{
      {0, {"a"}, "000_k=a", {0.003}, "ok"},      {1, {"b"}, "001_k=b", {0.001}, "ok"},
      {2, {"c"}, "002_k=c", {0.0005}, "failed"}, {3, {"d"}, "003_k=d", {nan}, "ok"},
      {4, {"e"}, "004_k=e", {0.002}, "ok"},      {5, {"f"}, "005_k=f", {nan}, "interrupted"}};
  EXPECT_EQ(sweep_ranking(rows, 0), (std::vector<std::size_t>{1, 4, 0, 2, 3, 5}));
  SweepOptions options;
  options.axes = {{"robot.k", {"a", "b", "c", "d", "e", "f"}}};
  const std::string md = sweep_table(rows, options, true);
  EXPECT_NE(md.find("| 1 | 001_k=b | b | 1 | ok (best) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2 | 004_k=e | e | 2 | ok |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 4 | 002_k=c | c | 0.5 | failed |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 5 | 003_k=d | d | - | ok |"), std::string::npos) << md;
  EXPECT_EQ(md.find("(best)"), md.rfind("(best)"));
  const std::string text = sweep_table(rows, options, false);
  EXPECT_NE(text.find("sorted by rms_cross_track_settled on kinematic [mm]"), std::string::npos);
  const auto lines = test::lines_of(text);
  ASSERT_EQ(lines.size(), 8u) << text;
  EXPECT_EQ(lines[2].find("1"), 2u);
  EXPECT_NE(lines[2].find("001"), std::string::npos);
  EXPECT_NE(lines[2].find("<- best"), std::string::npos);
}

// A real sweep: sweep.md's best run is the one whose column in sweep.csv is the smallest.
TEST(Sweep, TheBestRunIsTheSmallestOfItsCsvColumn) {
  test::TempDir tmp;
  SweepOptions options;
  options.axes = {{"controller.k_theta", {"-1", "-3", "-10"}}};
  options.metric = "rms_e_theta";
  options.jobs = 2;
  const auto points =
      prepare_sweep(test::source_dir() / "scenarios/mixed.yaml", {{"duration", "8"}}, options);
  const SweepOutcome outcome = run_sweep(points, options, tmp.path());
  const auto lines = test::lines_of(test::read_file(tmp / "sweep.csv"));
  const auto header = test::cells_of(lines[0]);
  const auto column = static_cast<std::size_t>(
      std::find(header.begin(), header.end(), "kinematic.rms_e_theta") - header.begin());
  ASSERT_LT(column, header.size());
  std::size_t best = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (std::stod(test::cells_of(lines[i])[column]) <
        std::stod(test::cells_of(lines[best + 1])[column])) {
      best = i - 1;
    }
  }
  EXPECT_EQ(sweep_ranking(outcome.rows, 0).front(), best);
  const std::string md = test::read_file(tmp / "sweep.md");
  EXPECT_NE(md.find("| 1 | " + points[best].folder + " |"), std::string::npos) << md;
}

// An executor may run a task again that it thought lost while the first attempt still runs,
// or after it died. The second attempt of a run writes under a name of its own, and where the
// run's folder is already whole it leaves that folder and its bytes as they are; an attempt
// never removes another's folder; the finish removes what a dead attempt left.
TEST(Sweep, ARunWrittenTwiceKeepsOneWholeFolderAndNoAttemptRemovesAnothers) {
  test::TempDir tmp;
  SweepOptions options;
  options.axes = {{"controller.k_theta", {"-5"}}};
  const auto points =
      prepare_sweep(test::source_dir() / "scenarios/line.yaml", {{"duration", "1"}}, options);
  const SweepPoint& point = points.at(0);
  const ScenarioRun run = run_scenario(point.scenario, {"kinematic"});
  // A dead first attempt's folder, with a file of its own.
  const std::filesystem::path dead = tmp / (point.folder + ".partial");
  std::filesystem::create_directory(dead);
  test::write_text(dead / "kinematic.csv", "cut short");
  // Another point's partial folder, and one that is no point's: the finish leaves both.
  const std::filesystem::path neighbour = tmp / "001_k_theta=-50.partial";
  const std::filesystem::path other = tmp / "notes.partial";
  std::filesystem::create_directory(neighbour);
  std::filesystem::create_directory(other);
  write_sweep_run(tmp.path(), point, run, {});
  const std::filesystem::path csv = tmp / point.folder / "kinematic.csv";
  struct stat first {};
  ASSERT_EQ(::stat(csv.c_str(), &first), 0);
  EXPECT_EQ(test::read_file(dead / "kinematic.csv"), "cut short");  // not this attempt's
  write_sweep_run(tmp.path(), point, run, {});                      // the retry
  // The same file, not a copy put in its place.
  struct stat after {};
  ASSERT_EQ(::stat(csv.c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, first.st_ino);
  remove_lost_attempts(tmp.path(), points);
  EXPECT_TRUE(std::filesystem::exists(neighbour));
  EXPECT_TRUE(std::filesystem::exists(other));
  std::filesystem::remove(neighbour);
  std::filesystem::remove(other);
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(tmp.path())) {
    names.push_back(entry.path().filename().string());
  }
  EXPECT_EQ(names, std::vector<std::string>{point.folder});
}

}  // namespace
}  // namespace wmr
