// Benchmarks of the frame pipeline at 640x480 (PNG frames' default size): drawing
// (OSMesa/llvmpipe), PNG encoding (zlib), the whole 801-frame run, and its video; and the video
// at 1280x720, a video's default size. Baselines, measured in the same run: stb_image_write
// at its default and at its fastest PNG settings (wmr's encoder before), drawing without
// supersampling, and a video assembled by ffmpeg from PNG frames (as wmr did before it
// streamed them).
#include <benchmark/benchmark.h>
#include <stb_image_write.h>

#include <algorithm>
#include <filesystem>

#include "core/format.hpp"
#include "core/process.hpp"
#include "experiment/frames_plugin.hpp"
#include "experiment/run.hpp"
#include "render/camera.hpp"
#include "render/frames.hpp"
#include "render/png.hpp"
#include "render/scene_renderer.hpp"
#include "render/video.hpp"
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
    x.job.params = frame_settings(x.scenario.render);
    x.job.plants = {{&x.run.plants[1].log, false}, {&x.run.plants[0].log, true}};
    x.frame = frame_content(x.job, *trajectory, 20.0);
    x.camera = top_camera(x.backdrop.reference, 640, 400, 0.5);  // above the text panel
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

// Encoding that frame as we do (rows unfiltered, zlib level 1).
void BM_EncodePng(benchmark::State& state) {
  const Fixture& f = fixture();
  SceneRenderer renderer(640, 480, 2);
  const Image image = renderer.render(f.backdrop, f.frame, f.camera);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string png = encode_png(image);
    bytes = png.size();
    benchmark::DoNotOptimize(png);
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond);

// stb_image_write, with `filter` forced (-1: its default, every filter tried on every row) at
// zlib level `level` (it clamps below 5).
void encode_with_stb(benchmark::State& state, int filter, int level) {
  const Fixture& f = fixture();
  SceneRenderer renderer(640, 480, 2);
  const Image image = renderer.render(f.backdrop, f.frame, f.camera);
  stbi_write_force_png_filter = filter;
  stbi_write_png_compression_level = level;
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::string png;
    stbi_write_png_to_func(
        [](void* context, void* data, int size) {
          static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                     static_cast<std::size_t>(size));
        },
        &png, image.width, image.height, 3, image.rgb.data(), image.width * 3);
    bytes = png.size();
    benchmark::DoNotOptimize(png);
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}

// Baselines: stb's default, and stb at its fastest (filter 0, level 5: wmr's encoder before).
void BM_EncodePngStbDefault(benchmark::State& state) { encode_with_stb(state, -1, 8); }
void BM_EncodePngStbFastest(benchmark::State& state) { encode_with_stb(state, 0, 5); }
BENCHMARK(BM_EncodePngStbDefault)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodePngStbFastest)->Unit(benchmark::kMillisecond);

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

// The run's video at `speed` times real time, either streamed into ffmpeg (no PNG) or, as the
// baseline, from PNG frames of the same frames that ffmpeg then reads back.
void video_run(benchmark::State& state, double speed, bool streamed, int width = 640,
               int height = 480) {
  if (!find_program("ffmpeg")) {
    state.SkipWithError("no ffmpeg");
    return;
  }
  const Fixture& f = fixture();
  const auto dir = std::filesystem::temp_directory_path() / "wmr_bench_video";
  const VideoPlan plan = video_plan(801, f.job.params.fps, speed, VideoContainer::kMp4);
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    FrameJob job = f.job;
    job.dir = dir;
    job.params.speed = speed;
    job.params.width = width;
    job.params.height = height;
    if (streamed) {
      job.params.png = false;
      job.params.video = true;
      render_frames(job);
    } else {
      // Every stride-th frame, renumbered, as ffmpeg's image reader wants them.
      job.params.fps = f.job.params.fps / static_cast<double>(plan.stride);
      render_frames(job);
      std::vector<std::string> argv{
          "ffmpeg", "-loglevel",     "error", "-framerate", format_number(plan.rate),
          "-i",     "frame_%05d.png"};
      std::vector<std::string> encode =
          ffmpeg_arguments(plan, width, height, VideoContainer::kMp4, "v.mp4");
      // Its output options: everything after the raw input's "-i pipe:0".
      const auto input = std::find(encode.begin(), encode.end(), "pipe:0");
      argv.insert(argv.end(), input + 1, encode.end());
      if (run_program(argv, dir, dir / "ffmpeg.log") != 0) state.SkipWithError("ffmpeg failed");
    }
  }
  std::filesystem::remove_all(dir);
  state.counters["video_frames"] = static_cast<double>(plan.frames);
}

// Real time (every one of the 801 frames in the video), then the default 4x (every second
// frame, at 40 fps): streamed, and the PNG baseline of the same frames.
void BM_VideoStreamedRealTime(benchmark::State& state) { video_run(state, 1.0, true); }
void BM_VideoFromPngsRealTime(benchmark::State& state) { video_run(state, 1.0, false); }
void BM_VideoStreamed4x(benchmark::State& state) { video_run(state, 4.0, true); }
void BM_VideoFromPngs4x(benchmark::State& state) { video_run(state, 4.0, false); }
BENCHMARK(BM_VideoStreamedRealTime)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_VideoFromPngsRealTime)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_VideoStreamed4x)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_VideoFromPngs4x)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

// The default video (1280x720, 4x), streamed; its baseline is BM_VideoStreamed4x at 640x480,
// a quarter of the pixels.
void BM_VideoStreamed4x720p(benchmark::State& state) {
  video_run(state, 4.0, true, RenderParams::kVideoWidth, RenderParams::kVideoHeight);
}
BENCHMARK(BM_VideoStreamed4x720p)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace
}  // namespace wmr
