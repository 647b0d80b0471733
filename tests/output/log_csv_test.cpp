#include "output/log_csv.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <string>
#include <vector>

#include "core/format.hpp"
#include "core/stop.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

TEST(LogCsv, StartsWithTheContractColumnsThenExtras) {
  RunLog log;
  log.extra_names = {"z", "roll"};
  LogRow row;
  row.t = 0.05;
  row.pose = {1.0, 2.0, 0.5};
  row.command.wheels = {3.0, 4.0};
  row.command.limit_scale = 0.5;
  row.command.guard_cos = true;
  log.rows.push_back(row);
  log.extras = {0.1, -0.2};
  const auto lines = test::lines_of(log_to_csv(log, {0.25}));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].rfind("t,x,y,theta,x_ref,y_ref,e_l,e_theta,omega_r,omega_l,", 0), 0u);
  EXPECT_EQ(lines[0].substr(lines[0].size() - 7), ",z,roll");
  const auto cells = test::cells_of(lines[1]);
  ASSERT_EQ(cells.size(), common_log_columns().size() + 2);
  EXPECT_EQ(cells[0], "0.05");
  EXPECT_EQ(cells[1], "1");
  EXPECT_EQ(cells[8], "3");
  EXPECT_EQ(cells[15], "0.25");  // cross_track
  EXPECT_EQ(cells[16], "0.5");   // limit_scale
  EXPECT_EQ(cells[17], "1");     // limited
  EXPECT_EQ(cells[18], "1");     // guard_cos
  EXPECT_EQ(cells[19], "0");     // guard_distance
  EXPECT_EQ(cells[20], "0.1");
  EXPECT_EQ(cells[21], "-0.2");
}

// A long log comes in blocks of whole rows: each but the last reaches kCsvBlockBytes and passes
// it by less than its last row, and row i's line holds t = i / 8 (exact in binary) whichever
// block it falls in.
TEST(LogCsv, BlocksHoldWholeRowsOfAboutTheBlockSize) {
  RunLog log;
  log.extra_names = {"z"};
  for (int i = 0; i < 5000; ++i) {
    LogRow row;
    row.t = i / 8.0;
    row.pose = {0.1 * i, -0.3 * i, 1.0 / (i + 1)};
    log.rows.push_back(row);
    log.extras.push_back(1.0 / 3.0);
  }
  const std::vector<double> cross_track(log.rows.size(), 0.125);
  std::vector<std::string> blocks;
  log_csv_blocks(log, cross_track, [&](std::string_view b) { blocks.emplace_back(b); });
  ASSERT_GE(blocks.size(), 3u);
  std::string text;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    ASSERT_EQ(blocks[k].back(), '\n') << k;
    if (k + 1 < blocks.size()) {
      EXPECT_GE(blocks[k].size(), kCsvBlockBytes) << k;
      const std::size_t last_row =
          blocks[k].size() - 1 - blocks[k].rfind('\n', blocks[k].size() - 2);
      EXPECT_LT(blocks[k].size() - last_row, kCsvBlockBytes) << k;
    }
    text += blocks[k];
  }
  const auto lines = test::lines_of(text);
  ASSERT_EQ(lines.size(), 5001u);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    ASSERT_EQ(test::cells_of(lines[i]).front(), format_number(static_cast<double>(i - 1) / 8.0))
        << i;
  }
  EXPECT_EQ(text, log_to_csv(log, cross_track));
}

// A stop asked for before the rows are formatted hands over nothing.
TEST(LogCsv, AStopBeforeTheRowsHandsOverNothing) {
  RunLog log;
  log.rows.resize(10);
  StopSource source;
  source.request(SIGINT);
  std::size_t handed = 0;
  EXPECT_THROW(log_csv_blocks(
                   log, std::vector<double>(10, 0.0),
                   [&](std::string_view b) { handed += b.size(); }, source.token()),
               Interrupted);
  EXPECT_EQ(handed, 0u);
}

}  // namespace
}  // namespace wmr
