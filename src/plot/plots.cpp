#include "plot/plots.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string_view>
#include <utility>

#include "core/format.hpp"
#include "core/text.hpp"
#include "output/log_csv.hpp"
#include "output/output_dir.hpp"
#include "plant/registry.hpp"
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

// gnuplot's "lw W " for plant `i` of `count`: the ghost `ghost_width` wide, and each solid
// plant drawn before another a step wider than it, so that where plants coincide (engines a
// millimetre apart) each one's colour still shows as a band beside the next, as their trails
// do in frames.
std::string plant_line_width(std::size_t i, std::size_t count, bool ghost, double ghost_width) {
  constexpr double kLastWidth = 1.5;
  constexpr double kStep = 1.0;
  return "lw " +
         format_number(ghost ? ghost_width
                             : kLastWidth + kStep * static_cast<double>(count - 1 - i)) +
         " ";
}

// "#rrggbb" of `r`, `g`, `b` in [0, 255], each rounded to the nearest whole value.
std::string hex_colour(double r, double g, double b) {
  std::string colour = "#";
  constexpr const char* kHex = "0123456789abcdef";
  for (const double channel : {r, g, b}) {
    const int byte = static_cast<int>(std::lround(std::clamp(channel, 0.0, 255.0)));
    colour += kHex[byte / 16];
    colour += kHex[byte % 16];
  }
  return colour;
}

// The colour of `plant`'s robot and trail in frames (src/plant/<name>/plant.cmake), or "" for
// a plant that declares none.
std::string declared_colour(const std::string& plant) {
  const PlantDeclaration* declared = find_plant_declaration(plant);
  if (!declared) return "";
  return hex_colour(255.0 * declared->colour[0], 255.0 * declared->colour[1],
                    255.0 * declared->colour[2]);
}

