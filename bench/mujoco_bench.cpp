// Benchmarks of the MuJoCo plant: MuJoCo's bare stepping of the model, and the 40 s mixed
// scenario in closed loop as real-time factors over CPU and wall time, with the Bullet plant
// (when built in) timed in the same benchmark so that the ratio of the two does not depend on
// the machine's load.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "experiment/run.hpp"
#include "paired_timing.hpp"
#include "plant/mujoco/mujoco_plant.hpp"
#include "scenario/load.hpp"
#include "wmr_features.hpp"
#if WMR_WITH_BULLET
#include "plant/bullet/bullet_plant.hpp"
#endif

namespace wmr {
namespace {

const Scenario& mixed() {
  static const Scenario s = load_scenario(std::string(WMR_SOURCE_DIR) + "/scenarios/mixed.yaml");
  return s;
}

constexpr double kSimulated = 40.0;  // [s], the mixed scenario's duration

MujocoPlant mujoco_plant() {
  return MujocoPlant(*mixed().model, mixed().physics, std::get<MujocoParams>(mixed().plants),
                     mixed().controller_geometry);
}

// 40 s of bare mj_step calls at constant wheel speeds after one reset (0.2 s of settling).
void BM_MujocoRawSteps40s(benchmark::State& state) {
  MujocoPlant plant = mujoco_plant();
  const auto steps = std::llround(kSimulated / std::get<MujocoParams>(mixed().plants).timestep);
  for (auto _ : state) {
    plant.reset(mixed().initial_pose);
    plant.apply({2.6, 2.4});
    plant.step_mujoco_only(steps);
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MujocoRawSteps40s)->Unit(benchmark::kMillisecond);

// What `wmr run --plant mujoco` computes before writing files (building the plant, the closed
// loop, its log and its metrics), as real-time factors: simulated seconds over the CPU seconds
// of this thread, and over wall-clock seconds, which on a shared machine include the time spent
// waiting for a core. Each is the median over the iterations. Each iteration also runs the
// Bullet plant on the same scenario, in alternating order, so that `mujoco_over_bullet` (the
// median of the per-pair ratios of CPU time) compares the two under the same load; below 1
// MuJoCo is cheaper.
void BM_MujocoMixedRunRealTimeFactor(benchmark::State& state) {
  std::vector<double> cpu_factors;
  std::vector<double> wall_factors;
  const auto mujoco_run = [&] {
    const bench::Seconds s = bench::seconds_of([] {
      MujocoPlant plant = mujoco_plant();
      benchmark::DoNotOptimize(run_plant(mixed(), plant));
    });
    cpu_factors.push_back(kSimulated / s.cpu);
    wall_factors.push_back(kSimulated / s.wall);
  };
#if WMR_WITH_BULLET
  bench::PairedRatio pairs;
  for (auto _ : state) {
    pairs.time_pair(mujoco_run, [] {
      BulletPlant plant(*mixed().model, mixed().physics, mixed().controller_geometry);
      benchmark::DoNotOptimize(run_plant(mixed(), plant));
    });
  }
  pairs.report(state, "mujoco_over_bullet", "mujoco_ms", "bullet_ms");
  state.counters["bullet_real_time_factor_cpu"] = 1e3 * kSimulated / state.counters["bullet_ms"];
#else
  for (auto _ : state) mujoco_run();
#endif
  state.counters["real_time_factor_cpu"] = bench::median(cpu_factors);
  state.counters["real_time_factor_cpu_min"] =
      *std::min_element(cpu_factors.begin(), cpu_factors.end());
  state.counters["real_time_factor"] = bench::median(wall_factors);
  state.counters["real_time_factor_min"] =
      *std::min_element(wall_factors.begin(), wall_factors.end());
}
BENCHMARK(BM_MujocoMixedRunRealTimeFactor)->Unit(benchmark::kMillisecond)->Iterations(20);

// The TurtleBot3 Burger (a 28 g wheel, MuJoCo's defaults following it: implicit at 1 ms)
// on its 40 s circle, as the CPU milliseconds of one run on each engine, each paired with the
// shipped robot on the same scenario (its own model swapped in) so that `burger_over_shipped`
// says what the light robot costs against the robot the defaults were first made for. The
// target (docs/your-robot.md) is under 1 s of CPU per engine for the 40 s.
const Scenario& burger() {
  static const Scenario s =
      load_scenario(std::string(WMR_SOURCE_DIR) + "/scenarios/turtlebot3_circle.yaml");
  return s;
}
const Scenario& shipped_on_the_circle() {
  static const Scenario s =
      load_scenario(std::string(WMR_SOURCE_DIR) + "/scenarios/turtlebot3_circle.yaml",
                    {{"robot.model", "models/diff_drive.urdf"},
                     {"controller.max_wheel_speed", "30"},
                     {"physics.wheel_effort", "1"}});
  return s;
}

template <class Run>
void paired_against_shipped(benchmark::State& state, const Run& run) {
  bench::PairedRatio pairs;
  for (auto _ : state) {
    pairs.time_pair([&] { run(burger()); }, [&] { run(shipped_on_the_circle()); });
  }
  pairs.report(state, "burger_over_shipped", "burger_ms", "shipped_ms");
}

void BM_TurtleBot3CircleMujoco40s(benchmark::State& state) {
  paired_against_shipped(state, [](const Scenario& s) {
    MujocoPlant plant(*s.model, s.physics, std::get<MujocoParams>(s.plants), s.controller_geometry);
    benchmark::DoNotOptimize(run_plant(s, plant));
  });
}
BENCHMARK(BM_TurtleBot3CircleMujoco40s)->Unit(benchmark::kMillisecond)->Iterations(6);

#if WMR_WITH_BULLET
void BM_TurtleBot3CircleBullet40s(benchmark::State& state) {
  paired_against_shipped(state, [](const Scenario& s) {
    BulletPlant plant(*s.model, s.physics, s.controller_geometry);
    benchmark::DoNotOptimize(run_plant(s, plant));
  });
}
BENCHMARK(BM_TurtleBot3CircleBullet40s)->Unit(benchmark::kMillisecond)->Iterations(6);
#endif

}  // namespace
}  // namespace wmr
