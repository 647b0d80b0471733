#pragma once

#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/stop.hpp"

namespace wmr {

/// The formats every figure is drawn in. PNG, for the screen, keeps each figure's size in pixels;
/// PDF and SVG, vectors for print, are drawn print_width wide in the same proportions, with
/// fonts that read at that width (7 pt in a column, 9 pt across a page).
struct PlotFormats {
  bool png = true;
  bool pdf = false;
  bool svg = false;
  bool page_width = false;  // PDF and SVG kPageWidthCm wide instead of kColumnWidthCm
  // Heat maps' colours by the values' logarithm: where they span more than a decade when
  // unset, else as set (never for a value that is not positive).
  std::optional<bool> log_colours;
};
inline constexpr double kColumnWidthCm = 8.5;  // one column of a two-column paper
inline constexpr double kPageWidthCm = 17.5;   // across such a page

/// A gnuplot script being written and the figures it draws, once per format of PlotFormats.
/// Each figure is named once, by output(), without its extension: its `set output` line, drawn
/// once per format, and its place in the list that is read back after gnuplot ran, so that the
/// two cannot disagree. A figure's settings start with `eval terminal(width, height)` (its
/// size in pixels for PNG; the print formats keep its proportions); `figure_format` is the
/// format being drawn and `print_font` the print formats' font size [pt], for a script that
/// sizes its own text.
class FigureScript {
 public:
  explicit FigureScript(const PlotFormats& formats) : formats_(formats) {}
  template <typename T>
  FigureScript& operator<<(const T& piece) {
    text_ << piece;
    return *this;
  }
  void output(const std::string& figure);
  /// The whole script: the figures drawn once in each format (one edit of `formats` draws
  /// others).
  std::string text() const;
  /// Every file the script draws: each figure in each format.
  std::vector<std::string> files() const;

 private:
  PlotFormats formats_;
  std::ostringstream text_;
  std::vector<std::string> figures_;
};

/// Writes `script` to `dir`/`script_name` and runs gnuplot on it there; returns "" or why it did
/// not draw. gnuplot exits with 0 when it could not write a figure whole (a full disk), so each
/// of the script's figures is read back; those that are not whole are removed, so that no
/// broken file is kept. A raised `stop` (Ctrl-C, which also reaches gnuplot) throws
/// Interrupted instead.
std::string run_figure_script(const std::filesystem::path& dir, const std::string& script_name,
                              const FigureScript& script, const StopToken& stop);

/// Why `file` is not a whole PNG, or "" when it is: PNG's signature, then chunks (length, type,
/// data, CRC), the first IHDR, up to an IEND that ends the file. gnuplot exits with 0 when a
/// full disk cut a figure short, so each figure it was asked for is read back with this.
std::string png_file_problem(const std::filesystem::path& file);

/// The same for any figure by its extension: a PNG as above, a PDF that begins with %PDF- and
/// ends with %%EOF, an SVG that begins as XML and ends with </svg>.
std::string figure_file_problem(const std::filesystem::path& file);

}  // namespace wmr
