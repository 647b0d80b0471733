#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "experiment/run.hpp"
#include "scenario/load.hpp"
#include "scenario/scenario.hpp"

namespace wmr {

/// What `wmr sweep` varies and how it spreads the work.
struct SweepOptions {
  std::string param;                // dotted scenario key, e.g. controller.k_theta
  std::vector<std::string> values;  // one run per value, in this order
  std::size_t shard_index = 0;      // run only values whose index i has i % count == index
  std::size_t shard_count = 1;
  unsigned jobs = 0;                             // worker threads; 0 means one per core
  std::vector<std::string> plants{"kinematic"};  // plant names, in the registry's order
};

/// One value of the sweep, validated and ready to run.
struct SweepPoint {
  std::size_t index = 0;  // position in the full list of values
  std::string value;
  std::string folder;  // subfolder name, e.g. "k_theta=-35"
  Scenario scenario;
};

/// The items of a --values list, split at commas and kept as written (an empty item stays,
/// for prepare_sweep to refuse).
std::vector<std::string> split_values(const std::string& list);

/// Parses `K/N` for --shard. Throws InputError.
void parse_shard(const std::string& text, SweepOptions& options);

/// Loads and validates the scenario for every value, before anything runs, so that one bad
/// value fails the whole sweep (every shard of it) with exit code 2 and no output. Returns
/// the points of this shard.
std::vector<SweepPoint> prepare_sweep(const std::filesystem::path& scenario_file,
                                      const std::vector<Override>& overrides,
                                      const SweepOptions& options);

/// Validates a scenario with these overrides, wherever its text comes from (a file, or the
/// Python module's dictionaries).
using ScenarioLoader = std::function<Scenario(const std::vector<Override>& overrides)>;

/// The same for a scenario that `load` reads.
std::vector<SweepPoint> prepare_sweep(const ScenarioLoader& load,
                                      const std::vector<Override>& overrides,
                                      const SweepOptions& options);

/// How a sweep ended.
struct SweepOutcome {
  std::size_t failed = 0;       // runs that stopped early on a fault
  std::size_t interrupted = 0;  // runs that a signal stopped or kept from starting
  int signal = 0;               // the signal, when interrupted > 0
};

/// Runs the points on worker threads. Each writes its run files into `dir/<folder>/` once it
/// has finished; then `dir/sweep.csv` gets one row of metrics per value. After a SIGINT or
/// SIGTERM the workers start no new run and the one in progress stops: the finished runs'
/// folders are complete, the others are absent, and sweep.csv marks them `interrupted`.
SweepOutcome run_sweep(const std::vector<SweepPoint>& points, const SweepOptions& options,
                       const std::filesystem::path& dir, const StopToken& stop = {});

}  // namespace wmr
