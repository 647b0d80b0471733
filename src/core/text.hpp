#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace wmr {

/// How many characters of a user's value an error message echoes before it cuts with "...".
inline constexpr std::size_t kShownValueLength = 80;

/// How long a whole one-line error message may get [bytes].
inline constexpr std::size_t kMaxMessageLength = 600;

/// User text as an error message may echo it: control characters (C0, DEL and C1), the
/// bidirectional overrides and bytes that are not UTF-8 become escapes (`\n`, `\x1b`,
/// `\u009b`, `\u202e`), so the message stays one line, valid UTF-8 and shown in its order, and
/// anything past `limit` characters (or twice as many bytes) is cut and marked with "...".
std::string shown(std::string_view text, std::size_t limit = kShownValueLength);

/// A whole message made safe for one line of a terminal: escaped as shown() does, and at most
/// kMaxMessageLength bytes. The last resort for messages built from many pieces.
std::string one_line(std::string_view message);

/// Whether `text` holds a control character (C0, DEL, C1) or a bidirectional override: what
/// shown() escapes, and what a value that names a folder may not hold.
bool has_control_character(std::string_view text);

/// The last part of a dotted key: "k_theta" for "controller.k_theta".
std::string leaf_key(std::string_view dotted);

/// `text` as valid UTF-8: each byte that does not belong to a well-formed sequence becomes
/// U+FFFD. Control characters are kept.
std::string valid_utf8(std::string_view text);

/// The code points of `text` as valid_utf8 reads it: each byte that does not belong to a
/// well-formed sequence becomes one `replacement`.
std::vector<char32_t> code_points(std::string_view text, char32_t replacement = U'\uFFFD');

/// The 1-based line of `text` that holds the byte at `offset`.
std::size_t line_of(std::string_view text, std::size_t offset);

}  // namespace wmr
