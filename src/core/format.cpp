#include "core/format.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace wmr {

void append_number(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  // Shortest round-trip form; 32 chars hold any double.
  value += 0.0;  // -0 prints as 0
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

std::string format_number(double value) {
  std::string out;
  append_number(out, value);
  return out;
}

std::string describe_count(double count) {
  if (!std::isfinite(count)) return "more than can be counted";
  if (std::abs(count) < 1e15) return std::to_string(static_cast<long long>(count));
  return "about " + format_significant(count, 3);
}

std::string format_decimal(double value, int digits) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  value += 0.0;  // -0 prints as 0
  digits = std::clamp(digits, 0, kMaxDecimals);
  // Fixed notation past 1e15 would print digits that a double does not hold (and 1e308 needs
  // 309 of them): such a value reads better, and fits, in scientific notation.
  constexpr double kLargestFixed = 1e15;
  const bool scientific = std::abs(value) >= kLargestFixed;
  // The longest text: a sign, 15 integer digits or "d.dd", a point, the decimals, "e+308".
  std::array<char, 48> buffer{};
  const auto [end, error] = scientific ? std::to_chars(buffer.data(), buffer.data() + buffer.size(),
                                                       value, std::chars_format::scientific, 2)
                                       : std::to_chars(buffer.data(), buffer.data() + buffer.size(),
                                                       value, std::chars_format::fixed, digits);
  // The bounds above make a failure impossible; if one came, the shortest form still fits.
  if (error != std::errc()) return format_number(value);
  return {buffer.data(), end};
}

std::string format_significant(double value, int digits) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // to_chars, unlike printf, ignores the C locale (a Python user's locale.setlocale). 17
  // significant digits, a sign, a point and "e-308" fit with room to spare.
  std::array<char, 40> buffer{};
  const auto [end, error] =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), value + 0.0,
                    std::chars_format::general, std::clamp(digits, 1, kMaxDecimals));
  if (error != std::errc()) return format_number(value);
  return {buffer.data(), end};
}

std::string format_past(double value, double limit, int digits) {
  const auto reads_past = [&](const std::string& text) {
    const double read = std::strtod(text.c_str(), nullptr);
    return value > limit ? read > limit : read < limit;
  };
  std::string text = format_decimal(value, digits);
  if (!std::isfinite(value) || !std::isfinite(limit) || value == limit || reads_past(text)) {
    return text;
  }
  for (int significant = 3; significant < kMaxDecimals; ++significant) {
    text = format_significant(value, significant);
    if (reads_past(text)) return text;
  }
  return format_number(value);  // the shortest text that reads back as the value itself
}

std::string format_fixed(double value, int digits) {
  return std::isfinite(value) ? format_decimal(value, digits) : "-";
}

}  // namespace wmr
