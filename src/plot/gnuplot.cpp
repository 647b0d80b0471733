#include "plot/gnuplot.hpp"

#include "core/text.hpp"

namespace wmr {

std::string gnuplot_quote(std::string_view text) {
  // shown() escapes control characters and bad bytes; with no length limit it cuts nothing.
  const std::string visible = shown(valid_utf8(text), std::string::npos);
  std::string out = "'";
  for (const char c : visible) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

}  // namespace wmr
