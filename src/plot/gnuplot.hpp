#pragma once

#include <string>
#include <string_view>

namespace wmr {

/// `text` as a gnuplot single-quoted string literal, safe to paste into a script whatever it
/// holds. In single quotes gnuplot expands nothing (no backquotes, no macros, no backslash
/// escapes) and a doubled quote stands for one, so the rule is: double every `'`, write
/// control characters (a newline would end the command) as visible escapes, and replace
/// bytes that are not UTF-8 with U+FFFD.
std::string gnuplot_quote(std::string_view text);

}  // namespace wmr