// The viridis colour at `shade` in [0, 1], interpolated linearly.
std::string viridis(double shade) {
  const double at = std::clamp(shade, 0.0, 1.0) * static_cast<double>(kViridis.size() - 1);
  const auto low = std::min(static_cast<std::size_t>(at), kViridis.size() - 2);
  const double share = at - static_cast<double>(low);
  const auto channel = [&](std::size_t c) {  // [0, 255]
    return (1 - share) * kViridis[low][c] + share * kViridis[low + 1][c];
  };
  return hex_colour(channel(0), channel(1), channel(2));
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
void gap_plots(FigureScript& gp, const PlotTitle& title, const std::vector<std::string>& plants) {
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
void lag_plots(FigureScript& gp, const PlotTitle& title, const std::vector<std::string>& plants,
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
         << column("t") << ":(" << values << ") with lines "
         << plant_line_width(i, plants.size(), ghost, 4.0) << "lc rgb '"
         << (ghost ? kGhostColour : solid_colour(i)) << "' title " << literal(plants[i]);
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

// gnuplot lines that set `name` to the round step nearest `raw` (a gnuplot expression): 1, 2 or
// 5 times a power of ten, or the next power.
std::string round_step(const std::string& name, const std::string& raw) {
  return name + "_raw = " + raw + "\n" + name + "_power = 10 ** floor(log10(" + name + "_raw))\n" +
         name + "_mantissa = " + name + "_raw / " + name + "_power\n" + name + " = " + name +
         "_power * (" + name + "_mantissa < 1.5 ? 1 : " + name + "_mantissa < 3.5 ? 2 : " + name +
         "_mantissa < 7.5 ? 5 : 10)\n";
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
     << round_step("tick", "span > 0 ? span / 6 : 1") << "set xtics tick\nset ytics tick\n";
  return gp.str();
}

// gnuplot lines that find where two of `plants` are farthest apart: zoom_gap [m] and zoom_t [s]
// (the time), zoom_x and zoom_y (the plants' mean position then [m]), from the comparison CSVs.
std::string largest_gap(const std::vector<std::string>& plants) {
  std::ostringstream gp;
  gp << "zoom_gap = -1\nzoom_row = 0\nzoom_file = ''\n";
  for (const auto& [file, label] : gap_files(plants)) {
    gp << "undefine STATS_*\nstats " << gnuplot_quote(file) << " skip 1 using 2 nooutput\n"
       << "if (exists(\"STATS_max\") && STATS_max > zoom_gap) { zoom_gap = STATS_max; "
          "zoom_row = int(STATS_index_max); zoom_file = "
       << gnuplot_quote(file) << " }\n";
  }
  // The rows of the plants' logs are the comparison's (one per controller step), but a plant
  // whose run stopped early has fewer: each stats is guarded, and the mean is over the plants
  // that have the row.
  gp << "zoom_t = 0\nif (strlen(zoom_file) > 0) {\n  undefine STATS_*\n  stats zoom_file skip 1 "
        "every ::zoom_row::zoom_row using 1 nooutput\n  if (exists(\"STATS_mean\")) { zoom_t = "
        "STATS_mean }\n}\n"
     << "zoom_sum_x = 0\nzoom_sum_y = 0\nzoom_count = 0\n";
  for (const std::string& plant : plants) {
    // One column at a time: two would make stats fit a line through a single point, and warn.
    const std::string at_row =
        "stats " + gnuplot_quote(plant + ".csv") + " skip 1 every ::zoom_row::zoom_row using ";
    gp << "undefine STATS_*\n"
       << at_row << column("x") << " nooutput\n"
       << "if (exists(\"STATS_mean\")) {\n  zoom_sum_x = zoom_sum_x + STATS_mean\n  " << at_row
       << column("y") << " nooutput\n  zoom_sum_y = zoom_sum_y + STATS_mean\n"
       << "  zoom_count = zoom_count + 1\n}\n";
  }
  gp << "zoom_x = zoom_count > 0 ? zoom_sum_x / zoom_count : 0\n"
     << "zoom_y = zoom_count > 0 ? zoom_sum_y / zoom_count : 0\n";
  return gp.str();
}

// paths.png: the reference, each plant's path, the start, the end and the corners. With two or
// more plants, whose paths lie on one another at the scale of the whole path, an inset beside
// the plot zooms on where two of them are farthest apart (marked by a box on the plot).
template <class Colour>
void paths_plot(FigureScript& gp, const PlotTitle& title, const std::vector<std::string>& plants,
                const Colour& solid_colour) {
  const bool ghosted = plants.size() >= 2;
  const std::string& last = plants.back();
  const auto csv = [](const std::string& plant) { return gnuplot_quote(plant + ".csv"); };
  const int x = column("x");
  const int y = column("y");
  std::ostringstream curves;
  curves << csv(plants[0]) << " skip 1 using " << column("x_ref") << ":" << column("y_ref")
         << " with lines lw 2 lc rgb '" << kReferenceColour << "' title 'reference'";
  for (std::size_t i = 0; i < plants.size(); ++i) {
    const bool ghost = ghosted && i == 0;
    curves << ", \\\n     " << csv(plants[i]) << " skip 1 using " << x << ":" << y << " with lines "
           << plant_line_width(i, plants.size(), ghost, 6.0) << "lc rgb '"
           << (ghost ? kGhostColour : solid_colour(i)) << "' title "
           << literal(ghost ? plants[i] + " (ghost)" : plants[i]);
  }
  // In the inset, where each plant and the reference are at the time of the largest gap (each
  // later plant a smaller dot, so that coinciding ones all show): most
  // of a corner's gap is a lag along the path, which the paths alone do not show.
  std::ostringstream at_gap;
  at_gap << curves.str() << ", \\\n     " << csv(plants[0])
         << " skip 1 every ::zoom_row::zoom_row using " << column("x_ref") << ":" << column("y_ref")
         << " with points pt 6 ps 2 lw 2 lc rgb '" << kReferenceColour << "' notitle";
  for (std::size_t i = 0; i < plants.size(); ++i) {
    const bool ghost = ghosted && i == 0;
    at_gap << ", \\\n     " << csv(plants[i]) << " skip 1 every ::zoom_row::zoom_row using " << x
           << ":" << y << " with points pt 7 ps "
           << format_number(ghost ? 2.2 : std::max(0.6, 1.8 - 0.5 * static_cast<double>(i - 1)))
           << " lc rgb '" << (ghost ? kGhostColour : solid_colour(i)) << "' notitle";
  }
  curves << ", \\\n     " << csv(last) << " skip 1 using ($0 == 0 ? column(" << x
         << ") : 1/0):" << y << " with points pt 7 ps 1.5 lc rgb '" << kMarkColour
         << "' title 'start'"
         << ", \\\n     " << csv(last) << " skip 1 using ($0 == end_row ? column(" << x
         << ") : 1/0):" << y << " with points pt 5 ps 1.5 lc rgb '" << kMarkColour
         << "' title 'end'";
  if (!title.corner_times.empty()) {
    curves << ", \\\n     " << csv(plants[0]) << " skip 1 using (("
           << near_a_corner(title.corner_times) << ") ? column(" << column("x_ref")
           << ") : 1/0):" << column("y_ref") << " with points pt 4 ps 1.5 lw 2 lc rgb '"
           << kReferenceColour << "' title 'corners (reference)'";
  }
  gp.output("paths");
  gp << "set key outside right top\n"
     << "set title " << literal(title.scenario + ": x-y paths, " + title.controller) << "\n"
     << "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\n";
  if (!ghosted) {
    gp << "plot " << curves.str() << "\n";
    return;
  }
  // The inset shows a square kZoomSpan times the gap across (at least kZoomFloor [m]), so that
  // the gap is a visible share of it.
  constexpr double kZoomSpan = 6.0;
  constexpr double kZoomFloor = 0.1;
  gp << largest_gap(plants) << "zoom_half = (zoom_gap * " << kZoomSpan << " > " << kZoomFloor
     << " ? zoom_gap * " << kZoomSpan << " : " << kZoomFloor << ") / 2\n"
     << "set object 1 rect from zoom_x - zoom_half, zoom_y - zoom_half to zoom_x + zoom_half, "
        "zoom_y + zoom_half fs empty border lc rgb '#000000' lw 1 front\n"
     << "set multiplot\nset rmargin at screen 0.71\nplot " << curves.str() << "\n"
     << "unset object 1\nunset title\nunset key\nunset xlabel\nunset ylabel\n"
     << "set rmargin\nset origin 0.72, 0.04\nset size 0.27, 0.5\nset size ratio -1\n"
     << "set xrange [zoom_x - zoom_half : zoom_x + zoom_half]\n"
     << "set yrange [zoom_y - zoom_half : zoom_y + zoom_half]\n"
     // About three ticks across, at a round step.
     << round_step("zoom_tick", "zoom_half * 2 / 3") << "set xtics zoom_tick\nset ytics zoom_tick\n"
     << "set label 1 sprintf(\"largest gap %.0f mm, at t = %.1f s\\ndots: each plant then; "
        "circle: r(t)\", 1000 * zoom_gap, zoom_t) at graph 0.5, graph 1.17 center\n"
     << "plot " << at_gap.str() << "\n"
     << "unset label 1\nunset multiplot\nset origin 0, 0\nset size 1, 1\n"
     << "set xrange [*:*]\nset yrange [*:*]\nset key\n";
}

}  // namespace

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
  // Beside others, each plant in its colour in frames (its plant.cmake), so that a plot and a
  // frame of one run agree (Bullet blue, MuJoCo green); a plant without one, and a run of one
  // plant, as before.
  const auto solid_colour = [&](std::size_t i) {
    if (plants.size() >= 2) {
      if (std::string declared = declared_colour(plants[i]); !declared.empty()) {
        return declared;
      }
    }
    return plants.size() <= 2 ? std::string(kRobotColour)
                              : sequential_colour(i - 1, plants.size() - 1);
  };
  const std::string& last = plants.back();
  const auto csv = [](const std::string& plant) { return gnuplot_quote(plant + ".csv"); };
  FigureScript gp(formats);
  gp << header(900, 600);
  // The last plant's log: its step, for the corner marks, and its last row, for the end mark.
  gp << "stats " << csv(last) << " skip 1 using " << column("t") << " nooutput\n"
     << "run_dt = STATS_records > 1 ? (STATS_max - STATS_min) / (STATS_records - 1) : 1\n"
     << "end_row = STATS_records - 1\n";
  gp << equal_ticks_over_the_reference(csv(plants[0]));
  paths_plot(gp, title, plants, solid_colour);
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
         << column(name) << " with lines " << plant_line_width(i, plants.size(), ghost, 4.0)
         << "lc rgb '" << colour << "' title " << literal(plants[i]);
    }
    gp << "\nunset key\n";
  }
  gp << "unset multiplot\nset key inside top right box opaque\n";
  lag_plots(gp, title, plants, solid_colour);
  if (plants.size() >= 2) gap_plots(gp, title, plants);
  gp << "unset arrow\n";
  return run_figure_script(dir, "plots.gp", gp, stop);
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
  FigureScript gp(formats);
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
  return run_figure_script(dir, "sweep_plots.gp", gp, stop);
}

