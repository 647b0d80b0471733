#include "scenario/physics_steps.hpp"

#include <algorithm>
#include <type_traits>

#include "plant/plant_steps.hpp"

namespace wmr {

PlantStep plant_step(const Scenario& scenario, std::string_view name) {
  PlantStep found{scenario.physics.dt, "physics.dt", scenario.physics.solver_iterations,
                  "physics.solver_iterations"};
  for_each_stepped_plant(scenario.plants, [&](const auto& settings) {
    using Settings = std::decay_t<decltype(settings)>;
    if (Settings::kName != name) return;
    const std::string section(Settings::kName);
    found = {settings.step(), section + "." + std::string(Settings::kStepKey),
             settings.iterations_per_step(), section + "." + std::string(Settings::kIterationsKey),
             true};
  });
  return found;
}

Scenario with_step(const Scenario& scenario, std::string_view name, double step) {
  Scenario changed = scenario;
  if (!plant_step(scenario, name).own) {
    changed.physics.dt = step;
    return changed;
  }
  for_each_stepped_plant(changed.plants, [&](auto& settings) {
    if (std::decay_t<decltype(settings)>::kName == name) settings.step() = step;
  });
  return changed;
}

bool default_step(const Scenario& scenario, std::string_view name) {
  const std::string key = plant_step(scenario, name).step_key;
  return std::find(scenario.default_step_keys.begin(), scenario.default_step_keys.end(), key) !=
         scenario.default_step_keys.end();
}

}  // namespace wmr
