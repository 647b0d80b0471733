#include "plant/registry.hpp"

#include "plant/kinematic_plant.hpp"
#include "plant/runaway.hpp"

namespace wmr {

const PlantEntry* PlantRegistry::find(std::string_view name) const {
  for (const PlantEntry& kind : kinds_) {
    if (kind.name == name) return &kind;
  }
  return nullptr;
}

void register_kinematic_plant(PlantRegistry& registry) {
  registry.add({"kinematic", false, [] { return std::string(); },
                [](const PlantSetup& setup) -> std::unique_ptr<Plant> {
                  // The ideal robot has the model's true geometry; the controller may believe
                  // otherwise.
                  return std::make_unique<KinematicPlant>(
                      setup.geometry, setup.model, runaway_limits(*setup.model, setup.physics),
                      setup.motor_time_constant);
                }});
}

}  // namespace wmr
