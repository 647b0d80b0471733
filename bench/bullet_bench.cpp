// Benchmarks of the Bullet plant. The baseline is Bullet's own stepping of the same model in
// the same run; the closed loop is reported against it. The default physics is also timed
// against the configuration it replaced (1 ms, 30 iterations, Bullet's world-fixed friction
// rows, no warm starting), alternately in each iteration so that both see the same machine.
#include <benchmark/benchmark.h>

#include <chrono>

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

// The previous defaults, for the side-by-side cost.
const Scenario& mixed_old_physics() {
  static const Scenario s = load_scenario(std::string(WMR_SOURCE_DIR) + "/scenarios/mixed.yaml",
                                          {{"physics.dt", "0.001"},
                                           {"physics.solver_iterations", "30"},
                                           {"physics.contact_frame", "world"},
                                           {"physics.warm_start", "false"}});
  return s;
}

// 40 s of physics steps at the scenario's (default) step.
long long steps_per_40s() { return std::llround(40.0 / mixed().physics.dt); }

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The scenario's whole 40 s closed loop on `plant` (built for it), which it resets first.
RunLog closed_loop_40s(const Scenario& scenario, BulletPlant& plant) {
  const auto trajectory = make_trajectory(scenario.trajectory);
  CarrotIolController controller(scenario.controller.get<CarrotIolParams>(),
                                 scenario.controller_geometry);
  return simulate(*trajectory, controller, plant, scenario.initial_pose, scenario.timing);
}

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
      plant.step_bullet_only(steps_per_40s());
    } else {
      plant.step_physics(steps_per_40s());
    }
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps_per_40s()),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}

void BM_BulletRawSteps40s(benchmark::State& state) { step_40s(state, true); }
BENCHMARK(BM_BulletRawSteps40s)->Unit(benchmark::kMillisecond);

void BM_BulletPlantSteps40s(benchmark::State& state) { step_40s(state, false); }
BENCHMARK(BM_BulletPlantSteps40s)->Unit(benchmark::kMillisecond);

// The whole 40 s mixed scenario in closed loop: reference, controller, 9600 physics steps of
// 1/240 s and the 801-row log with the plant's channels.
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

// The 40 s mixed closed loop at the default physics and at the previous defaults, one after
// the other in every iteration. cost_ratio is the default's time over the old one's (the
// target is at most 0.2).
void BM_BulletMixedDefaultVsOldPhysics40s(benchmark::State& state) {
  const Scenario& old_physics = mixed_old_physics();
  BulletPlant plant(*mixed().model, mixed().physics, mixed().controller_geometry);
  BulletPlant old_plant(*old_physics.model, old_physics.physics, old_physics.controller_geometry);
  double default_seconds = 0.0;
  double old_seconds = 0.0;
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(closed_loop_40s(mixed(), plant));
    default_seconds += seconds_since(start);
    start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(closed_loop_40s(old_physics, old_plant));
    old_seconds += seconds_since(start);
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["default_ms"] = 1e3 * default_seconds / n;
  state.counters["old_ms"] = 1e3 * old_seconds / n;
  state.counters["cost_ratio"] = default_seconds / old_seconds;
}
BENCHMARK(BM_BulletMixedDefaultVsOldPhysics40s)->Unit(benchmark::kMillisecond);

// The 40 s mixed closed loop against Bullet's bare stepSimulation for as many steps on the same
// model (one reset each), one after the other in every iteration. overhead_ratio is the closed
// loop's time over the bare steps' (the target is at most 1.15): what the plant, controller,
// reference and log add to the engine's own work.
void BM_BulletClosedLoopVsBareSteps40s(benchmark::State& state) {
  BulletPlant plant(*mixed().model, mixed().physics, mixed().controller_geometry);
  BulletPlant bare(*mixed().model, mixed().physics, mixed().controller_geometry);
  double loop_seconds = 0.0;
  double bare_seconds = 0.0;
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(closed_loop_40s(mixed(), plant));
    loop_seconds += seconds_since(start);
    start = std::chrono::steady_clock::now();
    bare.reset(mixed().initial_pose);
    bare.apply({2.6, 2.4});
    bare.step_bullet_only(steps_per_40s());
    bare_seconds += seconds_since(start);
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["closed_loop_ms"] = 1e3 * loop_seconds / n;
  state.counters["bare_steps_ms"] = 1e3 * bare_seconds / n;
  state.counters["overhead_ratio"] = loop_seconds / bare_seconds;
}
BENCHMARK(BM_BulletClosedLoopVsBareSteps40s)->Unit(benchmark::kMillisecond);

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
