#include "apps/cli.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>

#include "apps/frames_plugin.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/process.hpp"
#include "core/progress.hpp"
#include "core/stop.hpp"
#include "core/text.hpp"
#include "experiment/compare.hpp"
#include "experiment/run.hpp"
#include "experiment/sweep.hpp"
#include "output/output_dir.hpp"
#include "output/resolved_scenario.hpp"
#include "output/run_files.hpp"
#include "plot/plots.hpp"
#include "scenario/keys.hpp"
#include "scenario/load.hpp"
#include "sim/engine_agreement.hpp"
#include "trajectory/mixed.hpp"
#include "version.hpp"

namespace fs = std::filesystem;

namespace wmr {

namespace {

struct CommonArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::string out;
  std::vector<std::string> plants{"all"};
  bool quiet = false;
  bool no_plots = false;
  // Frame options; each is a shorthand for a --set of the scenario's render section.
  bool render = false;  // --render or --frames: PNG frames
  std::string camera;
  std::string fps;
  bool video = false;
  bool gif = false;
  std::string speed;
};

std::vector<Override> overrides_of(const CommonArgs& args) {
  std::vector<Override> overrides;
  for (const std::string& s : args.sets) overrides.push_back(parse_override(s));
  if (args.render) {
    overrides.push_back({"render.enabled", "true"});
    overrides.push_back({"render.png", "true"});
  }
  if (!args.camera.empty()) overrides.push_back({"render.camera", args.camera});
  if (!args.fps.empty()) overrides.push_back({"render.fps", args.fps});
  if (args.video || args.gif) {
    overrides.push_back({"render.video", "true"});
    // A video alone needs no PNG per frame.
    if (!args.render) overrides.push_back({"render.png", "false"});
  }
  if (args.gif) overrides.push_back({"render.video_format", "gif"});
  if (!args.speed.empty()) overrides.push_back({"render.speed", args.speed});
  return overrides;
}

// The progress of long work on `err`: a bar when stderr is a terminal, a line every few
// seconds otherwise, nothing when quiet.
Progress work_progress(std::ostream& err, bool quiet) {
  return Progress(err, progress_style_for(STDERR_FILENO, quiet));
}

// A bar on a terminal, a few plain lines otherwise, nothing when quiet.
FrameProgress progress_reporter(std::ostream& err, bool quiet) {
  if (quiet) return {};
  const bool terminal = ::isatty(STDERR_FILENO);
  return
      [&err, terminal, next_report = std::size_t{0}](std::size_t done, std::size_t total) mutable {
        if (terminal) {
          constexpr int kWidth = 40;
          const int filled = static_cast<int>(kWidth * done / total);
          err << "\rframes [" << std::string(filled, '#') << std::string(kWidth - filled, ' ')
              << "] " << done << "/" << total << (done == total ? "\n" : "") << std::flush;
        } else if (done * 4 >= next_report * total || done == total) {
          err << "frames: " << done << "/" << total << "\n";
          next_report = done * 4 / total + 1;
        }
      };
}

void render_run(const fs::path& dir, const Scenario& scenario, const ScenarioRun& run,
                std::ostream& err, bool quiet, const StopToken& stop) {
  FrameJob job;
  // With several plants the ideal one (the first) is the ghost of the physics robots, the
  // last of which leads the chase camera. Each plant has its own colour.
  const std::size_t count = run.plants.size();
  for (std::size_t i = count; i-- > 0;) {
    job.plants.push_back({&run.plants[i].log, count >= 2 && i == 0});
  }
  const std::string folder = count == 1   ? run.plants.front().log.plant
                             : count == 2 ? "both"
                                          : "all";
  make_output_folder(dir / folder);
  job.dir = dir / folder;
  job.model = scenario.model.get();
  job.trajectory = scenario.trajectory;
  job.timing = scenario.timing;
  job.params = frame_settings(scenario.render);
  job.progress = progress_reporter(err, quiet);
  job.stop = stop;
  render_frames_with_plugin(job);
}

// A video needs ffmpeg: refused before any work when it is not on PATH.
void require_ffmpeg(const RenderParams& render) {
  if (!render.enabled || !render.video || find_program("ffmpeg")) return;
  throw InputError(
      "render.video: ffmpeg is not installed (not on PATH); install it with "
      "`sudo apt-get install ffmpeg` (scripts/setup.sh does), or leave out --video");
}

// The times [s] of the reference's corners: those of a mixed trajectory, none otherwise.
std::vector<double> corner_times(const Scenario& scenario) {
  if (const auto* mixed = std::get_if<MixedParams>(&scenario.trajectory)) {
    return MixedTrajectory(*mixed).corner_times();
  }
  return {};
}

std::vector<std::string> plants_of(const CommonArgs& args) {
  return parse_plant_names(args.plants);
}

void add_scenario_options(CLI::App& command, CommonArgs& args) {
  command.add_option("scenario", args.scenario, "Scenario file (YAML)")
      ->required()
      ->type_name("FILE");
  command.add_option("--set", args.sets, "Override a scenario key, e.g. controller.k_theta=-35")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

void add_plant_option(CLI::App& command, CommonArgs& args) {
  std::string choices;
  for (const std::string& c : plant_choices()) choices += (choices.empty() ? "" : ", ") + c;
  command.add_option("--plant", args.plants, "Plants to simulate, comma-separated: " + choices)
      ->delimiter(',')
      ->type_name("PLANT,...")
      ->capture_default_str();
}

std::string with_unit(double value, const std::string& unit) {
  return format_significant(value, 3) + (unit.empty() ? "" : " " + unit);
}

// One line per gap metric: each engine's gap to the ideal plant, and whether they agree.
void print_agreement(std::ostream& out, const EngineAgreement& agreement) {
  const AgreementTolerance& t = kEngineAgreementTolerance;
  out << "do the engines agree on their gap to " << agreement.reference << "? (tolerance max("
      << format_number(1000 * t.length) << " mm or " << format_number(1000 * t.angle) << " mrad, "
      << format_number(100 * t.relative) << " % of the larger))\n";
  for (const MetricAgreement& m : agreement.metrics) {
    out << "  " << m.name << ": ";
    for (std::size_t k = 0; k < m.engines.size(); ++k) {
      out << (k == 0 ? "" : ", ") << m.engines[k].first << " "
          << with_unit(m.engines[k].second, m.unit);
    }
    if (m.verdict == "physics") {
      out << ": engines agree within " << with_unit(m.tolerance, m.unit);
    } else if (m.verdict == "engine effect") {
      out << ": engines differ by " << with_unit(m.difference, m.unit) << ", over "
          << with_unit(m.tolerance, m.unit);
    }
    out << " (engines' own gap " << with_unit(m.engines_gap, m.unit) << "): " << m.verdict << '\n';
  }
}

void print_summary(std::ostream& out, const Scenario& scenario, const ScenarioRun& run,
                   const fs::path& dir) {
  out << scenario.name << ": " << step_count(scenario.timing) + 1
      << " rows at dt = " << format_number(scenario.timing.dt) << " s, "
      << describe_controller(scenario.controller) << "\n";
  // Columns of 32 and 16 characters, wider where a label, a plant's name or a value needs it,
  // so that two columns always stay apart.
  const auto& heads = run.plants.front().metrics.fields();
  const auto label_of = [](const MetricField& head) {
    return head.unit.empty() ? head.name : head.name + " [" + head.unit + "]";
  };
  const auto cell = [](double v) { return std::isfinite(v) ? format_significant(v, 4) : "-"; };
  std::size_t label_width = 32;
  std::size_t column_width = 16;
  for (const MetricField& head : heads)
    label_width = std::max(label_width, label_of(head).size() + 2);
  for (const PlantRun& p : run.plants) {
    column_width = std::max(column_width, p.log.plant.size() + 2);
    for (const MetricField& f : p.metrics.fields()) {
      column_width = std::max(column_width, cell(f.value).size() + 2);
    }
  }
  const auto label_column = static_cast<int>(label_width);
  const auto plant_column = static_cast<int>(column_width);
  out << std::left << std::setw(label_column) << "metric";
  for (const PlantRun& p : run.plants) out << std::setw(plant_column) << p.log.plant;
  out << '\n';
  for (std::size_t i = 0; i < heads.size(); ++i) {
    out << std::setw(label_column) << label_of(heads[i]);
    for (const PlantRun& p : run.plants)
      out << std::setw(plant_column) << cell(p.metrics.fields()[i].value);
    out << '\n';
  }
  for (const PlantPair& pair : run.pairs) {
    out << "gap between " << run.plants[pair.a].log.plant << " and " << run.plants[pair.b].log.plant
        << ":\n";
    for (const MetricField& f : pair.gap.fields()) {
      out << "  " << std::setw(30) << (f.name + " [" + f.unit + "]")
          << format_significant(f.value, 4) << '\n';
    }
  }
  if (const auto agreement = engine_agreement(run)) print_agreement(out, *agreement);
  for (const PlantRun& p : run.plants) {
    if (p.log.failure) out << p.log.plant << " FAILED: " << *p.log.failure << '\n';
  }
  out << "outputs: " << shown(dir.string(), 200) << "/\n";
}

// The plants' physics warnings, one line each; `what` names the run ("" or "kanayama, ").
void print_warnings(std::ostream& err, const ScenarioRun& run, const std::string& what = "") {
  for (const PlantRun& p : run.plants) {
    for (const std::string& w : p.warnings) {
      err << "wmr: warning: " << what << p.log.plant << ": " << w << '\n';
    }
  }
}

// `--out ""` is a mistake, not a request for the default folder.
void check_out(const CLI::App& command, const CommonArgs& args) {
  if (command.count("--out") > 0 && args.out.empty()) {
    throw InputError("--out: the output folder is empty");
  }
}

// What `wmr run` checks before any work: the physics steps the plants would take, and what the
// frames need. `wmr validate` checks the same, so that its ok means that the run would start.
void check_before_run(const Scenario& scenario, const std::vector<std::string>& plants) {
  check_run_budget(scenario, plants);
  check_plants_build(scenario, plants);
  if (scenario.render.enabled) require_frames();
  require_ffmpeg(scenario.render);
}

int command_run(const CommonArgs& args, std::ostream& out, std::ostream& err,
                const StopToken& stop) {
  const Scenario scenario = load_scenario(args.scenario, overrides_of(args), stop);
  const std::vector<std::string> plants = plants_of(args);
  check_before_run(scenario, plants);
  const fs::path dir = args.out.empty() ? fs::path("renders") / scenario.name : fs::path(args.out);
  StagedDirectory staged(dir, "run", stop);
  // The longest name a run writes: a frame in its plant's folder, while it is written.
  staged.check_room("kinematic/frame_00000.png.partial");
  const Progress progress = work_progress(err, args.quiet);
  progress.start(progress_units(scenario, plants), "run");
  const ScenarioRun run = run_scenario(scenario, plants, scenario.render.enabled, stop, progress);
  progress.finish();
  write_run_files(staged.path(), scenario, run, stop);
  if (!args.no_plots) {
    const std::string problem = write_run_plots(
        staged.path(),
        {scenario.name, describe_controller(scenario.controller), corner_times(scenario)}, plants,
        stop);
    if (!problem.empty()) err << "wmr: " << problem << '\n';
  }
  if (scenario.render.enabled) render_run(staged.path(), scenario, run, err, args.quiet, stop);
  // A signal that came while the outputs were written: nothing may be committed.
  stop.throw_if_stopped();
  staged.commit();
  if (!args.quiet) print_summary(out, scenario, run, dir);
  // Quiet keeps stderr for failures; the warnings stay in summary.json.
  if (!args.quiet) print_warnings(err, run);
  if (run.failed()) {
    for (const PlantRun& p : run.plants) {
      if (p.log.failure) {
        err << "wmr: " << shown(scenario.source.string(), 200) << ": the " << p.log.plant
            << " run stopped early: " << *p.log.failure << "\n";
        break;
      }
    }
    return kExitFailure;
  }
  return kExitOk;
}

int command_validate(const CommonArgs& args, std::ostream& out, const StopToken& stop) {
  const Scenario scenario = load_scenario(args.scenario, overrides_of(args), stop);
  check_before_run(scenario, plants_of(args));
  if (!args.quiet) {
    out << shown(args.scenario, 200) << ": ok (" << scenario.name << ", "
        << step_count(scenario.timing) << " steps, trajectory "
        << trajectory_type_name(scenario.trajectory) << ")\n";
  }
  return kExitOk;
}

// The swept keys' last parts joined by "_", for a folder name: "k_theta" or "k_theta_k_l".
std::string swept_keys(const SweepOptions& options) {
  std::string keys;
  for (const SweepAxis& axis : options.axes)
    keys += (keys.empty() ? "" : "_") + leaf_key(axis.param);
  return keys;
}

// The metric's value on every plant over the product of the axes, for the metric plots; the
// runs of other shards are absent (NaN).
MetricGrid metric_grid(const SweepOptions& options, const SweepOutcome& outcome) {
  const SweepMetric metric = parse_sweep_metric(options);
  MetricGrid grid;
  grid.metric = metric.name + (metric.unit == "m"    ? " [mm]"
                               : metric.unit.empty() ? ""
                                                     : " [" + metric.unit + "]");
  const double scale = metric.unit == "m" ? 1e3 : 1.0;
  std::size_t total = 1;
  for (const SweepAxis& axis : options.axes) {
    grid.axes.push_back({leaf_key(axis.param), axis.values});
    total *= axis.values.size();
  }
  grid.plants = options.plants;
  grid.values.assign(options.plants.size(), std::vector<double>(total, std::nan("")));
  for (const SweepRow& row : outcome.rows) {
    if (row.status != "ok") continue;
    for (std::size_t p = 0; p < row.metric.size(); ++p) {
      grid.values[p][row.index] = scale * row.metric[p];
    }
  }
  return grid;
}

// A sweep's overlay and metric plots in `dir`: "" or why they were not drawn.
std::string draw_sweep_plots(const fs::path& dir, const std::vector<SweepPoint>& points,
                             const SweepOptions& options, const SweepOutcome& outcome,
                             const StopToken& stop) {
  std::vector<SweepCurve> curves;
  curves.reserve(points.size());
  for (const SweepPoint& p : points) curves.push_back({p.label(options), p.folder});
  std::string keys;
  for (const SweepAxis& axis : options.axes) keys += (keys.empty() ? "" : " x ") + axis.param;
  std::string problem =
      write_sweep_plots(dir, points.front().scenario.name, keys, curves, options.plants, stop);
  if (!problem.empty()) return problem;
  return write_metric_plots(dir, points.front().scenario.name, metric_grid(options, outcome), stop);
}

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
    const std::size_t finished = points.size() - outcome.interrupted;
    err << "wmr: " << Interrupted(signal).what() << ": " << finished << " of " << points.size()
        << " sweep runs finished";
    if (staged.would_replace()) {
      err << "; the previous output in " << shown(dir.string(), 200)
          << "/ was kept and the unfinished sweep was removed\n";
    } else {
      staged.commit(true);
      err << " and were kept in " << shown(dir.string(), 200) << "/; "
          << (outcome.interrupted ? "sweep.csv marks the rest interrupted"
                                  : "the plots not drawn before the signal are missing")
          << '\n';
    }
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
        << " sweep runs left the physics' assumptions (see \"warnings\" in their summary.json)\n";
  }
  if (outcome.failed) {
    err << "wmr: " << outcome.failed << " sweep runs stopped early on a fault (see sweep.csv)\n";
    return kExitFailure;
  }
  return kExitOk;
}

