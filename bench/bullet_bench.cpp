// Benchmarks of the Bullet plant. The baseline is Bullet's own stepping of the same model in
// the same run; the closed loop is reported against it.
#include <benchmark/benchmark.h>

#include "experiment/run.hpp"
#include "plant/bullet/bullet_plant.hpp"
#include "scenario/load.hpp"
#include "sim/simulation.hpp"

namespace wmr {
namespace {

const Scenario& mixed() {
  static const Scenario s = load_scenario(std::string(WMR_SOURCE_DIR) + "/scenarios/mixed.yaml");
  return s;
}

constexpr long long kStepsPer40s = 40'000;  // at the default 1 ms physics step

// Every benchmark here includes one reset (building the world and settling it for 0.2 s, 200
// steps), since a closed-loop run starts with one.

// 40 s of stepping at constant wheel speeds after one reset: Bullet's bare stepSimulation
// (the baseline), or the plant's own stepping with its damping, torque and odometry work.
void step_40s(benchmark::State& state, bool bare) {
  BulletPlant plant(*mixed().model, mixed().physics, mixed().controller_geometry);
  for (auto _ : state) {
    plant.reset(mixed().initial_pose);
    plant.apply({2.6, 2.4});
    if (bare) {
      plant.step_bullet_only(kStepsPer40s);
    } else {
      plant.step_physics(kStepsPer40s);
    }
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(kStepsPer40s),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}

void BM_BulletRawSteps40s(benchmark::State& state) { step_40s(state, true); }
BENCHMARK(BM_BulletRawSteps40s)->Unit(benchmark::kMillisecond);

void BM_BulletPlantSteps40s(benchmark::State& state) { step_40s(state, false); }
BENCHMARK(BM_BulletPlantSteps40s)->Unit(benchmark::kMillisecond);

// The whole 40 s mixed scenario in closed loop: reference, controller, 40 000 physics steps
// and the 801-row log with the plant's channels.
void BM_BulletMixedClosedLoop40s(benchmark::State& state) {
  const auto trajectory = make_trajectory(mixed().trajectory);
  CarrotIolController controller(mixed().controller.get<CarrotIolParams>(),
                                 mixed().controller_geometry);
  BulletPlant plant(*mixed().model, mixed().physics, mixed().controller_geometry);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        simulate(*trajectory, controller, plant, mixed().initial_pose, mixed().timing));
  }
}
BENCHMARK(BM_BulletMixedClosedLoop40s)->Unit(benchmark::kMillisecond);

// What `wmr run --plant bullet` computes before writing files: the run plus its metrics.
void BM_BulletMixedRunWithMetrics40s(benchmark::State& state) {
  for (auto _ : state) {
    BulletPlant plant(*mixed().model, mixed().physics, mixed().controller_geometry);
    benchmark::DoNotOptimize(run_plant(mixed(), plant));
  }
}
BENCHMARK(BM_BulletMixedRunWithMetrics40s)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace wmr
