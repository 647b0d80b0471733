// Benchmarks of the kinematic core. Each measured piece sits beside a baseline from the same
// run, so that ratios, not absolute times, carry the claims on a shared, noisy machine.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/controllers/carrot_iol.hpp"
#include "core/diff_drive.hpp"
#include "experiment/run.hpp"
#include "output/log_csv.hpp"
#include "plant/kinematic/kinematic_plant.hpp"
#include "scenario/load.hpp"
#include "sim/metrics.hpp"
#include "sim/simulation.hpp"
#include "trajectory/polyline.hpp"

namespace wmr {
namespace {

const Scenario& mixed() {
  static const Scenario s = load_scenario(std::string(WMR_SOURCE_DIR) + "/scenarios/mixed.yaml");
  return s;
}

const Pose2 kPose{0.3, -0.2, 0.4};
const ReferenceSample kReference{{1.2, 0.5}, {0.2, -0.1}};

// One control step in closed form through the command stage (what the loop runs).
void BM_ControllerStep(benchmark::State& state) {
  const CarrotIolParams params = mixed().controller.get<CarrotIolParams>();
  CommandStage stage(mixed().controller.command_settings(mixed().robot), mixed().timing.dt);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        stage.command(carrot_iol_decision(params, kPose, kReference), kPose, kReference));
  }
}
BENCHMARK(BM_ControllerStep);

// Baseline: the same law solved as eq. (10) with Eigen's LU.
void BM_ControllerStepMatrixForm(benchmark::State& state) {
  const CarrotIolParams params = mixed().controller.get<CarrotIolParams>();
  for (auto _ : state) {
    benchmark::DoNotOptimize(carrot_iol_matrix_form(params, mixed().robot, kPose, kReference));
  }
}
BENCHMARK(BM_ControllerStepMatrixForm);

// Baseline: 800 exact arc steps of the plant alone, with no controller or log.
void BM_PlantOnly40s(benchmark::State& state) {
  KinematicPlant plant(mixed().robot);
  for (auto _ : state) {
    plant.reset(mixed().initial_pose);
    plant.apply({2.6, 2.4});
    for (int k = 0; k < 800; ++k) plant.advance(0.05);
    benchmark::DoNotOptimize(plant.pose());
  }
}
BENCHMARK(BM_PlantOnly40s)->Unit(benchmark::kMicrosecond);

// The whole 40 s mixed scenario (801 rows): reference, controller, plant and in-memory log.
void BM_KinematicRun40s(benchmark::State& state) {
  const auto trajectory = make_trajectory(mixed().trajectory);
  CarrotIolController controller(mixed().controller.get<CarrotIolParams>());
  KinematicPlant plant(mixed().robot);
  for (auto _ : state) {
    benchmark::DoNotOptimize(simulate(*trajectory, controller,
                                      mixed().controller.command_settings(mixed().robot), plant,
                                      mixed().initial_pose, mixed().timing));
  }
}
BENCHMARK(BM_KinematicRun40s)->Unit(benchmark::kMicrosecond);

// What `wmr run` adds before writing: the cross-track distances and the metrics.
void BM_KinematicRunWithMetrics40s(benchmark::State& state) {
  for (auto _ : state) {
    KinematicPlant plant(mixed().robot);
    benchmark::DoNotOptimize(run_plant(mixed(), plant));
  }
}
BENCHMARK(BM_KinematicRunWithMetrics40s)->Unit(benchmark::kMicrosecond);

// Formatting the 801-row CSV in memory (the sweep's per-run output cost, less the disk).
void BM_FormatCsv40s(benchmark::State& state) {
  KinematicPlant plant(mixed().robot);
  const PlantRun run = run_plant(mixed(), plant);
  for (auto _ : state) benchmark::DoNotOptimize(log_to_csv(run.log, run.cross_track));
}
BENCHMARK(BM_FormatCsv40s)->Unit(benchmark::kMicrosecond);

// The mixed scenario run for `steps` controller steps on the ideal plant, with its path
// sampled as the metrics sample it (four vertices per step). Past 40 s the carrot goes on
// straight, so a long run is a long open path.
struct LongRun {
  RunLog log;
  Polyline path;
};
LongRun long_mixed_run(std::int64_t steps) {
  Scenario s = mixed();
  s.timing.duration = static_cast<double>(steps) * s.timing.dt;
  const auto trajectory = make_trajectory(s.trajectory);
  CarrotIolController controller(s.controller.get<CarrotIolParams>());
  KinematicPlant plant(s.robot);
  return {simulate(*trajectory, controller, s.controller.command_settings(s.robot), plant,
                   s.initial_pose, s.timing),
          Polyline::sample(*trajectory, s.timing.duration, s.timing.dt / 4)};
}