int command_compare(const CommonArgs& args, const std::vector<std::string>& controller_names,
                    std::ostream& out, std::ostream& err, const StopToken& stop) {
  const std::vector<std::string> types = parse_controller_list(controller_names);
  const Scenario base = load_scenario(args.scenario, overrides_of(args));
  const std::vector<std::string> plants = plants_of(args);
  check_run_budget(base, plants);
  check_plants_build(base, plants);
  const fs::path dir =
      args.out.empty() ? fs::path("renders") / (base.name + "_compare") : fs::path(args.out);
  StagedDirectory staged(dir, "compare", stop);
  staged.check_room("point_offset_iol/comparison.csv");
  // The scenario every controller ran, before its `controller.type`: `wmr compare` on it with
  // the same --controllers compares them again.
  write_file(staged.path() / kResolvedScenarioName, resolved_scenario_yaml(base));
  const Progress progress = work_progress(err, args.quiet);
  progress.start(types.size() * progress_units(base, plants), "compare");
  const std::vector<ControllerRun> runs = run_comparison(base, types, plants, stop, progress);
  progress.finish();
  const std::vector<CompareRow> rows = write_comparison_files(staged.path(), runs, stop);
  if (!args.no_plots) {
    // Each controller's runs are in the folder of its name.
    const std::string problem = write_compare_plots(staged.path(), base.name, types, plants, stop);
    if (!problem.empty()) err << "wmr: " << problem << '\n';
  }
  stop.throw_if_stopped();
  staged.commit();
  if (!args.quiet) {
    for (const ControllerRun& entry : runs) print_warnings(err, entry.run, entry.type + ", ");
  }
  if (!args.quiet) {
    out << base.name << ": " << types.size() << " controllers\n";
    out << std::left << std::setw(18) << "controller" << std::setw(11) << "plant" << std::setw(22)
        << "rms cross-track [mm]" << std::setw(30) << "max cross-track, settled [mm]"
        << "peak wheel [rad/s]\n";
    for (const CompareRow& r : rows) {
      out << std::setw(18) << r.controller << std::setw(11) << r.plant << std::setw(22)
          << format_fixed(1e3 * r.rms_cross_track, 1) << std::setw(30)
          << format_fixed(1e3 * r.max_cross_track_settled, 1) << format_fixed(r.peak_wheel_speed, 2)
          << (r.failed ? "  FAILED" : "") << '\n';
    }
    out << "outputs: " << shown(dir.string(), 200) << "/compare.md\n";
  }
  const auto failed =
      std::count_if(rows.begin(), rows.end(), [](const CompareRow& r) { return r.failed; });
  if (failed) {
    err << "wmr: " << failed
        << " of the compared runs stopped early on a fault (see compare.csv)\n";
    return kExitFailure;
  }
  return kExitOk;
}

