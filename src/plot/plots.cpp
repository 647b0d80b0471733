#include "plot/plots.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include "core/bytes.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/process.hpp"
#include "core/text.hpp"
#include "output/log_csv.hpp"
#include "output/output_dir.hpp"
#include "plot/gnuplot.hpp"

namespace wmr {

namespace {

constexpr const char* kReferenceColour = "#d91414";
constexpr const char* kRobotColour = "#1a40f2";
// Light and wide under the robot's line: a halo that shows both where they coincide.
constexpr const char* kGhostColour = "#c9a6e8";
constexpr const char* kMarkColour = "#000000";
constexpr std::size_t kMaxSweepCurves = 12;
// More corner marks than this would hide the paths; a long mixed reference keeps the first.
constexpr std::size_t kMaxCornerMarks = 40;

// Viridis at nine evenly spaced points; the palest fifth is left out of curve colours, being
// hard to see on white.
constexpr std::array<std::array<int, 3>, 9> kViridis{{{68, 1, 84},
                                                      {71, 45, 123},
                                                      {59, 82, 139},
                                                      {44, 114, 142},
                                                      {33, 145, 140},
                                                      {40, 174, 128},
                                                      {94, 201, 98},
                                                      {173, 220, 48},
                                                      {253, 231, 37}}};
constexpr double kPalestCurveShade = 0.8;

// gnuplot's 1-based column of a common log column.
int column(const std::string& name) {
  const auto& columns = common_log_columns();
  return static_cast<int>(std::find(columns.begin(), columns.end(), name) - columns.begin()) + 1;
}

// The start of each figure's settings: gnuplot's state reset, the figure's terminal at its
// size in pixels (the print formats keep its proportions), and the common settings.
std::string header(int width, int height) {
  std::ostringstream gp;
  gp << "reset\n"
     << "eval terminal(" << width << ", " << height << ")\n"
     << "set encoding utf8\n"
     << "set datafile separator ','\n"
     << "set grid\n"
     << "set key inside top right box opaque\n";
  return gp.str();
}

// User text (a scenario's name, a value, a plant) as a gnuplot string drawn as it is written:
// the terminals are enhanced, for the symbols of the labels, and would read `_`, `^`, `@`,
// `&`, `~` and braces in it as markup.
std::string literal(std::string_view text) { return gnuplot_quote(text) + " noenhanced"; }

// The formats' names, in the order they are drawn.
std::vector<std::string> format_names(const PlotFormats& formats) {
  std::vector<std::string> names;
  if (formats.png) names.emplace_back("png");
  if (formats.pdf) names.emplace_back("pdf");
  if (formats.svg) names.emplace_back("svg");
  return names;
}

// A gnuplot script being written and the figures it draws. Each figure is named once, by
// output(), without its extension: its `set output` line, drawn once per format, and its place
// in the list that is read back after gnuplot ran, so that the two cannot disagree.
class PlotScript {
 public:
  explicit PlotScript(const PlotFormats& formats) : formats_(formats) {}
  template <typename T>
  PlotScript& operator<<(const T& piece) {
    text_ << piece;
    return *this;
  }
  void output(const std::string& figure) {
    figures_.push_back(figure);
    text_ << "set output " << gnuplot_quote(figure + ".") << ".figure_format\n";
  }
  // The whole script: the figures drawn once in each format (one edit of `formats` draws
  // others), user text left as written (noenhanced) and symbols in the labels (enhanced).
  std::string text() const {
    std::string formats;
    for (const std::string& name : format_names(formats_)) {
      formats += (formats.empty() ? "" : " ") + name;
    }
    const double width_cm = formats_.page_width ? kPageWidthCm : kColumnWidthCm;
    std::ostringstream gp;
    gp << "# Every figure is drawn once in each of `formats`: png for the screen at the sizes\n"
          "# in pixels given below; pdf and svg for print, print_width_cm wide, in the same\n"
          "# proportions.\n"
       << "formats = " << gnuplot_quote(formats) << "\n"
       << "print_width_cm = " << format_number(width_cm) << "\n"
       << "print_font = " << (formats_.page_width ? 9 : 7) << "\n"
       << "print_height_cm(w, h) = print_width_cm * h / w\n"
       << "svg_px(cm) = int(cm / 2.54 * 96 + 0.5)\n"
       << "terminal(w, h) = figure_format eq 'png' ? sprintf(\"set terminal pngcairo enhanced "
          "size %d,%d font 'Sans,10'\", w, h) : figure_format eq 'pdf' ? sprintf(\"set terminal "
          "pdfcairo enhanced size %.3fcm,%.3fcm font 'Sans,%d'\", print_width_cm, "
          "print_height_cm(w, h), print_font) : sprintf(\"set terminal svg enhanced size %d,%d "
          "dynamic font 'Sans,%d' background '#ffffff'\", svg_px(print_width_cm), "
          "svg_px(print_height_cm(w, h)), print_font)\n"
       << "do for [figure_format in formats] {\n"
       << text_.str() << "set output\n}\n";
    return gp.str();
  }
  // Every file the script draws: each figure in each format.
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    for (const std::string& name : format_names(formats_)) {
      for (const std::string& figure : figures_) {
        std::string file = figure;
        file.append(".").append(name);
        out.push_back(std::move(file));
      }
    }
    return out;
  }

