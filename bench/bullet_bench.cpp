// Benchmarks of the Bullet plant. The baseline is Bullet's own stepping of the same model in
// the same run; the closed loop is reported against it. The default physics is also timed
// against the configuration it replaced (1 ms, 30 iterations, Bullet's world-fixed friction
// rows, no warm starting), and the Coulomb friction block against Bullet's row-by-row update.
// The ratios are medians of per-pair ratios of CPU time, the two
// sides of each pair run one after the other in alternating order (bench/paired_timing.hpp).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "experiment/run.hpp"
#include "paired_timing.hpp"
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

// The default physics with Bullet's own row-by-row friction update instead of the Coulomb block.
const Scenario& mixed_row_friction() {
  static const Scenario s = load_scenario(std::string(WMR_SOURCE_DIR) + "/scenarios/mixed.yaml",
                                          {{"physics.friction_solve", "rows"}});
  return s;
}

// 40 s of physics steps at the scenario's (default) step.
long long steps_per_40s() { return std::llround(40.0 / mixed().physics.dt); }

// The scenario's whole 40 s closed loop on `plant` (built for it), which it resets first.
RunLog closed_loop_40s(const Scenario& scenario, BulletPlant& plant) {
  const auto trajectory = make_trajectory(scenario.trajectory);
  CarrotIolController controller(scenario.controller.get<CarrotIolParams>());
  return simulate(*trajectory, controller,
                  scenario.controller.command_settings(scenario.controller_geometry), plant,
                  scenario.initial_pose, scenario.timing);
}

// Every benchmark here includes one reset (building the world and settling it for 0.2 s, 200
// steps), since a closed-loop run starts with one.

// 40 s of stepping at constant wheel speeds after one reset: Bullet's bare stepping (the
// baseline), or the plant's own stepping with its torque, odometry and fault bookkeeping.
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
  CarrotIolController controller(mixed().controller.get<CarrotIolParams>());
  BulletPlant plant(*mixed().model, mixed().physics, mixed().controller_geometry);
  for (auto _ : state) {
    benchmark::DoNotOptimize(simulate(
        *trajectory, controller, mixed().controller.command_settings(mixed().controller_geometry),
        plant, mixed().initial_pose, mixed().timing));
  }
}
BENCHMARK(BM_BulletMixedClosedLoop40s)->Unit(benchmark::kMillisecond);

// The 40 s mixed closed loop at the default physics and at the previous defaults, one pair per
// iteration. cost_ratio is the median over the pairs of the default's CPU time over the old
// one's (the target is at most 0.2).
void BM_BulletMixedDefaultVsOldPhysics40s(benchmark::State& state) {
  const Scenario& old_physics = mixed_old_physics();
  BulletPlant plant(*mixed().model, mixed().physics, mixed().controller_geometry);
  BulletPlant old_plant(*old_physics.model, old_physics.physics, old_physics.controller_geometry);
  bench::PairedRatio pairs;
  for (auto _ : state) {
    pairs.time_pair([&] { benchmark::DoNotOptimize(closed_loop_40s(mixed(), plant)); },
                    [&] { benchmark::DoNotOptimize(closed_loop_40s(old_physics, old_plant)); });
  }
  pairs.report(state, "cost_ratio", "default_ms", "old_ms");
}
// An even number of pairs, so that each side runs first equally often.
BENCHMARK(BM_BulletMixedDefaultVsOldPhysics40s)->Unit(benchmark::kMillisecond)->Iterations(8);

// The 40 s mixed closed loop with the Coulomb friction block (the default) and with Bullet's
// row-by-row update, one pair per iteration: cost_ratio is the median of the per-pair ratios of
// CPU time (the target is at most 1.2).
void BM_BulletMixedCoulombVsRowFriction40s(benchmark::State& state) {
  BulletPlant plant(*mixed().model, mixed().physics, mixed().controller_geometry);
  BulletPlant rows_plant(*mixed_row_friction().model, mixed_row_friction().physics,
                         mixed_row_friction().controller_geometry);
  bench::PairedRatio pairs;
  for (auto _ : state) {
    pairs.time_pair(
        [&] { benchmark::DoNotOptimize(closed_loop_40s(mixed(), plant)); },
        [&] { benchmark::DoNotOptimize(closed_loop_40s(mixed_row_friction(), rows_plant)); });
  }
  pairs.report(state, "cost_ratio", "coulomb_ms", "rows_ms");
}
BENCHMARK(BM_BulletMixedCoulombVsRowFriction40s)->Unit(benchmark::kMillisecond)->Iterations(10);

// The 40 s mixed closed loop against Bullet's bare stepSimulation driven by the same wheel
// commands: the closed loop's own, logged once before the timing, held for a controller period
// each as the loop holds them. Both sides start with one reset and take the same 9,648 steps
// of the same robot through the same manoeuvres, so the difference is what the plant's per-step
// bookkeeping, the controller, the reference and the log add to the engine's own work. One pair
// per iteration; overhead_ratio is the median of the per-pair ratios of CPU time (the target is
// at most 1.15). replay_end_gap_mm is how far the replay's end lies from the closed loop's: 0
// when the two sides drove exactly the same path.
void BM_BulletClosedLoopVsBareSteps40s(benchmark::State& state) {
  BulletPlant plant(*mixed().model, mixed().physics, mixed().controller_geometry);
  BulletPlant bare(*mixed().model, mixed().physics, mixed().controller_geometry);
  const RunLog logged = closed_loop_40s(mixed(), plant);
  std::vector<WheelSpeeds> commands;
  // The last row's command is computed but never applied.
  for (std::size_t k = 0; k + 1 < logged.rows.size(); ++k) {
    commands.push_back(logged.rows[k].command.wheels);
  }
  const long long steps_per_period = std::llround(mixed().timing.dt / mixed().physics.dt);
  const auto replay = [&] {
    bare.reset(mixed().initial_pose);
    for (const WheelSpeeds& c : commands) {
      bare.apply(c);
      bare.step_bullet_only(steps_per_period);
    }
  };
  replay();
  const Pose2 end = logged.rows.back().pose;
  const Pose2 replayed = bare.pose();
  bench::PairedRatio pairs;
  for (auto _ : state) {
    pairs.time_pair([&] { benchmark::DoNotOptimize(closed_loop_40s(mixed(), plant)); }, replay);
  }
  pairs.report(state, "overhead_ratio", "closed_loop_ms", "bare_steps_ms");
  state.counters["replay_end_gap_mm"] = 1e3 * std::hypot(replayed.x - end.x, replayed.y - end.y);
}
BENCHMARK(BM_BulletClosedLoopVsBareSteps40s)->Unit(benchmark::kMillisecond)->Iterations(20);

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
