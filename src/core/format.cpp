#include "core/format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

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
  char text[32];
  std::snprintf(text, sizeof text, "about %.3g", count);
  return text;
}

std::string format_fixed(double value, int digits) {
  if (!std::isfinite(value)) return "-";
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value + 0.0, std::chars_format::fixed, digits);
  return std::string(buffer, result.ptr);
}

}  // namespace wmr
