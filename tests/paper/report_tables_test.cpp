// The report's table of the heading's swing after the corners, on runs made up here.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "paper/report/report.hpp"
#include "test_support.hpp"

namespace wmr::reproduce {
namespace {

// A run of `plant` at dt = 0.05 s whose e_theta is `amplitude` sin(2 pi f t) after t = 5 s and
// 0 before, with the torque_saturation channel at 1 in every other row after 5 s when asked.
PlantRun swinging(const std::string& plant, double amplitude, double frequency, bool channel) {
  PlantRun p;
  p.log.plant = plant;
  if (channel) p.log.extra_names = {"torque_saturation"};
  for (int k = 0; k * 0.05 <= 12.0; ++k) {
    LogRow row;
    row.t = k * 0.05;
    const bool after = row.t > 5.0;
    // A phase of 0.3 rad keeps the samples off the crossings of the mean.
    row.command.errors.e_theta =
        after ? amplitude * std::sin(2 * std::numbers::pi * frequency * row.t + 0.3) : 0.0;
    p.log.rows.push_back(row);
    if (channel) p.log.extras.push_back(after && k % 2 == 0 ? 1.0 : 0.0);
  }
  return p;
}

// The cells of the table's row for `plant` at the corner `corner`.
std::vector<std::string> row_of(const std::string& table, const std::string& plant,
                                const std::string& corner) {
  for (const std::string& line : test::lines_of(table)) {
    if (line.rfind("| " + plant + " | " + corner + " |", 0) != 0) continue;
    std::vector<std::string> cells;
    std::size_t at = 1;
    while (at < line.size()) {
      const std::size_t next = line.find('|', at);
      if (next == std::string::npos) break;
      cells.push_back(line.substr(at + 1, next - at - 2));
      at = next + 1;
    }
    return cells;
  }
  return {};
}

// A 2.5 Hz swing of 0.1 rad after the corner at 5 s: its RMS is 0.1 / sqrt 2 and its frequency
// 2.5 Hz, a motor at its limit in half the rows; a plant without the swing gets no frequency,
// and one without the channel no share.
TEST(ReportTables, TheCornerSwingIsReadAsItsRmsFrequencyAndSaturation) {
  Variant v;
  v.label = "k_theta = -35";
  v.run.plants.push_back(swinging("kinematic", 0.0, 0.0, false));
  v.run.plants.push_back(swinging("bullet", 0.1, 2.5, true));
  const std::string table = corner_swing_table(v, {5.0});
  const auto bullet = row_of(table, "bullet", "5");
  ASSERT_EQ(bullet.size(), 5u) << table;
  EXPECT_NEAR(std::stod(bullet[2]), 0.1 / std::sqrt(2.0), 2e-3);
  EXPECT_NEAR(std::stod(bullet[3]), 2.5, 0.13);  // one crossing in a 4 s window is 0.125 Hz
  EXPECT_EQ(bullet[4], "50 %");
  const auto still = row_of(table, "kinematic", "5");
  ASSERT_EQ(still.size(), 5u) << table;
  EXPECT_EQ(still[2], "0.0000");
  EXPECT_EQ(still[3], "-");
  EXPECT_EQ(still[4], "-");
}

}  // namespace
}  // namespace wmr::reproduce
