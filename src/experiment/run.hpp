#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/progress.hpp"
#include "core/stop.hpp"
#include "plant/plant.hpp"
#include "plant/registry.hpp"
#include "scenario/scenario.hpp"
#include "sim/plant_run.hpp"

namespace wmr {

/// The plants a --plant list names, in the registry's order (builtin_plants(), plant/registry.hpp),
/// without repeats. Besides the plants' names it takes `both` (the pair src/plant/list.cmake
/// names, the ideal and the first physics robot) and `all` (every plant built in that joins it).
/// Throws InputError on an unknown or missing plant.
std::vector<std::string> parse_plant_names(const std::vector<std::string>& names);

/// The --plant words: every plant built in, then `both` and `all`.
std::vector<std::string> plant_choices();

/// A fresh plant of that name for the scenario's robot.
std::unique_ptr<Plant> make_plant(const std::string& name, const Scenario& scenario,
                                  const StopToken& stop = {});

/// Makes the controller of a run in place of the scenario's `controller.type`, for code that
/// brings its own (the Python module's user controllers). The drive limits, the logs and the
/// metrics are the same as for a built-in controller.
using ControllerFactory =
    std::function<std::unique_ptr<Controller>(const Scenario&, const Trajectory&)>;

/// Runs the scenario's closed loop on `plant` and computes its metrics. With
/// `record_snapshots` the log keeps the robot's configuration per row, for frames. Each
/// controller step advances `progress` by one. An empty `controller` runs the scenario's own.
PlantRun run_plant(const Scenario& scenario, Plant& plant, bool record_snapshots = false,
                   const StopToken& stop = {}, const Progress& progress = {},
                   const ControllerFactory& controller = {});

/// Throws InputError when a run of the scenario on these plants would take more than
/// kMaxPhysicsSteps physics steps, or more than kMaxSolverIterations solver iterations over
/// them: refused before any work, however small physics.dt or large the iterations are.
void check_run_budget(const Scenario& scenario, const std::vector<std::string>& plants);

/// Throws InputError where an engine refuses the robot as the scenario describes it (a plant's
/// PlantEntry::check): what `wmr validate` and `wmr run` check before any work.
/// A check stops for `stop` (Interrupted): MuJoCo's compile of a large robot takes seconds.
void check_plants_build(const Scenario& scenario, const std::vector<std::string>& plants,
                        const StopToken& stop = {});

/// Runs the scenario on each plant (after check_run_budget), and the gap of every pair of them.
/// Advances `progress` once per controller step of each plant: progress_units() in all.
ScenarioRun run_scenario(const Scenario& scenario, const std::vector<std::string>& plants,
                         bool record_snapshots = false, const StopToken& stop = {},
                         const Progress& progress = {}, const ControllerFactory& controller = {});

/// `scenario` with the physics step of `plant` halved (physics.dt, or the plant's own step key).
Scenario with_half_step(const Scenario& scenario, const std::string& plant);

/// check_run_budget for the half-step reruns of check_steps (a half step doubles the steps):
/// called before any work, so that a run is not made only to be refused afterwards.
void check_step_budgets(const Scenario& scenario, const std::vector<std::string>& plants);

/// Reruns each physics plant of `run` (run_scenario's, of `scenario`) at half its physics step
/// and fills run.step_checks with how far each run moved; a plant that moved more than
/// physics.step_tolerance RMS gets a warning naming its step's key, and one whose rerun stopped
/// early a warning saying so (and no figure).
void check_steps(const Scenario& scenario, ScenarioRun& run, const StopToken& stop = {});

/// The units of work run_scenario() reports: the controller steps of every plant.
std::size_t progress_units(const Scenario& scenario, const std::vector<std::string>& plants);

}  // namespace wmr
