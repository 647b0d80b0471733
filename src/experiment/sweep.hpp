#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/progress.hpp"
#include "experiment/run.hpp"
#include "scenario/load.hpp"
#include "scenario/scenario.hpp"
#include "sim/metrics.hpp"

namespace wmr {

/// One swept key and its values.
struct SweepAxis {
  std::string param;                // dotted scenario key, e.g. controller.k_theta
  std::vector<std::string> values;  // in this order
};

/// The most runs one sweep may hold (the product of its axes' value counts): refused before any
/// work, like a too-long run.
inline constexpr std::size_t kMaxSweepRuns = 100000;

/// The metric a sweep's table is sorted by when --metric is not given.
inline constexpr const char* kDefaultSweepMetric = "rms_cross_track_settled";

/// What `wmr sweep` varies and how it spreads the work.
struct SweepOptions {
  // One run per combination of values (the Cartesian product), the first axis varying slowest.
  std::vector<SweepAxis> axes;
  // A RunMetrics field name, optionally `<plant>.` first; the table is sorted by it, smallest
  // first. Without a plant it is read on the last plant (the physics one when both ran).
  std::string metric = kDefaultSweepMetric;
  std::size_t shard_index = 0;  // run only runs whose global index i has i % count == index
  std::size_t shard_count = 1;
  unsigned jobs = 0;                             // worker threads; 0 means one per core
  std::vector<std::string> plants{"kinematic"};  // plant names, in the registry's order
};

/// One combination of values, validated and ready to run.
struct SweepPoint {
  std::size_t index = 0;            // position in the full product
  std::vector<std::string> values;  // one per axis
  std::string folder;  // subfolder name: zero-padded index and values, "003_k_theta=-35"
  Scenario scenario;
  /// "k_theta = -35, k_l = -1": the values with their keys' last parts.
  std::string label(const SweepOptions& options) const;
};

/// The items of a --values list, split at commas and kept as written (an empty item stays,
/// for prepare_sweep to refuse).
std::vector<std::string> split_values(const std::string& list);

/// Parses `K/N` for --shard. Throws InputError.
void parse_shard(const std::string& text, SweepOptions& options);

/// Validates a scenario with these overrides, wherever its text comes from (a file, or the
/// Python module's dictionaries).
using ScenarioLoader = std::function<Scenario(const std::vector<Override>& overrides)>;

/// Every combination's point, in index order, checked as values (none empty, none with a
/// control character, none that two folder names would share, at most kMaxSweepRuns runs,
/// folder names that fit) and --metric checked, but no scenario loaded: cheap, and wrong before
/// any load. Throws InputError.
std::vector<SweepPoint> plan_sweep(const SweepOptions& options);

/// The overrides of one point: the scenario's, then its values (origin --values).
std::vector<Override> sweep_point_overrides(const std::vector<Override>& overrides,
                                            const SweepOptions& options, const SweepPoint& point);

/// Loads and validates the point's scenario into `point.scenario`, with the run budget and the
/// engines' checks of its plants. Throws InputError; the engines' checks stop for `stop`.
void validate_sweep_point(const ScenarioLoader& load, const std::vector<Override>& overrides,
                          const SweepOptions& options, SweepPoint& point,
                          const StopToken& stop = {});

/// Loads and validates the scenario for every combination, before anything runs, so that one
/// bad value fails the whole sweep (every shard of it) with exit code 2 and no output: on
/// options.jobs threads, reporting the first bad value by index. Returns the points of this
/// shard. A validation of many values (about a millisecond each) stops for `stop`, throwing
/// Interrupted.
std::vector<SweepPoint> prepare_sweep(const std::filesystem::path& scenario_file,
                                      const std::vector<Override>& overrides,
                                      const SweepOptions& options, const StopToken& stop = {});

/// The same for a scenario that `load` reads.
std::vector<SweepPoint> prepare_sweep(const ScenarioLoader& load,
                                      const std::vector<Override>& overrides,
                                      const SweepOptions& options, const StopToken& stop = {});

/// One run's line of the sweep table.
struct SweepRow {
  std::size_t index = 0;
  std::vector<std::string> values;
  std::string folder;
  std::vector<double> metric;  // the sorting metric on each plant, NaN when absent
  std::string status;          // ok, failed or interrupted
};

/// What the sweep table keeps of a run once its files are written: the logs can be large,
/// and a sweep of thousands of values must not hold them all.
struct SweepRunSummary {
  std::vector<std::pair<std::string, std::vector<MetricField>>> plants;  // name, metrics
  // Each pair's gap: with two plants one pair named "", with more named "<a>_<b>".
  std::vector<std::pair<std::string, std::vector<MetricField>>> gaps;
  bool failed = false;
  bool warned = false;    // the scenario or a plant has a warning
  bool finished = false;  // false: a signal stopped it or kept it from starting
};

SweepRunSummary summarise_sweep_run(const ScenarioRun& run);

/// Writes the run's files into `dir/<point.folder>/`, under a .partial name until whole, so
/// that a run stopped while writing leaves no folder at all. An attempt of a run that another
/// attempt is writing too (an executor's retry) writes under a name of its own, and finding
/// the run's folder already whole leaves it as it is; an attempt removes only its own folder.
void write_sweep_run(const std::filesystem::path& dir, const SweepPoint& point,
                     const ScenarioRun& run, const StopToken& stop);

/// Removes from `dir` (a sweep's own staged folder) the partial folders of `points`' runs that
/// attempts left behind: those of an attempt that died (an executor's lost worker) while another
/// attempt of the same run finished it.
void remove_lost_attempts(const std::filesystem::path& dir, const std::vector<SweepPoint>& points);

/// How a sweep ended.
struct SweepOutcome {
  std::size_t failed = 0;       // runs that stopped early on a fault
  std::size_t interrupted = 0;  // runs that a signal stopped or kept from starting
  int signal = 0;               // the signal, when interrupted > 0
  std::size_t warned = 0;       // finished runs with a warning (in their summary.json)
  std::vector<SweepRow> rows;   // in the order of the points
};

/// Removes from `dir` (a sweep's own staged folder) the folders of the runs that `outcome` marks
/// interrupted, so that an interrupted sweep keeps a folder only for a run that sweep.csv lists
/// as finished: a run can finish writing its folder in the instant its task is stopped (an
/// executor's task whose result never came back).
void remove_interrupted_runs(const std::filesystem::path& dir, const SweepOutcome& outcome);

/// Runs the points on worker threads. Each writes its run files into `dir/<folder>/` once it
/// has finished; then `dir/sweep.csv` gets one row of metrics per run and `dir/sweep.md` the
/// table sorted by the metric. After a SIGINT or SIGTERM the workers start no new run and the
/// one in progress stops: the finished runs' folders are complete, the others are absent, and
/// sweep.csv marks them `interrupted`. Each finished run advances `progress` by one.
SweepOutcome run_sweep(const std::vector<SweepPoint>& points, const SweepOptions& options,
                       const std::filesystem::path& dir, const StopToken& stop = {},
                       const Progress& progress = {});

/// sweep.csv (one row of metrics per point, `results[i]` being point i's; one not finished is
/// marked interrupted) and sweep.md (the table sorted by the metric) in `dir`; their outcome.
SweepOutcome finish_sweep(const std::vector<SweepPoint>& points,
                          const std::vector<SweepRunSummary>& results, const SweepOptions& options,
                          const std::filesystem::path& dir);

/// The plant and RunMetrics field that --metric names, checked against `plants`.
struct SweepMetric {
  std::string name;  // RunMetrics field
  std::string unit;
  std::size_t plant = 0;  // index into the sweep's plants
};
/// Throws InputError on an unknown metric or plant.
SweepMetric parse_sweep_metric(const SweepOptions& options);

/// The rows' indices sorted by the metric on its plant, smallest first; failed, interrupted and
/// absent values last, in index order.
std::vector<std::size_t> sweep_ranking(const std::vector<SweepRow>& rows, std::size_t plant);

/// The table of a sweep sorted by its metric, best first and marked, as plain text (for the
/// terminal) or Markdown (sweep.md).
std::string sweep_table(const std::vector<SweepRow>& rows, const SweepOptions& options,
                        bool markdown);

}  // namespace wmr