 private:
  PlotFormats formats_;
  std::ostringstream text_;
  std::vector<std::string> figures_;
};

// Removes those of `figures` in `dir` that are not whole; returns the first, with why.
std::optional<std::pair<std::string, std::string>> remove_broken_figures(
    const std::filesystem::path& dir, const std::vector<std::string>& figures) {
  std::optional<std::pair<std::string, std::string>> first;
  for (const std::string& figure : figures) {
    std::string problem = figure_file_problem(dir / figure);
    if (problem.empty()) continue;
    std::error_code ec;
    std::filesystem::remove(dir / figure, ec);
    if (!first) first.emplace(figure, std::move(problem));
  }
  return first;
}

// Runs gnuplot on `script` in `dir`; returns "" or why it did not draw. gnuplot exits with 0
// when it could not write a figure whole (a full disk), so each of the script's figures is read
// back; those that are not whole PNGs are removed, so that no broken file is kept.
std::string run_gnuplot(const std::filesystem::path& dir, const std::string& script_name,
                        const PlotScript& script, const StopToken& stop) {
  if (!find_program("gnuplot")) return "gnuplot is not installed; no plots";
  const std::string log_name = script_name + ".log";
  std::error_code ec;
  int status = -1;
  try {
    write_file(dir / script_name, script.text());
    status = run_program({"gnuplot", script_name}, dir, dir / log_name, stop);
  } catch (const ExternalFailure& e) {
    // No room for the script, or for gnuplot's log: plots never fail a run.
    const std::string full = full_disk_note(dir);
    return e.what() + (full.empty() ? "" : "; " + full) + "; no plots";
  }
  // Ctrl-C reaches gnuplot too; its death is then the interrupt, not a plotting failure. An
  // interrupted sweep keeps its folder: without a figure cut short, or the log of the kill.
  if (stop.stop_requested()) {
    remove_broken_figures(dir, script.files());
    std::filesystem::remove(dir / log_name, ec);
    stop.throw_if_stopped();
  }
  // Before the broken figures are removed, which frees their room.
  const std::string full = full_disk_note(dir);
  const auto broken = remove_broken_figures(dir, script.files());
  if (status == 0 && !broken) {
    std::filesystem::remove(dir / log_name, ec);
    return "";
  }
  // An empty log (gnuplot said nothing, or had no room to say it) is no help to point at.
  std::string why;
  if (std::filesystem::file_size(dir / log_name, ec) > 0 && !ec) {
    why = "see " + log_name + " in the output folder";
  } else {
    std::filesystem::remove(dir / log_name, ec);
  }
  if (!full.empty()) why += (why.empty() ? "" : "; ") + full;
  if (why.empty()) why = "gnuplot said nothing";
  if (status != 0) return "gnuplot failed (" + why + "); no plots";
  return "gnuplot did not write a whole " + broken->first + " (" + broken->second + "; " + why +
         "); the figures that are not whole were removed";
}

// The viridis colour at `shade` in [0, 1], interpolated linearly.
std::string viridis(double shade) {
  const double at = std::clamp(shade, 0.0, 1.0) * static_cast<double>(kViridis.size() - 1);
  const auto low = std::min(static_cast<std::size_t>(at), kViridis.size() - 2);
  const double share = at - static_cast<double>(low);
  std::string colour = "#";
  constexpr const char* kHex = "0123456789abcdef";
  for (std::size_t c = 0; c < 3; ++c) {
    const double value = (1 - share) * kViridis[low][c] + share * kViridis[low + 1][c];
    const int byte = static_cast<int>(std::lround(value));
    colour += kHex[byte / 16];
    colour += kHex[byte % 16];
  }
  return colour;
}

std::string palette() {
  std::ostringstream gp;
  gp << "set palette defined (";
  for (std::size_t i = 0; i < kViridis.size(); ++i) {
    gp << (i ? ", " : "") << i << " '"
       << viridis(static_cast<double>(i) / static_cast<double>(kViridis.size() - 1)) << "'";
  }
  gp << ")\n";
  return gp.str();
}

// gnuplot lines that set <name>_lo and <name>_hi to the range of column `col` over `files`,
// padded by 5 %: one scale for figures that are to be compared side by side. A file whose
// column holds no number (an absent cross-track column is all nan) only makes gnuplot warn and
// leave STATS_* as they were, so they are cleared before each file and read only if set again.
std::string range_over(const std::string& name, const std::vector<std::string>& files, int col,
                       const std::string& using_expression = "") {
  std::ostringstream gp;
  gp << name << "_lo = 1e300\n" << name << "_hi = -1e300\n";
  for (const std::string& file : files) {
    gp << "undefine STATS_*\nstats " << gnuplot_quote(file) << " skip 1 using "
       << (using_expression.empty() ? std::to_string(col) : using_expression) << " nooutput\n"
       << "if (exists(\"STATS_min\")) { " << name << "_lo = STATS_min < " << name
       << "_lo ? STATS_min : " << name << "_lo; " << name << "_hi = STATS_max > " << name
       << "_hi ? STATS_max : " << name << "_hi }\n";
  }
  gp << name << "_pad = " << name << "_hi > " << name << "_lo ? 0.05 * (" << name << "_hi - "
     << name << "_lo) : 1e-3\n"
     << name << "_lo = " << name << "_lo - " << name << "_pad\n"
     << name << "_hi = " << name << "_hi + " << name << "_pad\n";
  return gp.str();
}

// Dotted vertical lines at the corner times, on every plot until `unset arrow`.
std::string corner_lines(const std::vector<double>& corner_times) {
  std::ostringstream gp;
  for (std::size_t i = 0; i < corner_times.size() && i < kMaxCornerMarks; ++i) {
    const std::string t = format_number(corner_times[i]);
    gp << "set arrow from " << t << ", graph 0 to " << t
       << ", graph 1 nohead dt 3 lc rgb '#888888'\n";
  }
  return gp.str();
}

// "abs(column(1) - 3.5) < run_dt / 2 || ...": true on the row nearest each corner time.
std::string near_a_corner(const std::vector<double>& corner_times) {
  std::string test;
  for (std::size_t i = 0; i < corner_times.size() && i < kMaxCornerMarks; ++i) {
    test += (i ? " || " : "") + std::string("abs(column(") + std::to_string(column("t")) + ") - " +
            format_number(corner_times[i]) + ") < run_dt / 2";
  }
  return test;
}

// The comparison CSVs of a run of `plants` (run_files.hpp names them) and their legends.
std::vector<std::pair<std::string, std::string>> gap_files(const std::vector<std::string>& plants) {
  std::vector<std::pair<std::string, std::string>> files;
  if (plants.size() == 2) {
    files.emplace_back("comparison.csv", plants[0] + " vs " + plants[1]);
    return files;
  }
  for (std::size_t a = 0; a < plants.size(); ++a) {
    for (std::size_t b = a + 1; b < plants.size(); ++b) {
      files.emplace_back("comparison_" + plants[a] + "_" + plants[b] + ".csv",
                         plants[a] + " vs " + plants[b]);
    }
  }
  return files;
}

// gaps.png: the position and heading gap of every pair of `plants` over time.
void gap_plots(PlotScript& gp, const PlotTitle& title, const std::vector<std::string>& plants) {
  const auto pairs = gap_files(plants);
  gp.output("gaps");
  gp << "set multiplot layout 2,1 title "
     << literal(title.scenario + ": gap between the plants, " + title.controller) << "\n";
  for (const auto& [col, label] :
       {std::pair{2, std::string("position gap [mm]")}, {3, std::string("heading gap [mrad]")}}) {
    gp << "set xlabel 't [s]'\nset ylabel " << gnuplot_quote(label) << "\nplot ";
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      gp << (i ? ", \\\n     " : "") << gnuplot_quote(pairs[i].first)
         << " skip 1 using 1:(1000 * column(" << col << ")) with lines lw 1.5 lc rgb '"
         << sequential_colour(i, pairs.size()) << "' title " << literal(pairs[i].second);
    }
    // One legend, in the first panel.
    gp << "\nunset key\n";
  }
  gp << "unset multiplot\nset key inside top right box opaque\n";
}

