#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace wmr {

/// How many characters of a user's value an error message echoes before it cuts with "...".
inline constexpr std::size_t kShownValueLength = 80;

/// How long a whole one-line error message may get [bytes].
inline constexpr std::size_t kMaxMessageLength = 600;

/// User text as an error message may echo it: control characters and bytes that are not
/// UTF-8 become escapes (`\n`, `\x1b`), so the message stays one line and valid UTF-8, and
/// anything past `limit` characters is cut and marked with "...".
std::string shown(std::string_view text, std::size_t limit = kShownValueLength);

/// A whole message made safe for one line of a terminal: escaped as shown() does, and at most
/// kMaxMessageLength bytes. The last resort for messages built from many pieces.
std::string one_line(std::string_view message);

/// Whether `text` holds a control character (below 0x20, or 0x7f).
bool has_control_character(std::string_view text);

/// The last part of a dotted key: "k_theta" for "controller.k_theta".
std::string leaf_key(std::string_view dotted);

/// `text` as valid UTF-8: each byte that does not belong to a well-formed sequence becomes
/// U+FFFD. Control characters are kept.
std::string valid_utf8(std::string_view text);

/// The 1-based line of `text` that holds the byte at `offset`.
std::size_t line_of(std::string_view text, std::size_t offset);

}  // namespace wmr