// Every subcommand's arguments, filled by CLI11's parse.
struct CommandLine {
  CommonArgs run_args, sweep_args, compare_args, validate_args;
  SweepOptions sweep_options;
  std::string shard;
  // --param and --values, paired in order: the i-th --values lists the i-th key's values.
  std::vector<std::string> params, values;
  std::vector<std::string> controller_names{kControllerNames.begin(), kControllerNames.end()};
  bool markdown = false;
  CLI::App *run = nullptr, *sweep = nullptr, *compare = nullptr, *validate = nullptr,
           *keys = nullptr;
};

void add_run_command(CLI::App& app, CommandLine& cl) {
  CommonArgs& args = cl.run_args;
  CLI::App* run = cl.run =
      app.add_subcommand("run", "Run a scenario and write its logs and summary");
  add_scenario_options(*run, args);
  run->add_option("--out", args.out, "Output directory (default renders/<name>/)")
      ->type_name("DIR");
  add_plant_option(*run, args);
  run->add_flag("--quiet,-q", args.quiet, "Print nothing on success");
  run->add_flag("--no-plots", args.no_plots, "Do not draw plots with gnuplot");
  run->add_flag("--render,--frames", args.render,
                "Render PNG frames (as render.enabled: true, render.png: true)");
  run->add_option("--camera", args.camera, "Frame camera: top or chase (render.camera)")
      ->type_name("top|chase");
  run->add_option("--fps", args.fps, "Frames per second of simulated time (render.fps)")
      ->type_name("NUMBER>0");
  run->add_flag("--video", args.video,
                "Stream the frames into video.mp4 with ffmpeg (render.video); no PNGs unless "
                "--frames");
  run->add_flag("--gif", args.gif, "As --video, but video.gif, for READMEs (render.video_format)");
  run->add_option("--speed", args.speed,
                  "Simulated seconds per second of video, default 4 (render.speed)")
      ->type_name("NUMBER>0");
}

