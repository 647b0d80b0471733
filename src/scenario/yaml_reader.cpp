#include "scenario/yaml_reader.hpp"

#include <cmath>

namespace wmr {

namespace {

const char* const kUnstableHint = "; set controller.allow_unstable_gains: true to allow it";

}  // namespace

std::string range_problem(const Range& range, double value, const ReadContext& context) {
  const std::string got = format_number(value);
  const bool gains_free = context.allow_unstable_gains;
  switch (range.kind) {
    case Range::Kind::kAny:
      return "";
    case Range::Kind::kPositive:
      return value > 0.0 ? "" : "must be positive, got " + got;
    case Range::Kind::kNonNegative:
      return value >= 0.0 ? "" : "must not be negative, got " + got;
    case Range::Kind::kNegativeGain:
      return value < 0.0 || gains_free
                 ? ""
                 : "must be negative for the error dynamics de/dt = K e to converge (got " + got +
                       ")" + kUnstableHint;
    case Range::Kind::kPositiveGain:
      return value > 0.0 || gains_free ? ""
                                       : "must be positive for this controller to converge (got " +
                                             got + ")" + kUnstableHint;
    case Range::Kind::kNonNegativeGain:
      return value >= 0.0 || gains_free ? ""
                                        : "must not be negative (got " + got + ")" + kUnstableHint;
    case Range::Kind::kOpenInterval:
      return value > range.low && value < range.high
                 ? ""
                 : "must lie in (" + format_number(range.low) + ", " + format_number(range.high) +
                       "), got " + got;
    case Range::Kind::kLeftOpenInterval:
      return value > range.low && value <= range.high
                 ? ""
                 : "must lie in (" + format_number(range.low) + ", " + format_number(range.high) +
                       "], got " + got;
    case Range::Kind::kWhole:
      return value == std::floor(value) && value >= range.low && value <= range.high
                 ? ""
                 : "must be a whole number from " + format_number(range.low) + " to " +
                       format_number(range.high);
  }
  return "";
}

}  // namespace wmr
