#pragma once

#include <string>

namespace wmr {

/// The shortest decimal text that reads back as exactly `value` ("nan"/"inf" for those).
std::string format_number(double value);

/// Appends format_number(value) to `out` without a temporary string.
void append_number(std::string& out, double value);

/// `value` with exactly `digits` decimals, for tables; "-" when it is not finite.
std::string format_fixed(double value, int digits);

}  // namespace wmr
