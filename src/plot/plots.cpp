#include "plot/plots.hpp"

#include <algorithm>
#include <sstream>

#include "core/format.hpp"
#include "io/log_csv.hpp"
#include "io/output_dir.hpp"
#include "io/process.hpp"
#include "scenario/load.hpp"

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

std::string gains(const Scenario& s) { return describe_controller(s.controller); }

std::string header(int width, int height) {
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << width << "," << height << " font 'Sans,10'\n"
     << "set datafile separator ','\n"
     << "set grid\n"
     << "set key top right box opaque\n";
  return gp.str();
}

// Runs gnuplot on `script` in `dir`; returns "" or why it did not draw.
std::string run_gnuplot(const std::filesystem::path& dir, const std::string& script_name,
                        const std::string& script) {
  if (!find_program("gnuplot")) return "gnuplot is not installed; no plots";
  write_file(dir / script_name, script);
  const std::filesystem::path log = dir / (script_name + ".log");
  const int status = run_program({"gnuplot", script_name}, dir, log);
  if (status != 0) return "gnuplot failed (see " + log.string() + "); no plots";
  std::error_code ec;
  std::filesystem::remove(log, ec);
  return "";
}

}  // namespace

std::string write_run_plots(const std::filesystem::path& dir, const Scenario& scenario,
                            const std::vector<std::string>& plants) {
  if (plants.empty()) return "";
  // The physics robot is the solid one; the ideal one is its ghost when both ran.
  const bool both = plants.size() == 2;
  const std::string robot = both ? plants[1] : plants[0];
  std::ostringstream gp;
  gp << header(800, 600);
  gp << "set output 'paths.png'\n"
     << "set title '" << scenario.name << ": x-y paths, " << gains(scenario) << "' noenhanced\n"
     << "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\n"
     << "plot '" << plants[0] << ".csv' skip 1 using " << column("x_ref") << ":" << column("y_ref")
     << " with lines lw 2 lc rgb '" << kReferenceColour << "' title 'reference', \\\n"
     << "     '" << robot << ".csv' skip 1 using " << column("x") << ":" << column("y")
     << " with lines lw 2 lc rgb '" << kRobotColour << "' title '" << robot << "'";
  if (both) {
    gp << ", \\\n     '" << plants[0] << ".csv' skip 1 using " << column("x") << ":" << column("y")
       << " with lines lw 2 dt 2 lc rgb '" << kGhostColour << "' title '" << plants[0]
       << " (ghost)'";
  }
  gp << "\nset size noratio\nunset title\n";
  gp << "set terminal pngcairo size 800,700 font 'Sans,10'\nset output 'errors.png'\n"
     << "set multiplot layout 2,1 title '" << scenario.name << ": tracking errors, "
     << gains(scenario) << "' noenhanced\n";
  for (const auto& [name, label] :
       {std::pair{std::string("e_l"), std::string("e_l [m]")}, {"e_theta", "e_theta [rad]"}}) {
    gp << "set xlabel 't [s]'\nset ylabel '" << label << "' noenhanced\nplot ";
    for (std::size_t i = 0; i < plants.size(); ++i) {
      const bool ghost = both && i == 0;
      gp << (i ? ", \\\n     " : "") << "'" << plants[i] << ".csv' skip 1 using " << column("t")
         << ":" << column(name) << " with lines lw 2 " << (ghost ? "dt 2 " : "") << "lc rgb '"
         << (ghost ? kGhostColour : kRobotColour) << "' title '" << plants[i] << "'";
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  return run_gnuplot(dir, "plots.gp", gp.str());
}

std::string write_sweep_plots(const std::filesystem::path& dir, const Scenario& base,
                              const std::string& param, const std::vector<SweepCurve>& curves,
                              const std::vector<std::string>& plants) {
  if (curves.empty()) return "";
  std::vector<SweepCurve> shown;
  if (curves.size() <= kMaxSweepCurves) {
    shown = curves;
  } else {
    for (std::size_t i = 0; i < kMaxSweepCurves; ++i) {
      shown.push_back(curves[i * (curves.size() - 1) / (kMaxSweepCurves - 1)]);
    }
  }
  const std::string leaf = leaf_key(param);
  std::ostringstream gp;
  gp << header(900, 750) << "set key outside right top\n";
  for (const std::string& plant : plants) {
    gp << "set output 'sweep_" << plant << ".png'\n"
       << "set multiplot layout 2,1 title '" << base.name << " on the " << plant
       << " plant: sweep of " << param;
    if (shown.size() < curves.size())
      gp << " (" << shown.size() << " of " << curves.size() << " values)";
    gp << "' noenhanced\n";
    for (const auto& [name, label] :
         {std::pair{std::string("e_l"), std::string("e_l [m]")}, {"e_theta", "e_theta [rad]"}}) {
      gp << "set xlabel 't [s]'\nset ylabel '" << label << "' noenhanced\nplot ";
      for (std::size_t i = 0; i < shown.size(); ++i) {
        gp << (i ? ", \\\n     " : "") << "'" << shown[i].folder << "/" << plant
           << ".csv' skip 1 using " << column("t") << ":" << column(name)
           << " with lines lw 1.5 lc " << i + 1 << " title '" << leaf << " = " << shown[i].value
           << "' noenhanced";
      }
      gp << "\n";
    }
    gp << "unset multiplot\n";
  }
  return run_gnuplot(dir, "sweep_plots.gp", gp.str());
}

std::string write_compare_plots(const std::filesystem::path& dir, const Scenario& base,
                                const std::vector<std::string>& controllers,
                                const std::vector<std::string>& plants) {
  if (controllers.empty()) return "";
  std::ostringstream gp;
  gp << header(900, 700) << "set key outside right top\n";
  const auto curves = [&](const std::string& plant, const std::string& x, const std::string& y) {
    for (std::size_t i = 0; i < controllers.size(); ++i) {
      gp << ", \\\n     '" << controllers[i] << "/" << plant << ".csv' skip 1 using " << column(x)
         << ":" << column(y) << " with lines lw 1.5 lc " << i + 1 << " title '" << controllers[i]
         << "' noenhanced";
    }
  };
  for (const std::string& plant : plants) {
    gp << "set output 'paths_" << plant << ".png'\n"
       << "set title '" << base.name << " on the " << plant << " plant: x-y paths' noenhanced\n"
       << "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\n"
       << "plot '" << controllers[0] << "/" << plant << ".csv' skip 1 using " << column("x_ref")
       << ":" << column("y_ref") << " with lines lw 3 lc rgb '#bbbbbb' title 'reference'";
    curves(plant, "x", "y");
    gp << "\nset size noratio\n";
    gp << "set output 'cross_track_" << plant << ".png'\n"
       << "set title '" << base.name << " on the " << plant
       << " plant: distance to the path' noenhanced\n"
       << "set xlabel 't [s]'\nset ylabel 'cross-track error [m]'\nset logscale y\n"
       << "set yrange [1e-5:*]\nset format y '%g'\nplot 1/0 notitle";
    curves(plant, "t", "cross_track");
    gp << "\nunset logscale y\nset yrange [*:*]\nset format y\n";
    gp << "set output 'wheels_" << plant << ".png'\n"
       << "set multiplot layout 2,1 title '" << base.name << " on the " << plant
       << " plant: wheel-speed targets' noenhanced\nunset title\n";
    for (const auto& [name, label] :
         {std::pair{std::string("omega_r"), std::string("right")}, {"omega_l", "left"}}) {
      gp << "set xlabel 't [s]'\nset ylabel '" << label << " wheel [rad/s]'\nplot 1/0 notitle";
      curves(plant, "t", name);
      gp << "\n";
    }
    gp << "unset multiplot\n";
  }
  return run_gnuplot(dir, "compare_plots.gp", gp.str());
}

}  // namespace wmr