// lag.png: each plant's error split along and across the reference's motion over time. The
// lag behind r(t) along its direction of travel is what a corner adds most of, and the
// cross-track distance to the path what it leaves; the x-y paths show neither over time.
template <class Colour>
void lag_plots(PlotScript& gp, const PlotTitle& title, const std::vector<std::string>& plants,
               const Colour& solid_colour) {
  const bool ghosted = plants.size() >= 2;
  const auto column_of = [](const char* name) {
    return "column(" + std::to_string(column(name)) + ")";
  };
  // (r(t) - R) . v / |v|, where the reference moves; none where it stands.
  const std::string speed = "sqrt(" + column_of("vx_ref") + "**2 + " + column_of("vy_ref") + "**2)";
  const std::string along = "(" + speed + " > 1e-9 ? ((" + column_of("x_ref") + " - " +
                            column_of("x") + ") * " + column_of("vx_ref") + " + (" +
                            column_of("y_ref") + " - " + column_of("y") + ") * " +
                            column_of("vy_ref") + ") / " + speed + " : 1/0)";
  gp << "eval terminal(800, 700)\n";
  gp.output("lag");
  // The corners' dotted lines are still set, from errors.png.
  gp << "set multiplot layout 2,1 title "
     << literal(title.scenario + ": lag along the reference and distance to the path, " +
                title.controller + (title.corner_times.empty() ? "" : " (dotted: corners)"))
     << "\n";
  for (const auto& [values, label] :
       {std::pair{along, std::string("along-track lag behind r(t) [m]")},
        {column_of("cross_track"), std::string("cross-track distance to the path [m]")}}) {
    gp << "set xlabel 't [s]'\nset ylabel " << gnuplot_quote(label) << "\nplot ";
    for (std::size_t i = 0; i < plants.size(); ++i) {
      const bool ghost = ghosted && i == 0;
      gp << (i ? ", \\\n     " : "") << gnuplot_quote(plants[i] + ".csv") << " skip 1 using "
         << column("t") << ":(" << values << ") with lines " << (ghost ? "lw 4 " : "lw 1.5 ")
         << "lc rgb '" << (ghost ? kGhostColour : solid_colour(i)) << "' title "
         << literal(plants[i]);
    }
    gp << "\nunset key\n";
  }
  gp << "unset multiplot\nset key inside top right box opaque\n";
}

