#include "output/log_csv.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace wmr
