#include "plot/gnuplot.hpp"

#include <algorithm>

#include "core/text.hpp"

namespace wmr {

std::string gnuplot_quote(std::string_view text) {
  // shown() escapes control characters and bad bytes; with no length limit it cuts nothing.
  const std::string visible = shown(valid_utf8(text), std::string::npos);
  // gnuplot reads a doubled quote in single quotes as one only after a character that is not
  // a quote: a quote at the start, or two in a row, would end the string early. Such a run of
  // quotes is written as a double-quoted string of its own, joined to the rest by gnuplot's
  // concatenation `.`; in double quotes gnuplot expands only backslashes and backquotes, and
  // these strings hold nothing but quotes.
  std::string out;      // the expression so far
  std::string literal;  // the text of the single-quoted string being built
  const auto append = [&](const std::string& piece) { out += (out.empty() ? "" : ".") + piece; };
  const auto end_literal = [&] {
    if (!literal.empty()) append('\'' + literal + '\'');
    literal.clear();
  };
  for (std::size_t at = 0; at < visible.size();) {
    if (visible[at] != '\'') {
      literal += visible[at++];
      continue;
    }
    const std::size_t end = std::min(visible.find_first_not_of('\'', at), visible.size());
    if (end - at == 1 && !literal.empty()) {
      literal += "''";  // one quote, after a character that is not one
    } else {
      end_literal();
      append('"' + visible.substr(at, end - at) + '"');
    }
    at = end;
  }
  end_literal();
  return out.empty() ? "''" : out;
}

}  // namespace wmr