bool parse_number(const std::string& text, double& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

std::string data_cell(double value) { return std::isfinite(value) ? format_number(value) : "NaN"; }

// `set xtics ('-1' 0, '-5' 1, ...)`: the values, in order, at their positions. gnuplot reads
// these labels as formats (a `%d` in one is a number), so their `%` are doubled.
std::string value_tics(const char* axis, const std::vector<std::string>& values) {
  std::ostringstream gp;
  gp << "set " << axis << "tics noenhanced (";
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::string label;
    for (const char c : shown(values[i], 24)) label += c == '%' ? "%%" : std::string(1, c);
    gp << (i ? ", " : "") << gnuplot_quote(label) << " " << i;
  }
  gp << ")\n";
  return gp.str();
}

// gnuplot commands that set one tick step on both axes, 1, 2 or 5 times a power of ten, about
// six to the reference's longer side: an equal-aspect plot of a tall path is narrow, and
// gnuplot's own x ticks then collide. `log` is the quoted name of a log with the reference.
std::string equal_ticks_over_the_reference(const std::string& log) {
  std::ostringstream gp;
  gp << "stats " << log << " skip 1 using " << column("x_ref") << ":" << column("y_ref")
     << " nooutput\n"
     << "span_x = STATS_max_x - STATS_min_x\nspan_y = STATS_max_y - STATS_min_y\n"
     << "span = span_x > span_y ? span_x : span_y\n"
     << "raw_tick = span > 0 ? span / 6 : 1\n"
     << "tick_power = 10 ** floor(log10(raw_tick))\n"
     << "tick_mantissa = raw_tick / tick_power\n"
     << "tick = tick_power * (tick_mantissa < 1.5 ? 1 : tick_mantissa < 3.5 ? 2 : "
        "tick_mantissa < 7.5 ? 5 : 10)\n"
     << "set xtics tick\nset ytics tick\n";
  return gp.str();
}

}  // namespace

std::string png_file_problem(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "it is not there";
  std::string signature(8, '\0');
  in.read(signature.data(), 8);
  if (!in || signature != "\x89PNG\r\n\x1a\n") return "it does not begin as a PNG does";
  // Chunks: a 4-byte big-endian length, a 4-byte type, the data, a 4-byte CRC.
  for (bool first = true;; first = false) {
    std::string head(8, '\0');
    in.read(head.data(), 8);
    if (!in) return "it ends before its IEND chunk: it was cut short";
    const std::uint64_t length = big_endian(std::string_view(head).substr(0, 4));
    const std::string type = head.substr(4);
    if (first && type != "IHDR") return "it does not begin with an IHDR chunk";
    const auto skipped = static_cast<std::streamsize>(length + 4);
    in.ignore(skipped);
    if (in.gcount() != skipped) {
      return "its " + type + " chunk runs past the end of the file: it was cut short";
    }
    if (type == "IEND") break;
  }
  if (in.peek() != std::ifstream::traits_type::eof()) return "it goes on after its IEND chunk";
  return "";
}

std::string metric_label(const std::string& metric, const std::string& unit) {
  // Each metric's words, with e_l and e_theta as symbols; a settled one says so.
  static const std::array<std::pair<std::string_view, std::string_view>, 15> kWords{{
      {"transient", "transient"},
      {"rms_e_l", "RMS of e_{l}"},
      {"max_abs_e_l", "largest |e_{l}|"},
      {"rms_e_theta", "RMS of e_{θ}"},
      {"max_abs_e_theta", "largest |e_{θ}|"},
      {"final_e_l", "final e_{l}"},
      {"final_e_theta", "final e_{θ}"},
      {"settling_time_e_l", "settling time of e_{l}"},
      {"rms_cross_track", "RMS cross-track error"},
      {"max_cross_track", "largest cross-track error"},
      {"rms_distance", "RMS distance to r(t)"},
      {"peak_wheel_speed", "peak wheel speed"},
      {"limited_fraction", "share of steps at the wheel-speed limit"},
      {"drive_limited_fraction", "share of steps at the drive limits"},
      {"guarded_fraction", "share of steps the guards acted in"},
  }};
  constexpr std::string_view kSettled = "_settled";
  std::string_view base = metric;
  const bool settled = base.size() > kSettled.size() && base.ends_with(kSettled);
  if (settled) base.remove_suffix(kSettled.size());
  std::string words;
  for (const auto& [name, text] : kWords) {
    if (name == base) words = text;
  }
  if (words.empty()) {
    // Not one it knows: the name as written, its markup characters escaped.
    for (const char c : metric) {
      if (std::string_view("^_@&~{}\\").find(c) != std::string_view::npos) words += '\\';
      words += c;
    }
  } else if (settled) {
    words += ", settled";
  }
  return unit.empty() ? words : words + " [" + unit + "]";
}