// The cross-track metric: every row's distance to the path through the box tree, each query
// starting where the last one ended. Args: controller steps (8000 is 400 s; 1,000,000 is the
// longest run a scenario may ask for).
void BM_CrossTrack(benchmark::State& state) {
  const LongRun run = long_mixed_run(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(cross_track_distances(run.log, run.path));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(run.log.rows.size()));
}
BENCHMARK(BM_CrossTrack)->Arg(8000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

// Baseline: the same distances by a scan of every segment, O(rows x segments).
void BM_CrossTrackBruteForce(benchmark::State& state) {
  const LongRun run = long_mixed_run(state.range(0));
  const std::vector<Vec2>& v = run.path.vertices();
  for (auto _ : state) {
    double sum = 0.0;
    for (const LogRow& row : run.log.rows) {
      const Vec2 p = row.pose.position();
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k + 1 < v.size(); ++k) {
        const Vec2 ab = v[k + 1] - v[k];
        const double length_sq = ab.squaredNorm();
        const double along =
            length_sq > 0.0 ? std::clamp((p - v[k]).dot(ab) / length_sq, 0.0, 1.0) : 0.0;
        best = std::min(best, (p - v[k] - along * ab).squaredNorm());
      }
      sum += std::sqrt(best);
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(run.log.rows.size()));
}
BENCHMARK(BM_CrossTrackBruteForce)->Arg(8000)->Unit(benchmark::kMillisecond);

// The cross-track metric's worst case: a robot that stays near the centre of a path of many
// laps of a 2 m circle, as of a samples file (no period, so every lap is sampled), four
// vertices per row as the metric samples a run's path. Every box and segment is then about as
// far as the nearest, and proving the nearest takes a test of nearly all of them.
LongRun centre_of_laps(std::int64_t rows) {
  RunLog log;
  log.rows.resize(static_cast<std::size_t>(rows));
  // Creeping from the centre, as with controller.max_wheel_speed: 1e-6.
  for (std::size_t i = 0; i < log.rows.size(); ++i) {
    log.rows[i].pose = {1e-9 * static_cast<double>(i), 0.0, 0.0};
  }
  std::vector<Vec2> vertices;
  // 0.125 rad/s sampled every 0.0125 s: 4021 vertices a lap, so 1000 laps for a million rows.
  for (std::int64_t k = 0; k <= 4 * rows; ++k) {
    const double angle = 0.125 * 0.0125 * static_cast<double>(k);
    vertices.push_back({2.0 * std::cos(angle), 2.0 * std::sin(angle)});
  }
  return {std::move(log), Polyline(std::move(vertices))};
}

// The metric within its budget (kCrossTrackTestsPerRow): it spends the budget, then reports the
// distances absent. Args: rows (1,000,000 is the longest run a scenario may ask for).
void BM_CrossTrackCentreOfLaps(benchmark::State& state) {
  const LongRun run = centre_of_laps(state.range(0));
  CrossTrack track;
  for (auto _ : state) benchmark::DoNotOptimize(track = cross_track_distances(run.log, run.path));
  state.counters["tests_per_row"] =
      static_cast<double>(track.tests) / static_cast<double>(run.log.rows.size());
  state.counters["absent"] = track.absent;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(run.log.rows.size()));
}
BENCHMARK(BM_CrossTrackCentreOfLaps)->Arg(4000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

// Baseline: the same without a budget, as before it had one: every row tests every box and
// segment, O(rows x segments), so only the shortest of the runs above.
void BM_CrossTrackCentreOfLapsUnbudgeted(benchmark::State& state) {
  const LongRun run = centre_of_laps(state.range(0));
  CrossTrack track;
  for (auto _ : state) {
    benchmark::DoNotOptimize(track = cross_track_distances(
                                 run.log, run.path, {}, std::numeric_limits<std::uint64_t>::max()));
  }
  state.counters["tests_per_row"] =
      static_cast<double>(track.tests) / static_cast<double>(run.log.rows.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(run.log.rows.size()));
}
BENCHMARK(BM_CrossTrackCentreOfLapsUnbudgeted)->Arg(4000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace wmr
