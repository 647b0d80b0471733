#pragma once

#include <string>

namespace wmr {

/// The shortest decimal text that reads back as exactly `value` ("nan"/"inf" for those).
std::string format_number(double value);

/// Appends format_number(value) to `out` without a temporary string.
void append_number(std::string& out, double value);

/// A count worked out in floating point, for messages: its digits while they are exact,
/// "about 1.23e+21" past that, "more than can be counted" when it is not finite.
std::string describe_count(double count);

/// `value` with exactly `digits` decimals, for tables; "-" when it is not finite.
std::string format_fixed(double value, int digits);

}  // namespace wmr