void add_sweep_command(CLI::App& app, CommandLine& cl) {
  CommonArgs& args = cl.sweep_args;
  CLI::App* sweep = cl.sweep =
      app.add_subcommand("sweep",
                         "Run a scenario once per value of a key (or per combination of several "
                         "keys' values), on all cores, and rank the runs by a metric");
  add_scenario_options(*sweep, args);
  sweep
      ->add_option("--param", cl.params,
                   "Dotted scenario key to vary; repeat it, each with its --values, for a grid "
                   "(every combination)")
      ->required()
      ->type_name("KEY")
      ->allow_extra_args(false);
  sweep
      ->add_option("--values", cl.values,
                   "Comma-separated values of the --param before it; none may be empty. Values "
                   "starting with '-' go in one list: --values -1,-5 or --values=-1,-5")
      ->required()
      ->type_name("V1,V2,...")
      ->allow_extra_args(false);
  std::string metrics;
  for (const MetricField& f : RunMetrics{}.fields()) {
    metrics += (metrics.empty() ? "" : ", ") + f.name;
  }
  sweep
      ->add_option("--metric", cl.sweep_options.metric,
                   "Metric the table is sorted by, smallest first, read on the last plant unless "
                   "PLANT. is given; one of " +
                       metrics)
      ->type_name("[PLANT.]METRIC")
      ->capture_default_str();
  sweep->add_option("--out", args.out, "Output directory (default renders/<name>_sweep_<keys>/)")
      ->type_name("DIR");
  sweep->add_option("--shard", cl.shard, "Run only runs i with i % N == K (0 <= K < N)")
      ->type_name("K/N");
  sweep->add_option("--jobs,-j", cl.sweep_options.jobs, "Worker threads (default: one per core)")
      ->type_name("N");
  add_plant_option(*sweep, args);
  sweep->add_flag("--quiet,-q", args.quiet, "Print nothing on success");
  sweep->add_flag("--no-plots", args.no_plots, "Do not draw the overlay plots");
}

