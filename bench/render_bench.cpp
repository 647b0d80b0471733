// Benchmarks of the frame pipeline at 640x480: drawing (OSMesa/llvmpipe), PNG encoding
// (stb_image_write), and the whole 801-frame run. Baselines: stb's own default PNG settings,
// and drawing without supersampling, measured in the same run.
#include <benchmark/benchmark.h>
#include <stb_image_write.h>

#include <filesystem>

#include "experiment/run.hpp"
#include "render/camera.hpp"
#include "render/frames.hpp"
#include "render/png.hpp"
#include "render/scene_renderer.hpp"
#include "scenario/load.hpp"
#include "trajectory/polyline.hpp"

namespace wmr {
namespace {

struct Fixture {
  Scenario scenario;
  ScenarioRun run;
  SceneBackdrop backdrop;
  FrameContent frame;
  Camera camera;
  FrameJob job;  // the run of both plants, the physics robot solid
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    x.scenario = load_scenario(std::string(WMR_SOURCE_DIR) + "/scenarios/mixed.yaml",
                               {{"render.enabled", "true"}});
    x.run = run_scenario(x.scenario, {"kinematic", "bullet"}, true);
    const auto trajectory = make_trajectory(x.scenario.trajectory);
    x.backdrop = {Polyline::sample(*trajectory, 40.0, 0.0125).vertices()};
    x.job.model = x.scenario.model.get();
    x.job.trajectory = x.scenario.trajectory;
    x.job.timing = x.scenario.timing;
    x.job.params = x.scenario.render;
    x.job.plants = {{&x.run.plants[1].log, false}, {&x.run.plants[0].log, true}};
    x.frame = frame_content(x.job, *trajectory, 20.0);
    x.camera = top_camera(x.backdrop.reference, 640, 480, 0.5);
    return x;
  }();
  return f;
}

// Drawing one mid-run frame with both robots, supersampled 2x2 (the default), and averaged.
void BM_DrawFrame(benchmark::State& state) {
  const Fixture& f = fixture();
  SceneRenderer renderer(640, 480, static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(f.backdrop, f.frame, f.camera));
}
BENCHMARK(BM_DrawFrame)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Encoding that frame as we do (no forced PNG filter search).
void BM_EncodePng(benchmark::State& state) {
  const Fixture& f = fixture();
  SceneRenderer renderer(640, 480, 2);
  const Image image = renderer.render(f.backdrop, f.frame, f.camera);
  encode_png(image);  // sets the filter
  for (auto _ : state) benchmark::DoNotOptimize(encode_png(image));
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond);

// Baseline: stb's default, which tries every PNG filter on every row.
void BM_EncodePngStbDefault(benchmark::State& state) {
  const Fixture& f = fixture();
  SceneRenderer renderer(640, 480, 2);
  const Image image = renderer.render(f.backdrop, f.frame, f.camera);
  encode_png(image);
  const int ours = stbi_write_force_png_filter;
  stbi_write_force_png_filter = -1;
  for (auto _ : state) benchmark::DoNotOptimize(encode_png(image));
  stbi_write_force_png_filter = ours;
}
BENCHMARK(BM_EncodePngStbDefault)->Unit(benchmark::kMillisecond);

// All 801 frames of the 40 s mixed run, drawn and written to a temporary folder.
void BM_RenderRun801Frames(benchmark::State& state) {
  const Fixture& f = fixture();
  const auto dir = std::filesystem::temp_directory_path() / "wmr_bench_frames";
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    FrameJob job = f.job;
    job.dir = dir;
    render_frames(job);
  }
  std::filesystem::remove_all(dir);
  state.counters["frames_per_s"] =
      benchmark::Counter(801.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RenderRun801Frames)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace
}  // namespace wmr
