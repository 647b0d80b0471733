#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/stop.hpp"

namespace wmr {

/// One curve set of a sweep's overlay plots: the value and the folder of its run.
struct SweepCurve {
  std::string value;
  std::string folder;
};

/// What a run's plot titles say: the scenario's name and its controller with its gains.
struct PlotTitle {
  std::string scenario;
  std::string controller;
};

/// Plots are drawn by gnuplot (pngcairo) from a script written next to the CSVs, so that a
/// user can edit and rerun it. Each returns an empty string on success, or why no plot was
/// made (gnuplot missing or failing); plots never fail a run. A raised `stop` (Ctrl-C, which
/// also reaches gnuplot) throws Interrupted instead.

/// `paths.png` (reference red, the solid robot blue, the ghost dashed) and `errors.png`
/// (e_l and e_theta over time, one curve per plant) in `dir`, from its `<plant>.csv` files.
std::string write_run_plots(const std::filesystem::path& dir, const PlotTitle& title,
                            const std::vector<std::string>& plants, const StopToken& stop = {});

/// `sweep_<plant>.png` per plant in `dir`: e_l(t) and e_theta(t), one curve per value (at most
/// 12, evenly chosen), with a legend, in the style of the paper's Fig. 7 and 8.
std::string write_sweep_plots(const std::filesystem::path& dir, const std::string& scenario,
                              const std::string& param, const std::vector<SweepCurve>& curves,
                              const std::vector<std::string>& plants, const StopToken& stop = {});

/// Overlays of a comparison in `dir`, per plant: `paths_<plant>.png` (x-y paths and the
/// reference), `cross_track_<plant>.png` and `wheels_<plant>.png` (both wheel speeds over
/// time), one curve per controller, from `<controller>/<plant>.csv`.
std::string write_compare_plots(const std::filesystem::path& dir, const std::string& scenario,
                                const std::vector<std::string>& controllers,
                                const std::vector<std::string>& plants, const StopToken& stop = {});

}  // namespace wmr
