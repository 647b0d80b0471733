#pragma once

#include <array>

#include "core/params.hpp"

namespace wmr {

/// How wide the vector figures (PDF, SVG) are drawn, for the page they go on.
enum class PrintWidth {
  kColumn,  // 8.5 cm: one column of a two-column paper
  kPage,    // 17.5 cm: across such a page
};
constexpr auto enum_names(PrintWidth) {
  return std::array{EnumName<PrintWidth>{PrintWidth::kColumn, "column"},
                    EnumName<PrintWidth>{PrintWidth::kPage, "page"}};
}

/// Whether a heat map's colours follow the logarithm of its values.
enum class LogColours {
  kAuto,  // where the values are all positive and span more than a decade
  kOn,    // whenever the values are all positive
  kOff,
};
constexpr auto enum_names(LogColours) {
  return std::array{EnumName<LogColours>{LogColours::kAuto, "auto"},
                    EnumName<LogColours>{LogColours::kOn, "on"},
                    EnumName<LogColours>{LogColours::kOff, "off"}};
}

/// The formats the plots are drawn in (scenario key `plots`, or --plots png,pdf,svg). Every
/// figure is drawn once in each; none at all is as --no-plots.
struct PlotParams {
  bool png = true;
  bool pdf = false;
  bool svg = false;
  PrintWidth print_width = PrintWidth::kColumn;
  LogColours log_colours = LogColours::kAuto;

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.png, {.name = "png", .doc = "draw each figure as a PNG, for the screen"});
    v.field(s.pdf, {.name = "pdf", .doc = "and as a PDF: vector, for print"});
    v.field(s.svg, {.name = "svg", .doc = "and as an SVG: vector, for the web and for editing"});
    v.field(s.print_width, {.name = "print_width",
                            .doc = "how wide PDF and SVG figures are: a column (8.5 cm) or a "
                                   "page (17.5 cm)"});
    v.field(s.log_colours, {.name = "log_colours",
                            .doc = "heat maps on a log colour scale: auto (where the values "
                                   "span more than a decade), on or off"});
  }
};

}  // namespace wmr
