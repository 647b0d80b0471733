#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>

namespace wmr {

/// The values of a text template's placeholders, by name.
using TemplateValues = std::map<std::string, std::string, std::less<>>;

/// `text` with each `{{name}}` replaced by `values[name]` (a name is lower-case letters, digits
/// and `_`). One pass: a value is pasted as it is and never scanned for placeholders, so
/// generated text cannot inject one. A template and its filler must agree exactly: a
/// placeholder without a value, a value that no placeholder uses, a `{{` that does not open a
/// well-formed placeholder, or a stray `}}` throws std::runtime_error naming `source` and the
/// line.
std::string fill_template(std::string_view text, const TemplateValues& values,
                          std::string_view source);

}  // namespace wmr

namespace wmr {

/// A generated block (a table, a list) as a template places it: without trailing newlines,
/// since the template's own lines end it.
std::string as_block(std::string text);

}  // namespace wmr
