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

/// The most decimals format_decimal writes: past them a double has no more digits to show.
inline constexpr int kMaxDecimals = 17;

/// `value` with exactly `digits` decimals (at most kMaxDecimals), for messages: "nan", "inf" or
/// "-inf" when it is not finite, and three significant digits in scientific notation
/// ("1.00e+100") from 1e15 up, where fixed notation would invent digits. It cannot fail: every
/// number that a message or table shows with a fixed number of decimals goes through it.
std::string format_decimal(double value, int digits);

/// `value` to `digits` significant digits (1 to 17), as printf's %g writes it in the C locale
/// ("0.0123", "1.23e+21"), whatever the locale; "nan", "inf" or "-inf" when it is not finite.
/// It cannot fail either.
std::string format_significant(double value, int digits);

/// `value`, which is past `limit`, for a message that shows the two side by side (`limit` as
/// format_number writes it): with `digits` decimals where they read as past the limit, and
/// otherwise with as many significant digits as that takes ("moves at 0.25000012 m/s (limit
/// 0.2500001 m/s)", not "0.25"; "tilted 5.8e-08 deg", not "0").
std::string format_past(double value, double limit, int digits);

/// format_decimal for tables: "-" when `value` is not finite.
std::string format_fixed(double value, int digits);

}  // namespace wmr
