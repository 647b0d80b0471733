#include "output/json_writer.hpp"

#include <cmath>
#include <cstdio>

#include "core/format.hpp"
#include "core/text.hpp"

namespace wmr {

std::string json_quote(std::string_view text) {
  // JSON is UTF-8: a byte of another encoding (a file name, say) becomes U+FFFD.
  const std::string value = valid_utf8(text);
  std::string out = "\"";
  for (const char c : value) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
          out += escaped;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

void JsonWriter::indent() { out_.append(2 * has_member_.size(), ' '); }

void JsonWriter::key_prefix(std::string_view key) {
  if (has_member_.empty()) return;
  if (has_member_.back()) out_ += ',';
  out_ += '\n';
  has_member_.back() = true;
  indent();
  out_ += json_quote(key);
  out_ += ": ";
}

JsonWriter& JsonWriter::begin_object(std::string_view key) {
  key_prefix(key);
  out_ += '{';
  has_member_.push_back(false);
  return *this;
}

JsonWriter& JsonWriter::end_object() {
  const bool had_members = has_member_.back();
  has_member_.pop_back();
  if (had_members) {
    out_ += '\n';
    indent();
  }
  out_ += '}';
  return *this;
}

JsonWriter& JsonWriter::number(std::string_view key, double value) {
  key_prefix(key);
  if (std::isfinite(value)) {
    append_number(out_, value);
  } else {
    out_ += "null";
  }
  return *this;
}

JsonWriter& JsonWriter::integer(std::string_view key, long long value) {
  key_prefix(key);
  out_ += std::to_string(value);
  return *this;
}

JsonWriter& JsonWriter::text(std::string_view key, std::string_view value) {
  key_prefix(key);
  out_ += json_quote(value);
  return *this;
}

JsonWriter& JsonWriter::null(std::string_view key) {
  key_prefix(key);
  out_ += "null";
  return *this;
}

}  // namespace wmr