std::string figure_file_problem(const std::filesystem::path& file) {
  const std::string extension = file.extension().string();
  if (extension == ".png") return png_file_problem(file);
  std::ifstream in(file, std::ios::binary);
  if (!in) return "it is not there";
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto trimmed_end = bytes.find_last_not_of(" \t\r\n");
  const std::string_view body = trimmed_end == std::string::npos
                                    ? std::string_view()
                                    : std::string_view(bytes).substr(0, trimmed_end + 1);
  if (extension == ".pdf") {
    if (!body.starts_with("%PDF-")) return "it does not begin as a PDF does";
    if (!body.ends_with("%%EOF")) return "it does not end with %%EOF: it was cut short";
    return "";
  }
  if (extension == ".svg") {
    if (!body.starts_with("<?xml")) return "it does not begin as an SVG (XML) file does";
    if (!body.ends_with("</svg>")) return "it does not end with </svg>: it was cut short";
    return "";
  }
  return "it is not a figure wmr draws (png, pdf or svg)";
}

std::string sequential_colour(std::size_t index, std::size_t count) {
  const double shade =
      count <= 1 ? 0.0
                 : kPalestCurveShade * static_cast<double>(index) / static_cast<double>(count - 1);
  return viridis(shade);
}

std::string write_run_plots(const std::filesystem::path& dir, const PlotTitle& title,
                            const std::vector<std::string>& plants, const StopToken& stop,
                            const PlotFormats& formats) {
  if (plants.empty()) return "";
  // With several plants the first (the ideal robot) is a wide light ghost under the others,
  // each of which is a solid line in its own colour.
  const bool ghosted = plants.size() >= 2;
  const auto solid_colour = [&](std::size_t i) {
    return plants.size() <= 2 ? std::string(kRobotColour)
                              : sequential_colour(i - 1, plants.size() - 1);
  };
  const std::string& last = plants.back();
  const auto csv = [](const std::string& plant) { return gnuplot_quote(plant + ".csv"); };
  const int x = column("x");
  const int y = column("y");
  PlotScript gp(formats);
  gp << header(900, 600);
  // The last plant's log: its step, for the corner marks, and its last row, for the end mark.
  gp << "stats " << csv(last) << " skip 1 using " << column("t") << " nooutput\n"
     << "run_dt = STATS_records > 1 ? (STATS_max - STATS_min) / (STATS_records - 1) : 1\n"
     << "end_row = STATS_records - 1\n";
  gp << equal_ticks_over_the_reference(csv(plants[0]));
  gp.output("paths");
  gp << "set key outside right top\n"
     << "set title " << literal(title.scenario + ": x-y paths, " + title.controller) << "\n"
     << "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\n"
     << "plot " << csv(plants[0]) << " skip 1 using " << column("x_ref") << ":" << column("y_ref")
     << " with lines lw 2 lc rgb '" << kReferenceColour << "' title 'reference'";
  for (std::size_t i = 0; i < plants.size(); ++i) {
    const bool ghost = ghosted && i == 0;
    gp << ", \\\n     " << csv(plants[i]) << " skip 1 using " << x << ":" << y << " with lines "
       << (ghost ? "lw 6" : "lw 1.5") << " lc rgb '" << (ghost ? kGhostColour : solid_colour(i))
       << "' title " << literal(ghost ? plants[i] + " (ghost)" : plants[i]);
  }
  gp << ", \\\n     " << csv(last) << " skip 1 using ($0 == 0 ? column(" << x << ") : 1/0):" << y
     << " with points pt 7 ps 1.5 lc rgb '" << kMarkColour << "' title 'start'"
     << ", \\\n     " << csv(last) << " skip 1 using ($0 == end_row ? column(" << x
     << ") : 1/0):" << y << " with points pt 5 ps 1.5 lc rgb '" << kMarkColour << "' title 'end'";
  if (!title.corner_times.empty()) {
    gp << ", \\\n     " << csv(plants[0]) << " skip 1 using ((" << near_a_corner(title.corner_times)
       << ") ? column(" << column("x_ref") << ") : 1/0):" << column("y_ref")
       << " with points pt 4 ps 1.5 lw 2 lc rgb '" << kReferenceColour
       << "' title 'corners (reference)'";
  }
  gp << "\nset xtics autofreq\nset ytics autofreq\nset key inside top right box opaque\n";
  gp << "\nset size noratio\nunset title\n";
  gp << "eval terminal(800, 700)\n";
  gp.output("errors");
  gp << corner_lines(title.corner_times) << "set multiplot layout 2,1 title "
     << literal(title.scenario + ": tracking errors, " + title.controller +
                (title.corner_times.empty() ? "" : " (dotted: corners)"))
     << "\n";
  for (const auto& [name, label] :
       {std::pair{std::string("e_l"), std::string("e_{l} [m]")}, {"e_theta", "e_{θ} [rad]"}}) {
    gp << "set xlabel 't [s]'\nset ylabel " << gnuplot_quote(label) << "\nplot ";
    for (std::size_t i = 0; i < plants.size(); ++i) {
      const bool ghost = ghosted && i == 0;
      const std::string colour = ghost ? kGhostColour : solid_colour(i);
      gp << (i ? ", \\\n     " : "") << csv(plants[i]) << " skip 1 using " << column("t") << ":"
         << column(name) << " with lines " << (ghost ? "lw 4 " : "lw 1.5 ") << "lc rgb '" << colour
         << "' title " << literal(plants[i]);
    }
    gp << "\nunset key\n";
  }
  gp << "unset multiplot\nset key inside top right box opaque\n";
  lag_plots(gp, title, plants, solid_colour);
  if (plants.size() >= 2) gap_plots(gp, title, plants);
  gp << "unset arrow\n";
  return run_gnuplot(dir, "plots.gp", gp, stop);
}

