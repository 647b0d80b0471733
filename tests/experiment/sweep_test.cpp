#include "experiment/sweep.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/format.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

TEST(Sweep, WritesOneRowAndOneFolderPerValue) {
  test::TempDir tmp;
  SweepOptions options;
  options.param = "controller.k_theta";
  options.values = {"-1", "-5", "-10", "-35"};
  options.jobs = 2;
  const auto points = prepare_sweep(test::source_dir() / "scenarios/mixed.yaml", {}, options);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(run_sweep(points, options, tmp.path()).failed, 0u);
  const auto lines = test::lines_of(test::read_file(tmp / "sweep.csv"));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].rfind("index,controller.k_theta,kinematic.transient,", 0), 0u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(test::cells_of(lines[i + 1])[1], options.values[i]);
    EXPECT_TRUE(std::filesystem::exists(tmp / ("k_theta=" + options.values[i]) / "kinematic.csv"));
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
  options.param = "controller.k_theta";
  options.values = {"-5", "-10"};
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
  options.param = "controller.k_l";
  options.values = {"-0.1", "-0.2", "-0.5", "-1.0", "-2"};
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
  options.param = "controller.k_l";
  options.values = {"-0.1", "oops"};
  EXPECT_THROW(prepare_sweep(test::source_dir() / "scenarios/line.yaml", {}, options), InputError);
  options.values = {"-0.1", "-0.1"};
  EXPECT_THROW(prepare_sweep(test::source_dir() / "scenarios/line.yaml", {}, options), InputError);
}

}  // namespace
}  // namespace wmr
