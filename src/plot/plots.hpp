#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/stop.hpp"
#include "plot/figure_script.hpp"

namespace wmr {

/// One curve set of a sweep's overlay plots: its legend ("k_theta = -35") and the folder of
/// its run.
struct SweepCurve {
  std::string label;
  std::string folder;
};

/// What a run's plot titles say: the scenario's name and its controller with its gains; and
/// the times [s] of the reference's corners, marked on the plots.
struct PlotTitle {
  std::string scenario;
  std::string controller;
  std::vector<double> corner_times;
};

/// The colour "#rrggbb" of curve `index` of `count`: a sequential map from dark blue through
/// green to light green (viridis without its palest fifth), so that any number of curves get
/// distinct colours in the order of their values.
std::string sequential_colour(std::size_t index, std::size_t count);

/// A sweep's metric over the product of its axes, per plant, for write_metric_plots.
struct MetricGrid {
  std::string metric;  // a RunMetrics field, e.g. "rms_cross_track_settled"
  std::string unit;    // of the values, as drawn ("mm"); "" for a share
  struct Axis {
    std::string key;  // the key's last part, e.g. "k_theta"
    std::vector<std::string> values;
  };
  std::vector<Axis> axes;
  std::vector<std::string> plants;
  // values[plant][index]: index over the product, the last axis varying fastest; NaN absent.
  std::vector<std::vector<double>> values;
};

/// A metric's axis label: its name (a RunMetrics field) in words, with symbols in gnuplot's
/// enhanced text, and its unit ("RMS cross-track error, settled [mm]"); a name it does not know
/// as it is written.
std::string metric_label(const std::string& metric, const std::string& unit);

/// Plots are drawn by gnuplot (pngcairo, pdfcairo, svg) from a script written next to the
/// CSVs, so that a user can edit and rerun it: every figure once per format of `formats`
/// (the script's `formats` line). Labels carry symbols (e_l, e_theta as e and theta with
/// subscripts, log axes as powers of ten); text that comes from the user (names, values) is
/// drawn as written. Each returns an empty string on success, or why no plot was
/// made (gnuplot missing or failing, or a figure it did not write whole, which is removed);
/// plots never fail a run. A raised `stop` (Ctrl-C, which also reaches gnuplot) throws
/// Interrupted instead.

/// `paths.png` (reference red, the solid robot blue, the ghost dashed; start, end and corner
/// marks), `errors.png` (e_l and e_theta over time, one curve per plant, corners marked) and
/// `lag.png` (the along-track lag behind r(t) and the cross-track distance over time) in `dir`,
/// from its `<plant>.csv` files. With two or more plants also `gaps.png`: the position
/// and heading gap of every pair over time, from the comparison CSVs.
std::string write_run_plots(const std::filesystem::path& dir, const PlotTitle& title,
                            const std::vector<std::string>& plants, const StopToken& stop = {},
                            const PlotFormats& formats = {});

/// `sweep_<plant>.png` per plant in `dir`: e_l(t) and e_theta(t), one curve per value (at most
/// 12, evenly chosen) in sequential colours, with a legend, in the style of the paper's Fig. 7
/// and 8. Every plant's figure has the same y ranges, so that they can be compared.
std::string write_sweep_plots(const std::filesystem::path& dir, const std::string& scenario,
                              const std::string& param, const std::vector<SweepCurve>& curves,
                              const std::vector<std::string>& plants, const StopToken& stop = {},
                              const PlotFormats& formats = {});

/// Overlays of a comparison in `dir`, per plant: `paths_<plant>.png` (x-y paths and the
/// reference), `cross_track_<plant>.png` and `wheels_<plant>.png` (both wheel speeds over
/// time), one curve per controller, from `<controller>/<plant>.csv`; the plants' figures share
/// their scales.
std::string write_compare_plots(const std::filesystem::path& dir, const std::string& scenario,
                                const std::vector<std::string>& controllers,
                                const std::vector<std::string>& plants, const StopToken& stop = {},
                                const PlotFormats& formats = {});

/// The metric plots of a sweep in `dir`: with one axis `metric_vs_<key>.png` (the metric against
/// the value, every plant on one axis; numeric values on a numeric axis, others in order), with
/// two axes `heatmap_<plant>.png` (the metric over both keys, one colour scale for every
/// plant). More axes draw nothing.
std::string write_metric_plots(const std::filesystem::path& dir, const std::string& scenario,
                               const MetricGrid& grid, const StopToken& stop = {},
                               const PlotFormats& formats = {});

}  // namespace wmr
