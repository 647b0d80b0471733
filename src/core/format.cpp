#include "core/format.hpp"

#include <charconv>
#include <cmath>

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

std::string format_fixed(double value, int digits) {
  if (!std::isfinite(value)) return "-";
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value + 0.0, std::chars_format::fixed, digits);
  return std::string(buffer, result.ptr);
}

}  // namespace wmr
