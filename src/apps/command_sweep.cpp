#include "apps/command_sweep.hpp"

#include <ostream>

#include "apps/cli.hpp"
#include "apps/console.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/text.hpp"
#include "experiment/sweep_outputs.hpp"
#include "output/output_dir.hpp"
#include "output/resolved_scenario.hpp"

namespace fs = std::filesystem;

namespace wmr {

namespace {

// The swept keys' last parts joined by "_", for a folder name: "k_theta" or "k_theta_k_l".
std::string swept_keys(const SweepOptions& options) {
  std::string keys;
  for (const SweepAxis& axis : options.axes)
    keys += (keys.empty() ? "" : "_") + leaf_key(axis.param);
  return keys;
}

}  // namespace

int command_sweep(const CommonArgs& args, SweepOptions options, const std::string& shard,
                  std::ostream& out, std::ostream& err, const StopToken& stop) {
  if (!shard.empty()) parse_shard(shard, options);
  options.plants = plants_of(args);
  const std::vector<SweepPoint> points =
      prepare_sweep(args.scenario, overrides_of(args), options, stop);
  // The scenario before the swept keys (a shard may hold no values to take it from).
  const Scenario base = load_scenario(args.scenario, overrides_of(args));
  fs::path dir = args.out;
  if (dir.empty()) {
    // The base scenario's name; the swept keys cannot change it and keep one folder.
    dir = fs::path("renders") / (base.name + "_sweep_" + swept_keys(options));
    if (options.shard_count > 1) {
      dir /= "shard-" + std::to_string(options.shard_index) + "-of-" +
             std::to_string(options.shard_count);
    }
  }
  StagedDirectory staged(dir, "sweep", stop);
  for (const SweepPoint& p : points) staged.check_room(p.folder + ".partial/comparison.csv");
  // What every run starts from: `wmr sweep` on it with the same --param and --values sweeps
  // again; each run's folder holds its own, with its values.
  write_file(staged.path() / kResolvedScenarioName, resolved_scenario_yaml(base));
  const SweepOutcome outcome =
      run_sweep(points, options, staged.path(), stop, work_progress(err, args.quiet));
  // A stop after the runs (while sweep.md is written, the plots drawn, or before the commit's
  // swap) keeps what finished, as one that cut the runs short does.
  int signal = outcome.interrupted ? outcome.signal : stop.signal();
  if (!args.no_plots && !points.empty() && signal == 0) {
    try {
      const std::string problem = draw_sweep_plots(staged.path(), points, options, outcome, stop);
      if (!problem.empty()) err << "wmr: " << problem << '\n';
    } catch (const Interrupted& e) {
      signal = e.signal();
    }
  }
  if (signal == 0) signal = stop.signal();
  if (signal == 0) {
    try {
      staged.commit();
    } catch (const InterruptedAfterCommit& e) {
      err << "wmr: " << e.what() << '\n';
      return 128 + e.signal();
    } catch (const Interrupted& e) {
      signal = e.signal();
    }
  }
  if (signal != 0) {
    // An interrupted sweep keeps what finished (those folders are complete, and sweep.csv
    // says which values did not run), but never in place of a previous output.
    remove_interrupted_runs(staged.path(), outcome);
    err << "wmr: " << Interrupted(signal).what() << ": "
        << keep_interrupted_sweep(staged, shown(dir.string(), 200),
                                  points.size() - outcome.interrupted, points.size(),
                                  outcome.interrupted > 0)
        << '\n';
    return 128 + signal;
  }
  if (!args.quiet) {
    out << "sweep of " << swept_keys(options) << ": " << points.size() << " runs";
    if (options.shard_count > 1) {
      out << " (shard " << options.shard_index << " of " << options.shard_count << ")";
    }
    out << ", " << outcome.failed << " failed; " << sweep_table(outcome.rows, options, false)
        << "outputs: " << shown(dir.string(), 200) << "/sweep.md, sweep.csv\n";
  }
  if (outcome.warned && !args.quiet) {
    err << "wmr: warning: " << outcome.warned
        << " sweep runs have warnings (see \"warnings\" in their summary.json)\n";
  }
  if (outcome.failed) {
    err << "wmr: " << outcome.failed << " sweep runs stopped early on a fault (see sweep.csv)\n";
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace wmr