// Heat maps: a colour scale over more than this ratio of its ends is logarithmic; more cells
// than this are not labelled with their values, which would not fit.
constexpr double kLogColourSpan = 10.0;
constexpr std::size_t kMaxCellLabels = 400;

// The floor of log-scale panels [rad]: below rounding-level differences that would fill them.
constexpr const char* kLogFloor = "1e-6";

std::string write_sweep_plots(const std::filesystem::path& dir, const std::string& scenario,
                              const std::string& param, const std::vector<SweepCurve>& curves,
                              const std::vector<std::string>& plants, const StopToken& stop,
                              const PlotFormats& formats) {
  if (curves.empty()) return "";
  std::vector<SweepCurve> drawn;
  if (curves.size() <= kMaxSweepCurves) {
    drawn = curves;
  } else {
    for (std::size_t i = 0; i < kMaxSweepCurves; ++i) {
      drawn.push_back(curves[i * (curves.size() - 1) / (kMaxSweepCurves - 1)]);
    }
  }
  const std::vector<std::pair<std::string, std::string>> channels{{"e_l", "e_{l} [m]"},
                                                                  {"e_theta", "e_{θ} [rad]"}};
  PlotScript gp(formats);
  gp << header(900, 1050) << "set key outside right top\n";
  // One y range per channel over every plant's curves.
  for (const auto& [name, label] : channels) {
    std::vector<std::string> files;
    for (const std::string& plant : plants) {
      for (const SweepCurve& curve : drawn) files.push_back(curve.folder + "/" + plant + ".csv");
    }
    gp << range_over("range_" + name, files, column(name));
  }
  for (const std::string& plant : plants) {
    std::string title = scenario;
    title += " on the " + plant + " plant: sweep of ";
    title += param;
    if (drawn.size() < curves.size()) {
      title +=
          " (" + std::to_string(drawn.size()) + " of " + std::to_string(curves.size()) + " values)";
    }
    gp.output("sweep_" + plant);
    gp << "set multiplot layout 3,1 title " << literal(title) << "\n";
    const auto curves_of = [&](const std::string& values) {
      for (std::size_t i = 0; i < drawn.size(); ++i) {
        gp << (i ? ", \\\n     " : "") << gnuplot_quote(drawn[i].folder + "/" + plant + ".csv")
           << " skip 1 using " << column("t") << ":" << values << " with lines lw 1.5 lc rgb '"
           << sequential_colour(i, drawn.size()) << "' title " << literal(drawn[i].label);
      }
      // One legend, beside the first panel.
      gp << "\nunset key\n";
    };
    for (const auto& [name, label] : channels) {
      gp << "set xlabel 't [s]'\nset ylabel " << gnuplot_quote(label) << "\nset yrange [range_"
         << name << "_lo:range_" << name << "_hi]\nplot ";
      curves_of(std::to_string(column(name)));
    }
    // |e_theta| on a log scale: the small effects (a held step's alternation, the corners'
    // sampling errors) that a linear axis sized for the start-up transient hides.
    gp << "set ylabel '|e_{θ}| [rad], log scale'\nset logscale y\nset format y '10^{%T}'\n"
       << "set yrange [" << kLogFloor << ":*]\nplot ";
    const std::string magnitude = "abs(column(" + std::to_string(column("e_theta")) + "))";
    std::string floored = "(";
    floored.append(magnitude).append(" > ").append(kLogFloor).append(" ? ").append(magnitude);
    floored.append(" : ").append(kLogFloor).append(")");
    curves_of(floored);
    gp << "unset logscale y\nset format y '% h'\nunset multiplot\nset yrange [*:*]\n"
       << "set key outside right top\n";
  }
  return run_gnuplot(dir, "sweep_plots.gp", gp, stop);
}