std::string write_compare_plots(const std::filesystem::path& dir, const std::string& scenario,
                                const std::vector<std::string>& controllers,
                                const std::vector<std::string>& plants, const StopToken& stop,
                                const PlotFormats& formats) {
  if (controllers.empty()) return "";
  FigureScript gp(formats);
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
  return run_figure_script(dir, "compare_plots.gp", gp, stop);
}

namespace {

// metric_vs_<key>.png: the metric against the one key's values, a line per plant. Its data
// file (name, contents) is added to `data`.
FigureScript metric_line_plot(const std::string& scenario, const MetricGrid& grid,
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
  FigureScript gp(formats);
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
FigureScript metric_heat_maps(const std::string& scenario, const MetricGrid& grid,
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
  FigureScript gp(formats);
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
  // The colour scale's ends, in the script for the cells' label colours too (a scale without
  // values still gets ends, for cell_shade to be defined).
  const double cb_lo = std::isfinite(lo) ? lo : 0.0;
  const double cb_hi = !std::isfinite(lo) ? 1.0 : hi > lo ? hi : lo + 1e-9;
  if (std::isfinite(lo)) {
    gp << "set cbrange [" << format_number(cb_lo) << ":" << format_number(cb_hi) << "]\n";
  }
  if (log_colours) gp << "set logscale cb\nset format cb '%g'\n";
  // Each cell's value written in it, in black or white as its colour is light or dark (the
  // palette's upper 55 % is light); at most kMaxCellLabels cells are labelled.
  const std::size_t cells = rows.values.size() * cols.values.size();
  const bool labelled = cells <= kMaxCellLabels;
  gp << "cell_shade(v) = "
     << (log_colours ? "(log(v) - log(cb_lo)) / (log(cb_hi) - log(cb_lo))"
                     : "(v - cb_lo) / (cb_hi - cb_lo)")
     << "\ncb_lo = " << format_number(cb_lo) << "\ncb_hi = " << format_number(cb_hi) << "\n";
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
  const FigureScript script = grid.axes.size() == 1
                                  ? metric_line_plot(scenario, grid, formats, data)
                                  : metric_heat_maps(scenario, grid, formats, data);
  for (const auto& [name, csv] : data) write_file(dir / name, csv);
  return run_figure_script(dir, "metric_plots.gp", script, stop);
}

}  // namespace wmr
