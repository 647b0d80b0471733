#include "experiment/step_refinement.hpp"

#include <cmath>
#include <limits>

#include "core/format.hpp"
#include "scenario/physics_steps.hpp"

namespace wmr {

namespace {

std::string millimetres(double metres) { return format_significant(1000.0 * metres, 3) + " mm"; }

std::string seconds(double step) { return format_significant(step, 4) + " s"; }

}  // namespace

bool refines_step(const Scenario& scenario, std::string_view name) {
  return scenario.physics.step_refinement == StepRefinement::kAuto && default_step(scenario, name);
}

StepHalfCheck half_step_check(const PlantRun& run, const PlantRun& finer, double step) {
  StepHalfCheck check{step, 0.0, 0.0};
  for (const MetricField& f : compare_runs(run, finer, run.metrics.transient).fields()) {
    if (f.name == "rms_position_gap") check.rms_position_gap = f.value;
    if (f.name == "max_position_gap") check.max_position_gap = f.value;
  }
  return check;
}

PlantRun run_refined(const Scenario& scenario, const std::string& name,
                     const std::function<PlantRun(const Scenario&)>& run_at,
                     const std::function<bool(const Scenario&)>& within_budget,
                     const StopToken& stop) {
  PlantRun kept = run_at(scenario);
  const PhysicsParams& physics = scenario.physics;
  if (!refines_step(scenario, name) || kept.log.failure) return kept;
  const PlantStep resolved = plant_step(scenario, name);
  StepRefinementRecord record;
  record.step_key = resolved.step_key;
  record.default_step = resolved.step;
  record.step = resolved.step;
  record.tolerance = physics.step_tolerance;
  double last_gap = std::numeric_limits<double>::infinity();
  // Each pass checks `kept` at half its step: at most max_step_halvings + 1 checks.
  for (int halvings = 0;; ++halvings) {
    stop.throw_if_stopped();
    const double half = 0.5 * record.step;
    const Scenario finer_scenario = with_step(scenario, name, half);
    if (!within_budget(finer_scenario)) {
      record.stopped = "a run at " + seconds(half) + " would pass the run budget";
      break;
    }
    PlantRun finer = run_at(finer_scenario);
    if (finer.log.failure) {
      record.stopped = "the run at " + seconds(half) + " stopped early: " + *finer.log.failure;
      break;
    }
    const StepHalfCheck check = half_step_check(kept, finer, record.step);
    record.checks.push_back(check);
    if (check.rms_position_gap <= physics.step_tolerance) {
      record.converged = true;
      break;
    }
    if (!(check.rms_position_gap < last_gap)) {
      record.stopped = "halving the step no longer brings the runs closer (" +
                       millimetres(last_gap) + ", then " + millimetres(check.rms_position_gap) +
                       "): the run is sensitive to its step here";
      break;
    }
    if (halvings == physics.max_step_halvings) {
      record.stopped = "physics.max_step_halvings = " + std::to_string(halvings) + " reached";
      break;
    }
    last_gap = check.rms_position_gap;
    kept = std::move(finer);
    record.step = half;
  }
  if (!record.converged) {
    kept.warnings.push_back(describe_refinement(record) + (record.checked()
                                                               ? ": its step is not converged here"
                                                               : ": its step is not checked"));
  }
  kept.refinement = std::move(record);
  return kept;
}

std::string describe_refinement(const StepRefinementRecord& record) {
  std::string text = "the default " + record.step_key + " = " + seconds(record.default_step);
  if (record.checks.empty()) return text + " was not checked: " + record.stopped;
  text += " moved the run by " + millimetres(record.checks.front().rms_position_gap) +
          " RMS at half the step";
  if (record.refined()) {
    const auto halvings =
        static_cast<int>(std::lround(std::log2(record.default_step / record.step)));
    text += "; kept " + seconds(record.step) + " (" + std::to_string(halvings) +
            (halvings == 1 ? " halving)" : " halvings)") +
            (record.checked() ? ", which its half step moves by " +
                                    millimetres(record.checks.back().rms_position_gap)
                              : ", not checked at half its step");
  }
  if (!record.converged) {
    text += " (" + (record.checked() ? "over " + millimetres(record.tolerance) + "; " : "") +
            record.stopped + ")";
  }
  return text;
}

}  // namespace wmr
