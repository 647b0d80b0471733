#include "experiment/run.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/text.hpp"
#include "experiment/scenario_checks.hpp"
#include "experiment/step_refinement.hpp"
#include "plant/plant_set.hpp"
#include "plant/sensed_plant.hpp"
#include "scenario/physics_steps.hpp"
#include "sim/physics_warnings.hpp"
#include "sim/simulation.hpp"
#include "trajectory/polyline.hpp"

namespace wmr {

namespace {

// The reference path is sampled four times per controller period for the cross-track
// distance: at 0.25 m/s and dt = 0.05 s that is a vertex every 3 mm, so cutting a sharp
// corner costs under 2 mm.
constexpr int kPathSamplesPerStep = 4;

PlantSetup plant_setup(const Scenario& scenario, const StopToken& stop) {
  return {scenario.model.get(),
          scenario.robot,
          scenario.controller_geometry,
          scenario.physics,
          stop,
          scenario.plants,
          scenario.robot_params.motor_time_constant};
}

}  // namespace

std::vector<std::string> plant_choices() {
  std::vector<std::string> choices;
  for (const PlantEntry& kind : builtin_plants().kinds()) choices.push_back(kind.name);
  choices.emplace_back("both");
  choices.emplace_back("all");
  return choices;
}

std::vector<std::string> parse_plant_names(const std::vector<std::string>& names) {
  const PlantRegistry& registry = builtin_plants();
  std::vector<bool> chosen(registry.kinds().size(), false);
  const auto choose = [&](std::string_view name) {
    const PlantEntry* kind = registry.find(name);
    if (!kind) {
      std::string known;
      for (const std::string& choice : plant_choices())
        known += (known.empty() ? "" : ", ") + choice;
      const bool listed = find_plant_declaration(name) != nullptr;
      throw InputError("--plant: " +
                       (listed ? "the " + std::string(name) + " plant is not built into this wmr"
                               : "unknown plant \"" + shown(std::string(name)) + "\"") +
                       "; expected one of " + known);
    }
    chosen[static_cast<std::size_t>(kind - registry.kinds().data())] = true;
  };
  for (const std::string& name : names) {
    if (name == "all") {
      for (std::size_t i = 0; i < chosen.size(); ++i) {
        const PlantDeclaration* declared = find_plant_declaration(registry.kinds()[i].name);
        if (declared && declared->in_all) chosen[i] = true;
      }
    } else if (name == "both") {
      for (std::string_view part : kBothPlants) choose(part);
    } else {
      choose(name);
    }
  }
  std::vector<std::string> plants;
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    if (chosen[i]) plants.push_back(registry.kinds()[i].name);
  }
  if (plants.empty()) throw InputError("--plant: give at least one plant");
  return plants;
}

std::unique_ptr<Plant> make_plant(const std::string& name, const Scenario& scenario,
                                  const StopToken& stop) {
  const PlantEntry* kind = builtin_plants().find(name);
  if (!kind) throw std::logic_error("no plant called " + name);
  std::unique_ptr<Plant> plant = kind->make(plant_setup(scenario, stop));
  // A physics plant dead-reckons at its own step; the kinematic one is given odometry here,
  // read once a controller period, as are all plants whose encoders the scenario models.
  const SensorParams& sensors = scenario.sensors;
  const bool read_encoders =
      sensors.encoders() || (scenario.physics.feedback == Feedback::kOdometry && !kind->physics);
  if (!read_encoders && !sensors.active()) return plant;
  return std::make_unique<SensedPlant>(std::move(plant), sensors, scenario.controller_geometry,
                                       read_encoders);
}

PlantRun run_plant(const Scenario& scenario, Plant& plant, bool record_snapshots,
                   const StopToken& stop, const Progress& progress,
                   const ControllerFactory& make_own) {
  const auto trajectory = make_trajectory(scenario.trajectory);
  const auto controller =
      make_own ? make_own(scenario, *trajectory)
               : make_controller(scenario.controller, scenario.controller_geometry, *trajectory);
  PlantRun run;
  // Every plant gets the command after the drive's limits, as a real robot's motors would.
  run.log = simulate(*trajectory, *controller,
                     scenario.controller.command_settings(scenario.controller_geometry), plant,
                     scenario.initial_pose, scenario.timing, record_snapshots, stop, progress);
  const Polyline path = Polyline::sample(*trajectory, scenario.timing.duration,
                                         scenario.timing.dt / kPathSamplesPerStep);
  CrossTrack track = cross_track_distances(run.log, path, stop);
  run.cross_track = std::move(track.distances);
  run.metrics =
      compute_metrics(run.log, run.cross_track, scenario.timing.duration, scenario.metrics, stop);
  run.channels = summarise_channels(run.log);
  run.warnings = physics_warnings(run);
  if (track.absent) run.warnings.push_back(cross_track_absent_warning(run.log));
  return run;
}

namespace {

// check_run_budget as a question: whether a run of `plant` stays within the budget.
bool within_run_budget(const Scenario& scenario, const std::string& plant) {
  try {
    check_run_budget(scenario, {plant});
    return true;
  } catch (const InputError&) {
    return false;
  }
}

// A run of `plant` that needs `steps` physics steps of `step` past the budget.
[[noreturn]] void refuse_budget(const Scenario& scenario, const std::string& plant,
                                const PlantStep& step, double steps) {
  throw InputError(shown(scenario.source.string(), 200) + ": " + step.step_key + ": the " + plant +
                   " run needs " + describe_count(steps) +
                   " physics steps (physics.settle_time and duration over " + step.step_key +
                   "); the limit is " + std::to_string(kMaxPhysicsSteps) +
                   (step.own ? "; " + step.step_key + " is " + format_number(step.step) +
                                   " s, by default shorter where the wheels may slide "
                                   "(wmr keys)"
                             : std::string()));
}

}  // namespace

