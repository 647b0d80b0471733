#include "paper/template_text.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace wmr {

namespace {

bool is_name_character(char c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

[[noreturn]] void fail(std::string_view source, std::string_view text, std::size_t at,
                       const std::string& what) {
  const auto line =
      1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  throw std::runtime_error(std::string(source) + ":" + std::to_string(line) + ": " + what);
}

}  // namespace

std::string fill_template(std::string_view text, const TemplateValues& values,
                          std::string_view source) {
  std::string out;
  out.reserve(text.size());
  std::set<std::string_view> used;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t open = text.find("{{", at);
    const std::size_t stray =
        text.substr(at, open == std::string_view::npos ? std::string_view::npos : open - at)
            .find("}}");
    if (stray != std::string_view::npos)
      fail(source, text, at + stray, "a '}}' that closes nothing");
    if (open == std::string_view::npos) {
      out.append(text.substr(at));
      break;
    }
    out.append(text.substr(at, open - at));
    const std::size_t name_begin = open + 2;
    std::size_t name_end = name_begin;
    while (name_end < text.size() && is_name_character(text[name_end])) ++name_end;
    if (name_end == name_begin || text.substr(name_end, 2) != "}}") {
      fail(source, text, open, "a '{{' that opens no {{name}} placeholder");
    }
    const std::string_view name = text.substr(name_begin, name_end - name_begin);
    const auto value = values.find(name);
    if (value == values.end()) {
      fail(source, text, open, "no value for the placeholder {{" + std::string(name) + "}}");
    }
    out.append(value->second);
    used.insert(value->first);
    at = name_end + 2;
  }
  for (const auto& [name, value] : values) {
    if (!used.contains(name)) {
      throw std::runtime_error(std::string(source) + ": no placeholder {{" + name +
                               "}} for the value given");
    }
  }
  return out;
}

}  // namespace wmr

namespace wmr {

std::string as_block(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

}  // namespace wmr