void add_compare_command(CLI::App& app, CommandLine& cl) {
  CommonArgs& args = cl.compare_args;
  CLI::App* compare = cl.compare = app.add_subcommand(
      "compare", "Run a scenario once per controller and tabulate them side by side");
  add_scenario_options(*compare, args);
  compare
      ->add_option("--controllers", cl.controller_names,
                   "Comma-separated controllers (default: all five)")
      ->delimiter(',')
      ->allow_extra_args(false)
      ->type_name("NAME,...")
      ->capture_default_str();
  compare->add_option("--out", args.out, "Output directory (default renders/<name>_compare/)")
      ->type_name("DIR");
  add_plant_option(*compare, args);
  compare->add_flag("--quiet,-q", args.quiet, "Print nothing on success");
  compare->add_flag("--no-plots", args.no_plots, "Do not draw the overlay plots");
}

void add_other_commands(CLI::App& app, CommandLine& cl) {
  cl.validate = app.add_subcommand(
      "validate", "Check a scenario without running it, as `wmr run` checks it before its work");
  add_scenario_options(*cl.validate, cl.validate_args);
  add_plant_option(*cl.validate, cl.validate_args);
  cl.validate->add_flag("--quiet,-q", cl.validate_args.quiet, "Print nothing on success");
  cl.keys = app.add_subcommand(
      "keys", "List every scenario key with its type, unit, default, range and meaning");
  cl.keys->add_flag("--markdown", cl.markdown, "As the Markdown page docs/scenario-keys.md");
}

