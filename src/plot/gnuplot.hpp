#pragma once

#include <string>
#include <string_view>

namespace wmr {

/// `text` as a gnuplot string expression, safe to paste into a script wherever a string goes,
/// whatever it holds. It is a single-quoted string, in which gnuplot expands nothing (no
/// backquotes, no macros, no backslash escapes) and a doubled quote after another character
/// stands for one; a quote at the start of the text or two in a row, which gnuplot cannot read
/// there, go in double quotes of their own (`"''"`), joined by `.`. Control characters (a
/// newline would end the command) are written as visible escapes, and bytes that are not
/// UTF-8 replaced with U+FFFD.
std::string gnuplot_quote(std::string_view text);

}  // namespace wmr
