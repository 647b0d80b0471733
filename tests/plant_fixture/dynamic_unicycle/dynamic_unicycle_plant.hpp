#pragma once

#include "plant/registry.hpp"

namespace wmr {

/// Adds the dynamic unicycle, "dynamic_unicycle".
void register_dynamic_unicycle_plant(PlantRegistry& registry);

}  // namespace wmr
