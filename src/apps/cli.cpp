#include "apps/cli.hpp"

#include <CLI/CLI.hpp>
#include <ostream>

#include "apps/command_args.hpp"
#include "apps/command_compare.hpp"
#include "apps/command_inspect.hpp"
#include "apps/command_run.hpp"
#include "apps/command_sweep.hpp"
#include "apps/parse_messages.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "experiment/compare.hpp"
#include "experiment/sweep.hpp"
#include "output/output_dir.hpp"
#include "scenario/keys.hpp"
#include "version.hpp"

namespace wmr {

namespace {

// Every subcommand's arguments, filled by CLI11's parse.
struct CommandLine {
  CommonArgs run_args, sweep_args, compare_args, validate_args, inspect_args;
  SweepOptions sweep_options;
  std::string shard;
  // --param and --values, paired in order: the i-th --values lists the i-th key's values.
  std::vector<std::string> params, values;
  std::vector<std::string> controller_names{kControllerNames.begin(), kControllerNames.end()};
  bool markdown = false;
  CLI::App *run = nullptr, *sweep = nullptr, *compare = nullptr, *validate = nullptr,
           *keys = nullptr, *inspect = nullptr;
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
  add_plot_formats_option(*run, args);
  run->add_flag("--check-steps", args.check_steps,
                "Run each physics plant again at half its physics step and report how far its "
                "run moves (a warning past 2 mm RMS)");
  run->add_flag("--render,--frames", args.render,
                "Render PNG frames (as render.enabled: true, render.png: true)");
  run->add_option("--camera", args.camera, "Frame camera: top, chase or follow (render.camera)")
      ->type_name("top|chase|follow");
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
  add_plot_formats_option(*sweep, args);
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
  add_plot_formats_option(*compare, args);
}

void add_other_commands(CLI::App& app, CommandLine& cl) {
  cl.validate = app.add_subcommand(
      "validate", "Check a scenario without running it, as `wmr run` checks it before its work");
  add_scenario_options(*cl.validate, cl.validate_args);
  add_plant_option(*cl.validate, cl.validate_args);
  cl.validate->add_flag("--quiet,-q", cl.validate_args.quiet, "Print nothing on success");
  cl.inspect = app.add_subcommand("inspect",
                                  "Print what wmr makes of a robot: a URDF, or a scenario's robot");
  cl.inspect->add_option("file", cl.inspect_args.scenario, "URDF (.urdf, .xml) or scenario file")
      ->required()
      ->type_name("FILE");
  cl.inspect
      ->add_option("--set", cl.inspect_args.sets,
                   "Override a scenario key, e.g. physics.wheel_effort=1.4")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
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
  if (*cl.inspect) return command_inspect(cl.inspect_args, out, stop);
  if (*cl.keys) {
    const std::vector<KeyRow> rows = scenario_keys();
    out << (cl.markdown ? keys_markdown(rows) : keys_text(rows));
    return kExitOk;
  }
  return command_validate(cl.validate_args, out, err, stop);
}

// The examples at the end of each --help page.
constexpr const char* kMainExamples = R"(Examples:
  wmr run scenarios/mixed.yaml                     the ideal and the Bullet robot, plots
  wmr run scenarios/line.yaml --plant kinematic --set controller.k_theta=-35
  wmr sweep scenarios/mixed.yaml --param controller.k_theta --values -1,-5,-10,-35
  wmr compare scenarios/circle.yaml --controllers carrot_iol,pure_pursuit
  wmr keys                                         every scenario key
  wmr inspect models/turtlebot3_burger.urdf        what wmr makes of a robot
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

constexpr const char* kInspectExamples = R"(Examples:
  wmr inspect models/turtlebot3_burger.urdf --set physics.wheel_effort=1.4
  wmr inspect scenarios/mixed.yaml)";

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
  cl.inspect->footer(kInspectExamples);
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
