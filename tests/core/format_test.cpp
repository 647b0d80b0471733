#include "core/format.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

namespace wmr {
namespace {

TEST(FormatNumber, IsShortest) {
  EXPECT_EQ(format_number(0.05), "0.05");
  EXPECT_EQ(format_number(40.0), "40");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(1e-300), "1e-300");
}

TEST(FormatNumber, RoundTripsExactly) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int i = 0; i < 10000; ++i) {
    const double value = std::ldexp(mantissa(rng), exponent(rng));
    EXPECT_EQ(std::strtod(format_number(value).c_str(), nullptr), value);
  }
}

TEST(FormatNumber, WritesNonFiniteValuesPlainly) {
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
}

TEST(FormatDecimal, WritesHugeValuesInScientificNotation) {
  // Fixed notation of 1e100 needs 101 digits: the formatter once copied its whole stack buffer
  // (pointer values included) into the text when to_chars ran out of room.
  EXPECT_EQ(format_fixed(1e100, 2), "1.00e+100");
  EXPECT_EQ(format_fixed(-1.7976931348623157e308, 0), "-1.80e+308");
  EXPECT_EQ(format_decimal(1e15, 3), "1.00e+15");
  EXPECT_EQ(format_decimal(999999999999999.0, 0), "999999999999999");
  EXPECT_EQ(format_decimal(123.456, 2), "123.46");
  EXPECT_EQ(format_decimal(-0.0, 1), "0.0");
}

TEST(FormatDecimal, NamesNonFiniteValuesAndTablesShowADash) {
  EXPECT_EQ(format_decimal(std::numeric_limits<double>::quiet_NaN(), 2), "nan");
  EXPECT_EQ(format_decimal(std::numeric_limits<double>::infinity(), 2), "inf");
  EXPECT_EQ(format_decimal(-std::numeric_limits<double>::infinity(), 2), "-inf");
  EXPECT_EQ(format_fixed(std::numeric_limits<double>::infinity(), 2), "-");
}

// The tables' and messages' significant digits, as %g in the C locale would write them.
TEST(FormatSignificant, WritesAsPercentGWouldInTheCLocale) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-1074, 1023);
  for (int i = 0; i < 20000; ++i) {
    const double value = std::ldexp(mantissa(rng), exponent(rng));
    const int digits = 1 + i % kMaxDecimals;
    std::array<char, 64> expected{};
    // -0 (an underflow of the draw) prints as 0, as everywhere in wmr's text.
    std::snprintf(expected.data(), expected.size(), "%.*g", digits, value + 0.0);
    ASSERT_EQ(format_significant(value, digits), expected.data()) << value;
  }
  EXPECT_EQ(format_significant(std::numeric_limits<double>::infinity(), 3), "inf");
  EXPECT_EQ(format_significant(-0.0, 3), "0");
}

// A value past a limit never reads as within it: "moves at 0.25 m/s (limit 0.2500001 m/s)" and
// "tilted 0 deg (limit 0 deg)" once said so.
TEST(FormatPast, ShowsAsManyDigitsAsItTakesToReadPastTheLimit) {
  EXPECT_EQ(format_past(66.666, 60.0, 2), "66.67");
  EXPECT_EQ(format_past(0.25000012, 0.2500001, 2), "0.25000012");
  EXPECT_EQ(format_past(1.2e-7, 5.7e-8, 0), "1.2e-07");
  EXPECT_EQ(format_past(-0.051, -0.05, 3), "-0.051");
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> mantissa(0.1, 1.0);
  std::uniform_int_distribution<int> exponent(-1070, 1020);
  for (int i = 0; i < 20000; ++i) {
    const double limit = std::ldexp(mantissa(rng), exponent(rng));
    const double value = std::nextafter(limit, i % 2 ? 2 * limit : 0.0);
    const double read = std::strtod(format_past(value, limit, i % 4).c_str(), nullptr);
    ASSERT_TRUE(i % 2 ? read > limit : read < limit) << value << " against " << limit;
  }
}

TEST(FormatDecimal, ReadsBackAsTheValueForEveryMagnitudeAndDigitCount) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-1074, 1023);
  std::uniform_int_distribution<int> digits(-5, 40);
  for (int i = 0; i < 20000; ++i) {
    const double value = std::ldexp(mantissa(rng), exponent(rng));
    const int asked = digits(rng);
    const std::string text = format_decimal(value, asked);
    ASSERT_FALSE(text.empty());
    ASSERT_EQ(text.find_first_not_of("0123456789.e+-"), std::string::npos) << text;
    char* end = nullptr;
    const double read = std::strtod(text.c_str(), &end);
    ASSERT_EQ(*end, '\0') << text;
    // Rounded to the decimals shown (at most kMaxDecimals), or to three significant digits.
    const int shown = std::clamp(asked, 0, kMaxDecimals);
    const double tolerance =
        std::abs(value) >= 1e15 ? 0.005 * std::abs(value) : 0.5 * std::pow(10.0, -shown);
    // Plus the rounding of the text back to a double.
    ASSERT_LE(std::abs(read - value), tolerance + 4e-16 * std::abs(value) + 1e-300) << text;
  }
}

}  // namespace
}  // namespace wmr