// Runs the parsed subcommand; its errors are the caller's to report.
int dispatch(CommandLine& cl, std::ostream& out, std::ostream& err, const StopToken& stop) {
  for (const auto& [command, args] :
       {std::pair<const CLI::App*, const CommonArgs*>{cl.run, &cl.run_args},
        {cl.sweep, &cl.sweep_args},
        {cl.compare, &cl.compare_args}}) {
    if (*command) check_out(*command, *args);
  }
  if (*cl.run) return command_run(cl.run_args, out, err, stop);
  if (*cl.sweep) {
    if (cl.params.size() != cl.values.size()) {
      throw InputError(
          "--param and --values go in pairs: give one --values list after each "
          "--param (" +
          std::to_string(cl.params.size()) + " --param, " + std::to_string(cl.values.size()) +
          " --values)");
    }
    for (std::size_t i = 0; i < cl.params.size(); ++i) {
      cl.sweep_options.axes.push_back({cl.params[i], split_values(cl.values[i])});
    }
    return command_sweep(cl.sweep_args, cl.sweep_options, cl.shard, out, err, stop);
  }
  if (*cl.compare) return command_compare(cl.compare_args, cl.controller_names, out, err, stop);
  if (*cl.keys) {
    const std::vector<KeyRow> rows = scenario_keys();
    out << (cl.markdown ? keys_markdown(rows) : keys_text(rows));
    return kExitOk;
  }
  return command_validate(cl.validate_args, out, stop);
}