void check_run_budget(const Scenario& scenario, const std::vector<std::string>& plants) {
  for (const std::string& name : plants) {
    const PlantEntry* kind = builtin_plants().find(name);
    if (!kind || !kind->physics) continue;
    const PlantStep step = plant_step(scenario, name);
    const double steps = physics_step_count(scenario.physics, scenario.timing.duration, step.step);
    if (!(steps <= static_cast<double>(kMaxPhysicsSteps)))
      refuse_budget(scenario, name, step, steps);
    if (!(steps * step.iterations <= kMaxSolverIterations)) {
      throw InputError(shown(scenario.source.string(), 200) + ": " + step.iterations_key +
                       ": the " + name + " run needs " + describe_count(steps * step.iterations) +
                       " solver iterations (" + describe_count(steps) + " physics steps of " +
                       std::to_string(step.iterations) + "); the limit is " +
                       describe_count(kMaxSolverIterations));
    }
  }
}

void check_plants_build(const Scenario& scenario, const std::vector<std::string>& plants,
                        const StopToken& stop) {
  for (const std::string& name : plants) {
    const PlantEntry* kind = builtin_plants().find(name);
    if (kind && kind->check) kind->check(plant_setup(scenario, stop));
  }
  // A check that ended as the stop came must not pass for a whole one.
  stop.throw_if_stopped();
}

ScenarioRun run_scenario(const Scenario& scenario, const std::vector<std::string>& plants,
                         bool record_snapshots, const StopToken& stop, const Progress& progress,
                         const ControllerFactory& controller) {
  check_run_budget(scenario, plants);
  ScenarioRun run;
  run.warnings = scenario_warnings(scenario, stop);
  for (const std::string& name : plants) {
    const PlantEntry* kind = builtin_plants().find(name);
    const auto run_at = [&](const Scenario& s) {
      const auto plant = make_plant(name, s, stop);
      return run_plant(s, *plant, record_snapshots, stop, progress, controller);
    };
    const auto within_budget = [&](const Scenario& s) { return within_run_budget(s, name); };
    run.plants.push_back(kind->physics ? run_refined(scenario, name, run_at, within_budget, stop)
                                       : run_at(scenario));
    run.plants.back().engine = kind->engine();
    run.plants.back().physics = kind->physics;
  }
  if (!run.plants.empty()) run.pairs = compare_all(run.plants, run.plants[0].metrics.transient);
  return run;
}

Scenario with_half_step(const Scenario& scenario, const std::string& plant) {
  return with_step(scenario, plant, 0.5 * plant_step(scenario, plant).step);
}

void check_step_budgets(const Scenario& scenario, const std::vector<std::string>& plants) {
  for (const std::string& name : plants) {
    const PlantEntry* kind = builtin_plants().find(name);
    if (kind && kind->physics) check_run_budget(with_half_step(scenario, name), {name});
  }
}

void check_steps(const Scenario& scenario, ScenarioRun& run, const StopToken& stop) {
  run.checked_steps = true;
  for (PlantRun& original : run.plants) {
    if (!original.physics) continue;
    const std::string& name = original.log.plant;
    const PlantStep step = plant_step(scenario, name);
    const std::optional<StepRefinementRecord>& refined = original.refinement;
    if (refined && refined->checked()) {
      // The refinement checked the kept run at half its step already.
      const StepHalfCheck& last = refined->checks.back();
      run.step_checks.push_back({name, refined->step_key, last.step, last.rms_position_gap,
                                 last.max_position_gap, refined->tolerance});
      continue;
    }
    // The kept run's own step: a refinement may have stopped on a finer step it did not check.
    const Scenario at_step = refined ? with_step(scenario, name, refined->step) : scenario;
    const double kept_step = plant_step(at_step, name).step;
    const Scenario halved = with_half_step(at_step, name);
    const double tolerance = scenario.physics.step_tolerance;
    StepCheck check{name, step.step_key, kept_step, 0.0, 0.0, tolerance};
    const std::string where = check.half_step_setting() + " the run ";
    // check_step_budgets refused the default's half step before the run; a refined step's
    // half may be past the budget, which is no reason to lose the run made.
    if (!within_run_budget(halved, name)) {
      original.warnings.push_back(where + "was not made: it would pass the run budget");
      continue;
    }
    const auto plant = make_plant(name, halved, stop);
    const PlantRun finer = run_plant(halved, *plant, false, stop);
    if (finer.log.failure) {
      // Only the rows both runs have could be compared: no figure that would look like one.
      original.warnings.push_back(where + "stopped early: " + *finer.log.failure);
      continue;
    }
    const StepHalfCheck moved = half_step_check(original, finer, kept_step);
    check.rms_position_gap = moved.rms_position_gap;
    check.max_position_gap = moved.max_position_gap;
    if (!(check.rms_position_gap <= tolerance)) {
      original.warnings.push_back(
          where + "moves by " + format_significant(check.rms_position_gap, 3) + " m RMS (over " +
          format_number(tolerance) + " m): its step is not converged here; a smaller " +
          step.step_key + " gives a truer run");
    }
    run.step_checks.push_back(check);
  }
}

std::size_t progress_units(const Scenario& scenario, const std::vector<std::string>& plants) {
  // A physics plant whose default step is refined runs at least twice: the run and its check.
  // Further halvings are not known before the run; the progress stays full while they run.
  std::size_t runs = 0;
  for (const std::string& name : plants) {
    const PlantEntry* kind = builtin_plants().find(name);
    runs += kind && kind->physics && refines_step(scenario, name) ? 2 : 1;
  }
  return step_count(scenario.timing) * runs;
}

}  // namespace wmr