std::string write_compare_plots(const std::filesystem::path& dir, const std::string& scenario,
                                const std::vector<std::string>& controllers,
                                const std::vector<std::string>& plants, const StopToken& stop,
                                const PlotFormats& formats) {
  if (controllers.empty()) return "";
  PlotScript gp(formats);
  gp << header(900, 700) << "set key outside right top\n";
  const auto file = [&](std::size_t i, const std::string& plant) {
    return controllers[i] + "/" + plant + ".csv";
  };
  const auto csv = [&](std::size_t i, const std::string& plant) {
    return gnuplot_quote(file(i, plant));
  };
  const auto curves = [&](const std::string& plant, const std::string& x, const std::string& y) {
    for (std::size_t i = 0; i < controllers.size(); ++i) {
      gp << ", \\\n     " << csv(i, plant) << " skip 1 using " << column(x) << ":" << column(y)
         << " with lines lw 1.5 lc rgb '" << sequential_colour(i, controllers.size()) << "' title "
         << literal(controllers[i]);
    }
  };
  // Every plant's figure of a kind on one scale: the ranges over all of them.
  std::vector<std::string> all_files;
  for (const std::string& plant : plants) {
    for (std::size_t i = 0; i < controllers.size(); ++i) all_files.push_back(file(i, plant));
  }
  for (const char* name : {"x", "y", "x_ref", "y_ref", "cross_track", "omega_r", "omega_l"}) {
    gp << range_over(std::string("range_") + name, all_files, column(name));
  }
  gp << "path_x_lo = range_x_lo < range_x_ref_lo ? range_x_lo : range_x_ref_lo\n"
     << "path_x_hi = range_x_hi > range_x_ref_hi ? range_x_hi : range_x_ref_hi\n"
     << "path_y_lo = range_y_lo < range_y_ref_lo ? range_y_lo : range_y_ref_lo\n"
     << "path_y_hi = range_y_hi > range_y_ref_hi ? range_y_hi : range_y_ref_hi\n"
     << "wheel_lo = range_omega_r_lo < range_omega_l_lo ? range_omega_r_lo : range_omega_l_lo\n"
     << "wheel_hi = range_omega_r_hi > range_omega_l_hi ? range_omega_r_hi : range_omega_l_hi\n"
     << "track_hi = range_cross_track_hi > 1e-5 ? range_cross_track_hi : 1e-4\n";
  for (const std::string& plant : plants) {
    std::string on_plant = scenario;
    on_plant += " on the " + plant + " plant: ";
    gp.output("paths_" + plant);
    gp << "set title " << literal(on_plant + "x-y paths") << "\n"
       << "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\n"
       << "set xrange [path_x_lo:path_x_hi]\nset yrange [path_y_lo:path_y_hi]\n"
       << "plot " << csv(0, plant) << " skip 1 using " << column("x_ref") << ":" << column("y_ref")
       << " with lines lw 3 lc rgb '#bbbbbb' title 'reference'";
    curves(plant, "x", "y");
    gp << "\nset size noratio\nset xrange [*:*]\n";
    gp.output("cross_track_" + plant);
    gp << "set title " << literal(on_plant + "distance to the path") << "\n"
       << "set xlabel 't [s]'\nset ylabel 'cross-track error [m]'\nset logscale y\n"
       << "set yrange [1e-5:track_hi]\nset format y '10^{%T}'\nplot 1/0 notitle";
    curves(plant, "t", "cross_track");
    gp << "\nunset logscale y\nset yrange [*:*]\nset format y\n";
    gp.output("wheels_" + plant);
    gp << "set multiplot layout 2,1 title " << literal(on_plant + "wheel-speed targets")
       << "\nunset title\nset yrange [wheel_lo:wheel_hi]\n";
    for (const auto& [name, label] :
         {std::pair{std::string("omega_r"), std::string("right")}, {"omega_l", "left"}}) {
      gp << "set xlabel 't [s]'\nset ylabel " << gnuplot_quote(label + " wheel [rad/s]")
         << "\nplot 1/0 notitle";
      curves(plant, "t", name);
      gp << "\nunset key\n";
    }
    gp << "unset multiplot\nset yrange [*:*]\nset key outside right top\n";
  }
  return run_gnuplot(dir, "compare_plots.gp", gp, stop);
}

namespace {

// metric_vs_<key>.png: the metric against the one key's values, a line per plant. Its data
// file (name, contents) is added to `data`.
PlotScript metric_line_plot(const std::string& scenario, const MetricGrid& grid,
                            const PlotFormats& formats,
                            std::vector<std::pair<std::string, std::string>>& data) {
  const MetricGrid::Axis& axis = grid.axes.front();
  std::vector<double> xs(axis.values.size());
  bool numeric = true;
  for (std::size_t i = 0; i < xs.size(); ++i)
    numeric = numeric && parse_number(axis.values[i], xs[i]);
  std::vector<std::size_t> order(xs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (numeric) {
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return xs[a] < xs[b]; });
  } else {
    for (std::size_t i = 0; i < xs.size(); ++i) xs[i] = static_cast<double>(i);
  }
  std::string csv = "value";
  for (const std::string& plant : grid.plants) csv += "," + plant;
  csv += "\n";
  for (const std::size_t i : order) {
    csv += format_number(xs[i]);
    for (const auto& values : grid.values) csv += "," + data_cell(values[i]);
    csv += "\n";
  }
  const std::string name = "metric_vs_" + axis.key;
  data.emplace_back(name + ".csv", csv);
  PlotScript gp(formats);
  gp << header(800, 550);
  gp.output(name);
  gp << "set title " << literal(scenario + ": " + axis.key + " swept (circled: the smallest)")
     << "\nset xlabel " << literal(axis.key) << "\nset ylabel "
     << gnuplot_quote(metric_label(grid.metric, grid.unit)) << "\n";
  if (!numeric) gp << value_tics("x", axis.values);
  // Room at the ends, so that a circled best value at an end is drawn whole.
  gp << "set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08\n";
  // The best value of each plant, circled.
  for (std::size_t p = 0; p < grid.plants.size(); ++p) {
    const auto& values = grid.values[p];
    std::size_t best = values.size();
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (std::isfinite(values[i]) && (best == values.size() || values[i] < values[best])) best = i;
    }
    if (best == values.size()) continue;
    gp << "set object circle at first " << format_number(xs[best]) << ", first "
       << format_number(values[best]) << " size screen 0.015 fs empty border lc rgb '"
       << sequential_colour(p, grid.plants.size()) << "' lw 2 front\n";
  }
  gp << "plot ";
  for (std::size_t p = 0; p < grid.plants.size(); ++p) {
    gp << (p ? ", \\\n     " : "") << gnuplot_quote(name + ".csv") << " skip 1 using 1:" << p + 2
       << " with linespoints lw 2 pt 7 lc rgb '" << sequential_colour(p, grid.plants.size())
       << "' title " << literal(grid.plants[p]);
  }
  gp << "\nunset object\n";
  return gp;
}

