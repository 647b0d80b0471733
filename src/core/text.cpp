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

// Appends `text` escaped, stopping after `limit` characters; returns whether it stopped early.
bool append_escaped(std::string& out, std::string_view text, std::size_t limit) {
  std::size_t characters = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    if (characters == limit) return true;
    const auto byte = static_cast<unsigned char>(text[i]);
    const std::size_t length = sequence_length(text.substr(i));
    if (byte < 0x20 || byte == 0x7f || length == 0) {
      append_escaped_byte(out, byte);
      ++i;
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
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) return true;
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

std::size_t line_of(std::string_view text, std::size_t offset) {
  const std::string_view before = text.substr(0, offset);
  return 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
}

}  // namespace wmr
