#include "plot/plots.hpp"

#include <algorithm>
#include <sstream>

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
constexpr const char* kGhostColour = "#9a4dcc";
constexpr std::size_t kMaxSweepCurves = 12;

// gnuplot's 1-based column of a common log column.
int column(const std::string& name) {
  const auto& columns = common_log_columns();
  return static_cast<int>(std::find(columns.begin(), columns.end(), name) - columns.begin()) + 1;
}

std::string header(int width, int height) {
  std::ostringstream gp;
  gp << "set terminal pngcairo noenhanced size " << width << "," << height << " font 'Sans,10'\n"
     << "set datafile separator ','\n"
     << "set grid\n"
     << "set key top right box opaque\n";
  return gp.str();
}

// Runs gnuplot on `script` in `dir`; returns "" or why it did not draw.
std::string run_gnuplot(const std::filesystem::path& dir, const std::string& script_name,
                        const std::string& script, const StopToken& stop) {
  if (!find_program("gnuplot")) return "gnuplot is not installed; no plots";
  write_file(dir / script_name, script);
  const std::string log_name = script_name + ".log";
  const int status = run_program({"gnuplot", script_name}, dir, dir / log_name, stop);
  // Ctrl-C reaches gnuplot too; its death is then the interrupt, not a plotting failure.
  stop.throw_if_stopped();
  if (status != 0) return "gnuplot failed (see " + log_name + " in the output folder); no plots";
  std::error_code ec;
  std::filesystem::remove(dir / log_name, ec);
  return "";
}

}  // namespace

