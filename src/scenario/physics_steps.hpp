#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scenario/scenario.hpp"

namespace wmr {

/// The physics step of a plant and its budgets' keys: its own settings' step
/// (plant/<name>/<name>_params.hpp: kStepKey, kIterationsKey), or physics.dt and
/// physics.solver_iterations.
struct PlantStep {
  double step = 0.0;  // [s]
  std::string step_key;
  int iterations = 0;  // solver iterations that every step runs
  std::string iterations_key;
  bool own = false;  // the plant's own step, whose default depends on the robot
};

/// The step of the plant called `name` in `scenario`.
PlantStep plant_step(const Scenario& scenario, std::string_view name);

/// `scenario` with the physics step of plant `name` set to `step` [s] (physics.dt, or the
/// plant's own step key).
Scenario with_step(const Scenario& scenario, std::string_view name, double step);

/// Whether the scenario left the step of plant `name` to its default (Scenario::default_step_keys).
bool default_step(const Scenario& scenario, std::string_view name);

}  // namespace wmr
