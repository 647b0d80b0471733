#include "experiment/run_outputs.hpp"

#include "core/error.hpp"
#include "core/process.hpp"
#include "experiment/frames_plugin.hpp"
#include "output/run_files.hpp"
#include "plot/plots.hpp"
#include "trajectory/mixed.hpp"

namespace fs = std::filesystem;

namespace wmr {

namespace {

// The times [s] of the reference's corners, which the plots mark: those of a mixed
// trajectory, none otherwise.
std::vector<double> corner_times(const Scenario& scenario) {
  if (const auto* mixed = std::get_if<MixedParams>(&scenario.trajectory)) {
    return MixedTrajectory(*mixed).corner_times();
  }
  return {};
}

void render_run(const fs::path& dir, const Scenario& scenario, const ScenarioRun& run,
                const FrameProgress& progress, const StopToken& stop) {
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
  job.progress = progress;
  job.stop = stop;
  render_frames_with_plugin(job);
}

}  // namespace

void require_output_tools(const Scenario& scenario) {
  const RenderParams& render = scenario.render;
  if (!render.enabled) return;
  require_frames();
  if (!render.video || find_program("ffmpeg")) return;
  throw InputError(
      "render.video: ffmpeg is not installed (not on PATH); install it with "
      "`sudo apt-get install ffmpeg` (scripts/setup.sh does), or leave out --video");
}

PlotFormats plot_formats_of(const Scenario& scenario) {
  return {.png = scenario.plots.png,
          .pdf = scenario.plots.pdf,
          .svg = scenario.plots.svg,
          .page_width = scenario.plots.print_width == PrintWidth::kPage,
          .log_colours = scenario.plots.log_colours == LogColours::kAuto
                             ? std::nullopt
                             : std::optional<bool>(scenario.plots.log_colours == LogColours::kOn)};
}

RunOutputs::RunOutputs(const fs::path& dir, const StopToken& stop)
    : staged_(dir, "run", stop), stop_(stop) {
  // The longest name a run writes: a frame in its plant's folder, while it is written.
  staged_.check_room("kinematic/frame_00000.png.partial");
}

std::string RunOutputs::write(const Scenario& scenario, const ScenarioRun& run,
                              const std::vector<std::string>& plants, bool plots,
                              const FrameProgress& frames) {
  write_run_files(staged_.path(), scenario, run, stop_);
  std::string problem;
  if (plots) {
    problem = write_run_plots(
        staged_.path(),
        {scenario.name, describe_controller(scenario.controller), corner_times(scenario)}, plants,
        stop_, plot_formats_of(scenario));
  }
  if (scenario.render.enabled) render_run(staged_.path(), scenario, run, frames, stop_);
  return problem;
}

void RunOutputs::commit() {
  // A signal that came while the outputs were written: nothing may be committed.
  stop_.throw_if_stopped();
  staged_.commit();
}

}  // namespace wmr
