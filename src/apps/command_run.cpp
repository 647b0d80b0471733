#include "apps/command_run.hpp"

#include <ostream>

#include "apps/cli.hpp"
#include "apps/console.hpp"
#include "apps/frames_plugin.hpp"
#include "core/error.hpp"
#include "core/process.hpp"
#include "core/text.hpp"
#include "experiment/run.hpp"
#include "experiment/scenario_checks.hpp"
#include "output/output_dir.hpp"
#include "output/run_files.hpp"
#include "plot/plots.hpp"
#include "trajectory/mixed.hpp"

namespace fs = std::filesystem;

namespace wmr {

namespace {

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

// What `wmr run` checks before any work: the physics steps the plants would take, and what the
// frames need. `wmr validate` checks the same, so that its ok means that the run would start.
void check_before_run(const Scenario& scenario, const std::vector<std::string>& plants) {
  check_run_budget(scenario, plants);
  check_plants_build(scenario, plants);
  if (scenario.render.enabled) require_frames();
  require_ffmpeg(scenario.render);
}

}  // namespace

int command_run(const CommonArgs& args, std::ostream& out, std::ostream& err,
                const StopToken& stop) {
  const Scenario scenario = load_scenario(args.scenario, overrides_of(args), stop);
  const std::vector<std::string> plants = plants_of(args);
  check_before_run(scenario, plants);
  if (args.check_steps) check_step_budgets(scenario, plants);
  const fs::path dir = args.out.empty() ? fs::path("renders") / scenario.name : fs::path(args.out);
  StagedDirectory staged(dir, "run", stop);
  // The longest name a run writes: a frame in its plant's folder, while it is written.
  staged.check_room("kinematic/frame_00000.png.partial");
  const Progress progress = work_progress(err, args.quiet);
  progress.start(progress_units(scenario, plants), "run");
  ScenarioRun run = run_scenario(scenario, plants, scenario.render.enabled, stop, progress);
  progress.finish();
  if (args.check_steps) check_steps(scenario, run, stop);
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

int command_validate(const CommonArgs& args, std::ostream& out, std::ostream& err,
                     const StopToken& stop) {
  const Scenario scenario = load_scenario(args.scenario, overrides_of(args), stop);
  check_before_run(scenario, plants_of(args));
  if (!args.quiet) {
    for (const std::string& w : scenario_warnings(scenario, stop))
      err << "wmr: warning: " << w << '\n';
    out << shown(args.scenario, 200) << ": ok (" << scenario.name << ", "
        << step_count(scenario.timing) << " steps, trajectory "
        << trajectory_type_name(scenario.trajectory) << ")\n";
  }
  return kExitOk;
}

}  // namespace wmr