// The examples at the end of each --help page.
constexpr const char* kMainExamples = R"(Examples:
  wmr run scenarios/mixed.yaml                     the ideal and the Bullet robot, plots
  wmr run scenarios/line.yaml --plant kinematic --set controller.k_theta=-35
  wmr sweep scenarios/mixed.yaml --param controller.k_theta --values -1,-5,-10,-35
  wmr compare scenarios/circle.yaml --controllers carrot_iol,pure_pursuit
  wmr keys                                         every scenario key
See `wmr <command> --help` for a command's options.)";

constexpr const char* kRunExamples = R"(Examples:
  wmr run scenarios/mixed.yaml
  wmr run scenarios/line.yaml --plant kinematic --set duration=20 --out renders/short
  wmr run scenarios/mixed.yaml --plant both --render --camera chase --fps 10 --video)";

constexpr const char* kSweepExamples = R"(Examples:
  wmr sweep scenarios/mixed.yaml --param controller.k_theta --values -1,-5,-10,-35
  wmr sweep scenarios/mixed.yaml --param controller.k_theta --values=-1,-5 \
            --param controller.k_l --values=-0.5,-1 --plant both --metric bullet.rms_e_l
  wmr sweep scenarios/line.yaml --param controller.rho --values 0.1,0.2 --shard 0/2
The table of runs sorted by --metric is printed and written to sweep.md; with one key
metric_vs_<key>.png plots it against the values, with two heatmap_<plant>.png.)";

constexpr const char* kCompareExamples = R"(Examples:
  wmr compare scenarios/circle.yaml
  wmr compare scenarios/mixed.yaml --controllers carrot_iol,kanayama --plant both)";

constexpr const char* kValidateExamples = R"(Example:
  wmr validate scenarios/mixed.yaml --set controller.rho=0.3)";

constexpr const char* kKeysExamples = R"(Examples:
  wmr keys
  wmr keys --markdown > docs/scenario-keys.md)";

void add_examples(CLI::App& app, const CommandLine& cl) {
  app.footer(kMainExamples);
  cl.run->footer(kRunExamples);
  cl.sweep->footer(kSweepExamples);
  cl.compare->footer(kCompareExamples);
  cl.validate->footer(kValidateExamples);
  cl.keys->footer(kKeysExamples);
}

// "-5", "-.5", "-1e3": an argument that is a negative number, not an option.
bool looks_negative(const std::string& argument) {
  return argument.size() >= 2 && argument[0] == '-' &&
         (std::isdigit(static_cast<unsigned char>(argument[1])) || argument[1] == '.');
}

// The part of `text` after `prefix`, if it starts so.
std::optional<std::string> after(const std::string& text, const std::string& prefix) {
  if (text.rfind(prefix, 0) != 0) return std::nullopt;
  return text.substr(prefix.size());
}