// heatmap_<plant>.png: the metric over the two keys' values, one colour scale for all plants.
// Their data files (name, contents) are added to `data`.
PlotScript metric_heat_maps(const std::string& scenario, const MetricGrid& grid,
                            const PlotFormats& formats,
                            std::vector<std::pair<std::string, std::string>>& data) {
  const MetricGrid::Axis& rows = grid.axes[0];
  const MetricGrid::Axis& cols = grid.axes[1];
  double lo = INFINITY;
  double hi = -INFINITY;
  for (const auto& values : grid.values) {
    for (const double v : values) {
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  PlotScript gp(formats);
  gp << header(800, 650) << palette() << value_tics("x", cols.values)
     << value_tics("y", rows.values) << "set xlabel " << literal(cols.key) << "\nset ylabel "
     << literal(rows.key) << "\nset cblabel " << gnuplot_quote(metric_label(grid.metric, grid.unit))
     << "\nunset key\nset grid front\n"
     << "set xrange [-0.5:" << static_cast<double>(cols.values.size()) - 0.5
     << "]\nset yrange [-0.5:" << static_cast<double>(rows.values.size()) - 0.5 << "]\n";
  // Values over more than a decade (one outlier among small ones) on a log colour scale, so
  // that the rest do not all take one colour.
  const bool log_colours =
      std::isfinite(lo) && lo > 0.0 && formats.log_colours.value_or(hi > kLogColourSpan * lo);
  if (std::isfinite(lo)) {
    gp << "set cbrange [" << format_number(lo) << ":" << format_number(hi > lo ? hi : lo + 1e-9)
       << "]\n";
  }
  if (log_colours) gp << "set logscale cb\nset format cb '%g'\n";
  // Each cell's value written in it, in black or white as its colour is light or dark (the
  // palette's upper 55 % is light); at most kMaxCellLabels cells are labelled.
  const std::size_t cells = rows.values.size() * cols.values.size();
  const bool labelled = cells <= kMaxCellLabels;
  gp << "cell_shade(v) = "
     << (log_colours ? "(log(v) - log(cb_lo)) / (log(cb_hi) - log(cb_lo))"
                     : "(v - cb_lo) / (cb_hi - cb_lo)")
     << "\ncb_lo = " << format_number(std::isfinite(lo) ? lo : 0.0) << "\ncb_hi = "
     << format_number(std::isfinite(lo) && hi > lo ? hi : (std::isfinite(lo) ? lo + 1e-9 : 1.0))
     << "\n";
  for (std::size_t p = 0; p < grid.plants.size(); ++p) {
    std::string csv = "row,column,value\n";
    std::size_t best = cells;
    for (std::size_t r = 0; r < rows.values.size(); ++r) {
      for (std::size_t c = 0; c < cols.values.size(); ++c) {
        const double value = grid.values[p][r * cols.values.size() + c];
        csv += std::to_string(r) + "," + std::to_string(c) + "," + data_cell(value) + "\n";
        const std::size_t at = r * cols.values.size() + c;
        if (std::isfinite(value) && (best == cells || value < grid.values[p][best])) best = at;
      }
    }
    const std::string name = "heatmap_" + grid.plants[p];
    data.emplace_back(name + ".csv", csv);
    gp.output(name);
    gp << "set title "
       << literal(scenario + " on the " + grid.plants[p] + " plant" +
                  (best < cells ? " (boxed: the smallest)" : ""))
       << "\nunset object\n";
    if (best < cells) {
      const std::size_t r = best / cols.values.size();
      const std::size_t c = best % cols.values.size();
      gp << "set object rectangle from " << static_cast<double>(c) - 0.5 << ","
         << static_cast<double>(r) - 0.5 << " to " << static_cast<double>(c) + 0.5 << ","
         << static_cast<double>(r) + 0.5 << " front fs empty border lc rgb '#d91414' lw 3\n";
    }
    gp << "plot " << gnuplot_quote(name + ".csv") << " skip 1 using 2:1:3 with image";
    if (labelled) {
      gp << ", \\\n     " << gnuplot_quote(name + ".csv")
         << " skip 1 using 2:1:(sprintf('%.3g', $3)):(cell_shade($3) > 0.55 ? 0 : 0xffffff) "
            "with labels tc rgb variable notitle";
    }
    gp << "\n";
  }
  return gp;
}

}  // namespace

std::string write_metric_plots(const std::filesystem::path& dir, const std::string& scenario,
                               const MetricGrid& grid, const StopToken& stop,
                               const PlotFormats& formats) {
  if (grid.plants.empty() || grid.axes.empty() || grid.axes.size() > 2) return "";
  // The data files that the script plots: their names and contents.
  std::vector<std::pair<std::string, std::string>> data;
  const PlotScript script = grid.axes.size() == 1 ? metric_line_plot(scenario, grid, formats, data)
                                                  : metric_heat_maps(scenario, grid, formats, data);
  for (const auto& [name, csv] : data) write_file(dir / name, csv);
  return run_gnuplot(dir, "metric_plots.gp", script, stop);
}

}  // namespace wmr
