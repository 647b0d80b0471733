#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "core/stop.hpp"
#include "scenario/scenario.hpp"
#include "sim/plant_run.hpp"

namespace wmr {

/// Whether run_refined checks the step of physics plant `name`: physics.step_refinement is auto
/// and the scenario leaves the plant's step to its default.
bool refines_step(const Scenario& scenario, std::string_view name);

/// How far `finer`, the run at half of `step` [s], is from `run` over the whole run.
StepHalfCheck half_step_check(const PlantRun& run, const PlantRun& finer, double step);

/// Runs plant `name` of `scenario` through `run_at` and, where physics.step_refinement is auto
/// and the scenario leaves the plant's step to its default, checks that step: the run is made
/// again at half the step, and while that moves it by more than physics.step_tolerance RMS, the
/// half-step run becomes the run and is checked in turn, at most physics.max_step_halvings
/// times. The run kept is the coarsest that passed its check (or, where none did, the finest
/// one made: StepRefinementRecord::checked() says whether its own check was made), with
/// PlantRun::refinement saying what was tried.
///
/// Why the run decides and not the robot: on the mixed path Bullet's default 1/240 s is within
/// a millimetre of a ten times finer step with 1 N m motors and 36 mm off with 0.5 N m, where a
/// torque-bound heading swing at the last corner amplifies the step's damping; no rule from
/// the robot alone sees where that edge lies (docs/physics.md).
///
/// Refining stops unconverged, with a warning, where the half-step distance stops shrinking (the
/// run's outcome is sensitive to its step, as in a chaotic band), where a finer run stops early,
/// or where it would pass the run budget (check_run_budget, given as `within_budget`).
PlantRun run_refined(const Scenario& scenario, const std::string& name,
                     const std::function<PlantRun(const Scenario&)>& run_at,
                     const std::function<bool(const Scenario&)>& within_budget,
                     const StopToken& stop);

/// The line a refined or unconverged run prints and keeps in summary.json: "the default
/// physics.dt = 0.004167 s moved the run by 19.1 mm RMS at half the step; kept 0.0002604 s (4
/// halvings), which its half step moves by 0.69 mm".
std::string describe_refinement(const StepRefinementRecord& record);

}  // namespace wmr