std::string write_run_plots(const std::filesystem::path& dir, const PlotTitle& title,
                            const std::vector<std::string>& plants, const StopToken& stop) {
  if (plants.empty()) return "";
  // The physics robot is the solid one; the ideal one is its ghost when both ran.
  const bool both = plants.size() == 2;
  const std::string robot = both ? plants[1] : plants[0];
  const auto csv = [](const std::string& plant) { return gnuplot_quote(plant + ".csv"); };
  std::ostringstream gp;
  gp << header(800, 600);
  gp << "set output 'paths.png'\n"
     << "set title " << gnuplot_quote(title.scenario + ": x-y paths, " + title.controller) << "\n"
     << "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\n"
     << "plot " << csv(plants[0]) << " skip 1 using " << column("x_ref") << ":" << column("y_ref")
     << " with lines lw 2 lc rgb '" << kReferenceColour << "' title 'reference', \\\n"
     << "     " << csv(robot) << " skip 1 using " << column("x") << ":" << column("y")
     << " with lines lw 2 lc rgb '" << kRobotColour << "' title " << gnuplot_quote(robot);
  if (both) {
    gp << ", \\\n     " << csv(plants[0]) << " skip 1 using " << column("x") << ":" << column("y")
       << " with lines lw 2 dt 2 lc rgb '" << kGhostColour << "' title "
       << gnuplot_quote(plants[0] + " (ghost)");
  }
  gp << "\nset size noratio\nunset title\n";
  gp << "set terminal pngcairo noenhanced size 800,700 font 'Sans,10'\nset output 'errors.png'\n"
     << "set multiplot layout 2,1 title "
     << gnuplot_quote(title.scenario + ": tracking errors, " + title.controller) << "\n";
  for (const auto& [name, label] :
       {std::pair{std::string("e_l"), std::string("e_l [m]")}, {"e_theta", "e_theta [rad]"}}) {
    gp << "set xlabel 't [s]'\nset ylabel " << gnuplot_quote(label) << "\nplot ";
    for (std::size_t i = 0; i < plants.size(); ++i) {
      const bool ghost = both && i == 0;
      gp << (i ? ", \\\n     " : "") << csv(plants[i]) << " skip 1 using " << column("t") << ":"
         << column(name) << " with lines lw 2 " << (ghost ? "dt 2 " : "") << "lc rgb '"
         << (ghost ? kGhostColour : kRobotColour) << "' title " << gnuplot_quote(plants[i]);
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  return run_gnuplot(dir, "plots.gp", gp.str(), stop);
}

std::string write_sweep_plots(const std::filesystem::path& dir, const std::string& scenario,
                              const std::string& param, const std::vector<SweepCurve>& curves,
                              const std::vector<std::string>& plants, const StopToken& stop) {
  if (curves.empty()) return "";
  std::vector<SweepCurve> drawn;
  if (curves.size() <= kMaxSweepCurves) {
    drawn = curves;
  } else {
    for (std::size_t i = 0; i < kMaxSweepCurves; ++i) {
      drawn.push_back(curves[i * (curves.size() - 1) / (kMaxSweepCurves - 1)]);
    }
  }
  const std::string leaf = leaf_key(param);
  std::ostringstream gp;
  gp << header(900, 750) << "set key outside right top\n";
  for (const std::string& plant : plants) {
    std::string title = scenario;
    title += " on the " + plant + " plant: sweep of ";
    title += param;
    if (drawn.size() < curves.size()) {
      title +=
          " (" + std::to_string(drawn.size()) + " of " + std::to_string(curves.size()) + " values)";
    }
    gp << "set output " << gnuplot_quote("sweep_" + plant + ".png") << "\n"
       << "set multiplot layout 2,1 title " << gnuplot_quote(title) << "\n";
    for (const auto& [name, label] :
         {std::pair{std::string("e_l"), std::string("e_l [m]")}, {"e_theta", "e_theta [rad]"}}) {
      gp << "set xlabel 't [s]'\nset ylabel " << gnuplot_quote(label) << "\nplot ";
      for (std::size_t i = 0; i < drawn.size(); ++i) {
        gp << (i ? ", \\\n     " : "") << gnuplot_quote(drawn[i].folder + "/" + plant + ".csv")
           << " skip 1 using " << column("t") << ":" << column(name) << " with lines lw 1.5 lc "
           << i + 1 << " title " << gnuplot_quote(leaf + " = " + drawn[i].value);
      }
      gp << "\n";
    }
    gp << "unset multiplot\n";
  }
  return run_gnuplot(dir, "sweep_plots.gp", gp.str(), stop);
}

std::string write_compare_plots(const std::filesystem::path& dir, const std::string& scenario,
                                const std::vector<std::string>& controllers,
                                const std::vector<std::string>& plants, const StopToken& stop) {
  if (controllers.empty()) return "";
  std::ostringstream gp;
  gp << header(900, 700) << "set key outside right top\n";
  const auto csv = [&](std::size_t i, const std::string& plant) {
    return gnuplot_quote(controllers[i] + "/" + plant + ".csv");
  };
  const auto curves = [&](const std::string& plant, const std::string& x, const std::string& y) {
    for (std::size_t i = 0; i < controllers.size(); ++i) {
      gp << ", \\\n     " << csv(i, plant) << " skip 1 using " << column(x) << ":" << column(y)
         << " with lines lw 1.5 lc " << i + 1 << " title " << gnuplot_quote(controllers[i]);
    }
  };
  for (const std::string& plant : plants) {
    std::string on_plant = scenario;
    on_plant += " on the " + plant + " plant: ";
    gp << "set output " << gnuplot_quote("paths_" + plant + ".png") << "\n"
       << "set title " << gnuplot_quote(on_plant + "x-y paths") << "\n"
       << "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\n"
       << "plot " << csv(0, plant) << " skip 1 using " << column("x_ref") << ":" << column("y_ref")
       << " with lines lw 3 lc rgb '#bbbbbb' title 'reference'";
    curves(plant, "x", "y");
    gp << "\nset size noratio\n";
    gp << "set output " << gnuplot_quote("cross_track_" + plant + ".png") << "\n"
       << "set title " << gnuplot_quote(on_plant + "distance to the path") << "\n"
       << "set xlabel 't [s]'\nset ylabel 'cross-track error [m]'\nset logscale y\n"
       << "set yrange [1e-5:*]\nset format y '%g'\nplot 1/0 notitle";
    curves(plant, "t", "cross_track");
    gp << "\nunset logscale y\nset yrange [*:*]\nset format y\n";
    gp << "set output " << gnuplot_quote("wheels_" + plant + ".png") << "\n"
       << "set multiplot layout 2,1 title " << gnuplot_quote(on_plant + "wheel-speed targets")
       << "\nunset title\n";
    for (const auto& [name, label] :
         {std::pair{std::string("omega_r"), std::string("right")}, {"omega_l", "left"}}) {
      gp << "set xlabel 't [s]'\nset ylabel " << gnuplot_quote(label + " wheel [rad/s]")
         << "\nplot 1/0 notitle";
      curves(plant, "t", name);
      gp << "\n";
    }
    gp << "unset multiplot\n";
  }
  return run_gnuplot(dir, "compare_plots.gp", gp.str(), stop);
}

}  // namespace wmr
