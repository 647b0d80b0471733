// Benchmarks of the MuJoCo plant: MuJoCo's bare stepping of the model, and the 40 s mixed
// scenario in closed loop as a real-time factor, with the Bullet plant (when built in) timed
// in the same benchmark so that the ratio of the two does not depend on the machine's load.
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>

#include "experiment/run.hpp"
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
  return MujocoPlant(*mixed().model, mixed().physics, mixed().mujoco, mixed().controller_geometry);
}

// 40 s of bare mj_step calls at constant wheel speeds after one reset (0.2 s of settling).
void BM_MujocoRawSteps40s(benchmark::State& state) {
  MujocoPlant plant = mujoco_plant();
  const auto steps = std::llround(kSimulated / mixed().mujoco.timestep);
  for (auto _ : state) {
    plant.reset(mixed().initial_pose);
    plant.apply({2.6, 2.4});
    plant.step_mujoco_only(steps);
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MujocoRawSteps40s)->Unit(benchmark::kMillisecond);

// Wall and CPU seconds that `work` takes. On a shared machine the wall time includes waiting
// for a core; the CPU time (of this thread) does not.
struct Seconds {
  double wall = 0.0;
  double cpu = 0.0;
  Seconds& operator+=(const Seconds& other) {
    wall += other.wall;
    cpu += other.cpu;
    return *this;
  }
};

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

template <class Work>
Seconds seconds_of(Work work) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  work();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(),
          thread_cpu_seconds() - cpu_start};
}

// What `wmr run --plant mujoco` computes before writing files (the closed loop, its log and
// its metrics), as a real-time factor: simulated over wall seconds, and over CPU seconds.
// Each iteration also runs the Bullet plant on the same scenario, so `mujoco_over_bullet` is
// the cost ratio of the two (CPU time) measured under the same load; below 1 MuJoCo is
// cheaper.
void BM_MujocoMixedRunRealTimeFactor(benchmark::State& state) {
  Seconds mujoco;
  Seconds bullet;
  for (auto _ : state) {
    mujoco += seconds_of([] {
      MujocoPlant plant = mujoco_plant();
      benchmark::DoNotOptimize(run_plant(mixed(), plant));
    });
#if WMR_WITH_BULLET
    state.PauseTiming();
    bullet += seconds_of([] {
      BulletPlant plant(*mixed().model, mixed().physics, mixed().controller_geometry);
      benchmark::DoNotOptimize(run_plant(mixed(), plant));
    });
    state.ResumeTiming();
#endif
  }
  const double simulated = kSimulated * static_cast<double>(state.iterations());  // [s]
  state.counters["real_time_factor"] = simulated / mujoco.wall;
  state.counters["real_time_factor_cpu"] = simulated / mujoco.cpu;
  if (bullet.cpu > 0.0) {
    state.counters["bullet_real_time_factor_cpu"] = simulated / bullet.cpu;
    state.counters["mujoco_over_bullet"] = mujoco.cpu / bullet.cpu;
  }
}
BENCHMARK(BM_MujocoMixedRunRealTimeFactor)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace wmr
