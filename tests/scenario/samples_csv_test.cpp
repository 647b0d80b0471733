#include "scenario/samples_csv.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace wmr {
namespace {

std::string samples_error(const std::string& text, const PathTiming& timing = {}) {
  try {
    parse_samples_csv(text, "p.csv", timing);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SamplesCsv, ReadsRowsWithWhitespaceAndCrlf) {
  const SamplesParams p = parse_samples_csv("t, x, y\r\n0, 1, 2\r\n0.5,1.5,+2.5\r\n\r\n", "p.csv");
  ASSERT_EQ(p.t.size(), 2u);
  EXPECT_DOUBLE_EQ(p.t[1], 0.5);
  EXPECT_DOUBLE_EQ(p.x[1], 1.5);
  EXPECT_DOUBLE_EQ(p.y[1], 2.5);
}

TEST(SamplesCsv, RejectsBadFilesWithLineAndColumn) {
  const std::string expected_header =
      "expected a header naming the columns x and y (or x_m, y_m), and t unless "
      "trajectory.speed is given, e.g. \"t,x,y\"";
  EXPECT_EQ(samples_error(""), "p.csv: empty file, " + expected_header);
  EXPECT_EQ(samples_error("# only a comment\n"), "p.csv: no header: " + expected_header);
  EXPECT_EQ(samples_error("a,b,c\n0,0,0\n"), "p.csv:1: " + expected_header);
  EXPECT_EQ(samples_error("0,0,0\n1,1,1\n"), "p.csv:1: " + expected_header);
  EXPECT_EQ(samples_error("t,x,x_m,y\n"), "p.csv:1: x_m: names the column of \"x\" again");
  EXPECT_EQ(samples_error("t,x,y\n0,0,0\n"), "p.csv: needs at least two samples, got 1");
  EXPECT_EQ(samples_error("t,x,y\n0,0,0\n1,abc,0\n"), "p.csv:3: x: expected a number, got \"abc\"");
  EXPECT_EQ(samples_error("t,x,y\n0,0,0\n1,nan,0\n"),
            "p.csv:3: x: expected a finite number, got \"nan\"");
  EXPECT_EQ(samples_error("t,x,y\n0,0,0\n1,0,inf\n"),
            "p.csv:3: y: expected a finite number, got \"inf\"");
  EXPECT_EQ(samples_error("t,x,y\n0,0,0\n0,1,0\n"), "p.csv:3: t: times must strictly increase");
  EXPECT_EQ(samples_error("t,x,y\n1,0,0\n0.5,1,0\n"), "p.csv:3: t: times must strictly increase");
  EXPECT_EQ(samples_error("t,x,y\n0,0\n"),
            "p.csv:2: expected 3 columns, as the header names, got 2");
  EXPECT_EQ(samples_error("t,x,y\n0,0,0,0\n"),
            "p.csv:2: expected 3 columns, as the header names, got more");
  EXPECT_EQ(samples_error("t,x,y\n0,1e999,0\n"), "p.csv:2: x: number out of range: \"1e999\"");
  EXPECT_EQ(samples_error(std::string("t,x,y\n0,0\0,0\n", 13)),
            "p.csv:2: binary data in a text file");
}

// The racetrack-database style: the header in a comment, in metres, with columns wmr does not
// use; timed by arc length at trajectory.speed: t_i = s_i / v.
TEST(SamplesCsv, ReadsPointsWithACommentHeaderAtAConstantSpeed) {
  const SamplesParams p = parse_samples_csv(
      "# a track\n# x_m,y_m,w_tr_right_m,w_tr_left_m\n0,0,1.5,1.5\n# a note\n3,4,1.5,1.5\n"
      "3,5,1.5,1.5\n",
      "p.csv", {.speed = 2.0});
  ASSERT_EQ(p.t.size(), 3u);
  EXPECT_DOUBLE_EQ(p.t[0], 0.0);
  EXPECT_DOUBLE_EQ(p.t[1], 2.5);  // 5 m at 2 m/s
  EXPECT_DOUBLE_EQ(p.t[2], 3.0);
  EXPECT_DOUBLE_EQ(p.x[1], 3.0);
  EXPECT_DOUBLE_EQ(p.y[2], 5.0);
}

TEST(SamplesCsv, ReadsNamedColumnsInAnyOrder) {
  const SamplesParams p =
      parse_samples_csv("y_m, heading, time, x\n2,0.1,0,1\n4,0.2,0.5,3\n", "p.csv");
  ASSERT_EQ(p.t.size(), 2u);
  EXPECT_DOUBLE_EQ(p.t[1], 0.5);
  EXPECT_DOUBLE_EQ(p.x[1], 3.0);
  EXPECT_DOUBLE_EQ(p.y[1], 4.0);
}

// A closed path of points returns to its first: the unit square's three sides and the
// closing one, 4 m at 1 m/s.
TEST(SamplesCsv, AClosedPathOfPointsReturnsToItsStart) {
  const SamplesParams p =
      parse_samples_csv("x,y\n0,0\n1,0\n1,1\n0,1\n", "p.csv", {.speed = 1.0, .closed = true});
  ASSERT_EQ(p.x.size(), 5u);
  EXPECT_EQ(p.x.back(), 0.0);
  EXPECT_EQ(p.y.back(), 0.0);
  EXPECT_DOUBLE_EQ(p.t.back(), 4.0);
}

TEST(SamplesCsv, RefusesTimingThatDoesNotFitTheFile) {
  EXPECT_EQ(samples_error("x,y\n0,0\n1,0\n"),
            "p.csv:1: no t column: give trajectory.speed to drive the points at a constant speed");
  EXPECT_EQ(samples_error("t,x,y\n0,0,0\n1,1,0\n", {.speed = 1.0}),
            "p.csv:1: has a t column, so trajectory.speed (for files of points without times) "
            "does not apply");
  EXPECT_EQ(samples_error("t,x,y\n0,0,0\n1,1,0\n", {.closed = true}),
            "p.csv: trajectory.closed needs a file without a t column (times close no loop)");
  EXPECT_EQ(samples_error("x,y\n0,0\n1,0\n1,0\n", {.speed = 1.0}),
            "p.csv:4: repeats the point before it (a path of points needs distinct neighbours "
            "to be timed by its length)");
}

TEST(SamplesCsv, RefusesMoreRowsThanTheLimit) {
  std::string text = "t,x,y\n";
  for (std::size_t i = 0; i <= kMaxSampleRows; ++i) text += std::to_string(i) + ",0,0\n";
  EXPECT_EQ(samples_error(text), "p.csv:1000002: too many rows (the limit is 1000000)");
}

}  // namespace
}  // namespace wmr