// Our message for a CLI11 parse error, in place of CLI11's own wording (that of CLI11 2.x,
// read from its text: CLI11 gives no structured details). `command` is the subcommand parsed.
std::string parse_error_message(const CLI::ParseError& e, const CLI::App* command) {
  const std::string what = e.what();
  const std::string name = command ? "wmr " + command->get_name() : "wmr";
  const std::string help = " (see `" + name + " --help`)";
  if (dynamic_cast<const CLI::RequiredError*>(&e)) {
    if (!command) return "wmr: give a command: run, sweep, compare, validate or keys" + help;
    if (const std::string tail = " is required"; what.ends_with(tail)) {
      const std::string missing = what.substr(0, what.size() - tail.size());
      if (missing == "scenario") return name + ": give the scenario file (YAML)" + help;
      return name + ": " + missing + " is missing" + help;
    }
  } else if (dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
    const std::string option = what.substr(0, what.find(':'));
    if (what.find("At Most") != std::string::npos) {
      return name + ": " + option + " is given more than once; give it once" + help;
    }
    const std::size_t to = what.find(" arguments to ");
    const std::string who =
        to == std::string::npos ? option : what.substr(to + 14, what.find(',', to) - to - 14);
    return name + ": " + who + " needs a value" + help;
  } else if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    const std::size_t colon = what.find(": ");
    std::vector<std::string> extras;
    if (colon != std::string::npos) {
      std::istringstream words(what.substr(colon + 2));
      for (std::string word; words >> word;) extras.push_back(word);
    }
    for (const std::string& extra : extras) {
      if (looks_negative(extra)) {
        std::string message = name + ": " + shown(extra);
        message +=
            " is not an option: a list of values is one argument, values starting with '-' "
            "included; write --values -1,-5 or --values=-1,-5 (no spaces)";
        return message + help;
      }
    }
    for (const std::string& extra : extras) {
      if (extra.size() > 1 && extra[0] == '-') {
        std::string message = name + ": unknown option ";
        message += shown(extra);
        return message + help;
      }
    }
    std::string joined;
    for (const std::string& extra : extras) joined += (joined.empty() ? "" : " ") + shown(extra);
    return name + ": unexpected argument" + (extras.size() > 1 ? "s " : " ") + joined + help;
  } else if (dynamic_cast<const CLI::ConversionError*>(&e)) {
    if (const auto rest = after(what, "Could not convert: ")) {
      const std::size_t eq = rest->find(" = ");
      if (eq != std::string::npos) {
        return name + ": " + rest->substr(0, eq) + ": cannot read \"" +
               shown(rest->substr(eq + 3)) + "\" as a whole number" + help;
      }
    }
    return name + ": a value cannot be read: " + shown(what) + help;
  }
  return name + ": the command line cannot be read: " + shown(what) + help;
}

}  // namespace

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
            const StopToken& stop) {
  CLI::App app{
      "wmr: a differential-drive robot tracking a trajectory with the "
      "Follow-the-Carrot input-output linearising controller"};
  app.name("wmr");
  app.set_version_flag("--version", std::string("wmr ") + kWmrVersion);
  app.require_subcommand(1);
  CommandLine cl;
  add_run_command(app, cl);
  add_sweep_command(app, cl);
  add_compare_command(app, cl);
  add_other_commands(app, cl);
  add_examples(app, cl);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e, out, err);
    const std::vector<CLI::App*> parsed = app.get_subcommands();
    const CLI::App* command = parsed.empty() ? nullptr : parsed.back();
    err << one_line(parse_error_message(e, command)) << '\n';
    return kExitBadInput;
  }

  try {
    return dispatch(cl, out, err, stop);
  } catch (const InputError& e) {
    err << one_line(std::string("wmr: ") + e.what()) << '\n';
    return kExitBadInput;
  } catch (const InterruptedAfterCommit& e) {
    // The new output stands; what is left of the old one is for the next run to remove.
    err << one_line(std::string("wmr: ") + e.what()) << '\n';
    return 128 + e.signal();
  } catch (const Interrupted& e) {
    // Unwinding has removed the staged output: nothing half-written is left.
    err << "wmr: " << e.what() << "; the unfinished output was removed\n";
    return 128 + e.signal();
  } catch (const ExternalFailure& e) {
    err << one_line(std::string("wmr: ") + e.what()) << '\n';
    return kExitFailure;
  } catch (const std::exception& e) {
    err << one_line(std::string("wmr: internal error: ") + e.what()) << '\n';
    return kExitFailure;
  }
}

}  // namespace wmr
