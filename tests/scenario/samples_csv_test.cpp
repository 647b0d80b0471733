#include "scenario/samples_csv.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace wmr {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_samples_csv(text, "p.csv");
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
  EXPECT_EQ(error_of(""), "p.csv: empty file, expected the header \"t,x,y\"");
  EXPECT_EQ(error_of("time,x,y\n0,0,0\n"), "p.csv:1: expected the header \"t,x,y\"");
  EXPECT_EQ(error_of("t,x,y\n0,0,0\n"), "p.csv: needs at least two samples, got 1");
  EXPECT_EQ(error_of("t,x,y\n0,0,0\n1,abc,0\n"), "p.csv:3: x: expected a number, got \"abc\"");
  EXPECT_EQ(error_of("t,x,y\n0,0,0\n1,nan,0\n"),
            "p.csv:3: x: expected a finite number, got \"nan\"");
  EXPECT_EQ(error_of("t,x,y\n0,0,0\n1,0,inf\n"),
            "p.csv:3: y: expected a finite number, got \"inf\"");
  EXPECT_EQ(error_of("t,x,y\n0,0,0\n0,1,0\n"), "p.csv:3: t: times must strictly increase");
  EXPECT_EQ(error_of("t,x,y\n1,0,0\n0.5,1,0\n"), "p.csv:3: t: times must strictly increase");
  EXPECT_EQ(error_of("t,x,y\n0,0\n"), "p.csv:2: expected 3 columns (t,x,y), got 2");
  EXPECT_EQ(error_of("t,x,y\n0,0,0,0\n"), "p.csv:2: expected 3 columns (t,x,y), got more");
  EXPECT_EQ(error_of("t,x,y\n0,1e999,0\n"), "p.csv:2: x: number out of range: \"1e999\"");
  EXPECT_EQ(error_of(std::string("t,x,y\n0,0\0,0\n", 13)), "p.csv:2: binary data in a text file");
}

TEST(SamplesCsv, RefusesMoreRowsThanTheLimit) {
  std::string text = "t,x,y\n";
  for (std::size_t i = 0; i <= kMaxSampleRows; ++i) text += std::to_string(i) + ",0,0\n";
  EXPECT_EQ(error_of(text), "p.csv:1000002: too many rows (the limit is 1000000)");
}

}  // namespace
}  // namespace wmr
