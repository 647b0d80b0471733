#include "core/text.hpp"

#include <algorithm>

#include "core/utf8.hpp"

namespace wmr {

namespace {

constexpr char kHex[] = "0123456789abcdef";

void append_escaped_byte(std::string& out, unsigned char byte) {
  switch (byte) {
    case '\n':
      out += "\\n";
      return;
    case '\r':
      out += "\\r";
      return;
    case '\t':
      out += "\\t";
      return;
    default:
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 15];
  }
}

// The length of the well-formed UTF-8 sequence at the start of `text`, or 0 if it is not one.
std::size_t sequence_length(std::string_view text) {
  const auto lead = static_cast<unsigned char>(text[0]);
  const std::size_t length = lead < 0x80 ? 1 : lead < 0xe0 ? 2 : lead < 0xf0 ? 3 : 4;
  if (length > text.size()) return 0;
  return first_invalid_utf8(text.substr(0, length)) ? 0 : length;
}

// The code point of the well-formed `length`-byte UTF-8 sequence at the start of `text`.
char32_t code_point(std::string_view text, std::size_t length) {
  constexpr unsigned char kLeadBits[] = {0x7f, 0x1f, 0x0f, 0x07};
  char32_t point = static_cast<unsigned char>(text[0]) & kLeadBits[length - 1];
  for (std::size_t k = 1; k < length; ++k) {
    point = (point << 6) | (static_cast<unsigned char>(text[k]) & 0x3f);
  }
  return point;
}

// C0 controls, DEL, C1 controls (U+0085 ends a line in some terminals, U+009B starts an escape
// sequence in others) and the bidirectional embeddings, overrides and isolates, which reorder
// what a terminal shows (U+202E).
bool is_unsafe(char32_t point) {
  return point < 0x20 || (point >= 0x7f && point <= 0x9f) || (point >= 0x202a && point <= 0x202e) ||
         (point >= 0x2066 && point <= 0x2069);
}

void append_escaped_point(std::string& out, char32_t point) {
  if (point < 0x80) {
    append_escaped_byte(out, static_cast<unsigned char>(point));
    return;
  }
  out += "\\u";
  for (int shift = 12; shift >= 0; shift -= 4) out += kHex[(point >> shift) & 15];
}

// Appends `text` escaped, stopping after `limit` characters or twice as many bytes (so that a
// path of four-byte characters leaves room for the rest of its message); returns whether it
// stopped early.
bool append_escaped(std::string& out, std::string_view text, std::size_t limit) {
  const std::size_t start = out.size();
  std::size_t characters = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    if (characters == limit || out.size() - start >= 2 * limit) return true;
    const auto byte = static_cast<unsigned char>(text[i]);
    const std::size_t length = sequence_length(text.substr(i));
    if (length == 0) {
      append_escaped_byte(out, byte);
      ++i;
    } else if (const char32_t point = code_point(text.substr(i), length); is_unsafe(point)) {
      append_escaped_point(out, point);
      i += length;
    } else {
      out.append(text.substr(i, length));
      i += length;
    }
    ++characters;
  }
  return false;
}

}  // namespace

std::string shown(std::string_view text, std::size_t limit) {
  std::string out;
  if (append_escaped(out, text, limit)) out += "...";
  return out;
}

std::string one_line(std::string_view message) {
  std::string out;
  const bool cut = append_escaped(out, message, kMaxMessageLength);
  if (cut || out.size() > kMaxMessageLength) {
    // Cut at a character boundary, never inside a UTF-8 sequence.
    std::size_t end = std::min(out.size(), kMaxMessageLength - 3);
    while (end > 0 && (static_cast<unsigned char>(out[end]) & 0xc0) == 0x80) --end;
    out.resize(end);
    out += "...";
  }
  return out;
}

bool has_control_character(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t length = sequence_length(text.substr(i));
    if (length == 0) {
      ++i;  // not UTF-8: its own check's to refuse
      continue;
    }
    if (is_unsafe(code_point(text.substr(i), length))) return true;
    i += length;
  }
  return false;
}

std::string leaf_key(std::string_view dotted) {
  const std::size_t dot = dotted.rfind('.');
  return std::string(dot == std::string_view::npos ? dotted : dotted.substr(dot + 1));
}

std::string valid_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t length = sequence_length(text.substr(i));
    if (length == 0) {
      out += "\xef\xbf\xbd";
      ++i;
    } else {
      out.append(text.substr(i, length));
      i += length;
    }
  }
  return out;
}

std::vector<char32_t> code_points(std::string_view text, char32_t replacement) {
  std::vector<char32_t> out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = sequence_length(text.substr(i));
    out.push_back(length == 0 ? replacement : code_point(text.substr(i), length));
    i += length == 0 ? 1 : length;
  }
  return out;
}

std::size_t line_of(std::string_view text, std::size_t offset) {
  const std::string_view before = text.substr(0, offset);
  return 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
}

}  // namespace wmr
