#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace wmr {

/// A small streaming JSON writer with two-space indentation. Non-finite numbers become null,
/// since JSON has no NaN.
class JsonWriter {
 public:
  JsonWriter& begin_object(std::string_view key = {});
  JsonWriter& end_object();
  JsonWriter& number(std::string_view key, double value);
  JsonWriter& integer(std::string_view key, long long value);
  JsonWriter& text(std::string_view key, std::string_view value);
  JsonWriter& null(std::string_view key);

  /// The document; call after the outermost end_object().
  std::string str() const { return out_ + "\n"; }

 private:
  void key_prefix(std::string_view key);
  void indent();

  std::string out_;
  std::vector<bool> has_member_;  // per open object: a member was written
};

/// `value` as a JSON string literal, quotes included.
std::string json_quote(std::string_view value);

}  // namespace wmr
