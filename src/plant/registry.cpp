#include "plant/registry.hpp"

#include <map>
#include <mutex>

#include "core/error.hpp"
#include "core/plugin.hpp"
#include "plant/plant_set.hpp"

namespace wmr {

namespace {

// The plants of a plugin library, loaded once (sweeps make plants on several threads).
const PlantRegistry& plugin_plants(const std::string& library) {
  static std::mutex mutex;
  static std::map<std::string, PlantRegistry> loaded;
  const std::lock_guard lock(mutex);
  const auto found = loaded.find(library);
  if (found != loaded.end()) return found->second;
  using Register = void (*)(PlantRegistry*);
  const auto add_plants = reinterpret_cast<Register>(plugin_symbol(library, "wmr_plants_v1"));
  PlantRegistry registry;
  add_plants(&registry);
  return loaded.emplace(library, std::move(registry)).first->second;
}

}  // namespace

const PlantDeclaration* find_plant_declaration(std::string_view name) {
  for (const PlantDeclaration& declaration : kPlantDeclarations) {
    if (declaration.name == name) return &declaration;
  }
  return nullptr;
}

const PlantEntry* PlantRegistry::find(std::string_view name) const {
  for (const PlantEntry& kind : kinds_) {
    if (kind.name == name) return &kind;
  }
  return nullptr;
}

PlantEntry plugin_plant(const PlantDeclaration& declaration) {
  const std::string name(declaration.name);
  const std::string library(declaration.plugin);
  const auto real = [=]() -> const PlantEntry& {
    const PlantEntry* entry = plugin_plants(library).find(name);
    if (!entry) throw InputError(library + " has no plant called " + name);
    return *entry;
  };
  return {name, declaration.physics, [=] { return real().engine(); },
          [=](const PlantSetup& setup) { return real().make(setup); },
          [=](const PlantSetup& setup) {
            if (real().check) real().check(setup);
          }};
}

const PlantRegistry& builtin_plants() {
  static const PlantRegistry registry = [] {
    PlantRegistry r;
    register_builtin_plants(r);
    return r;
  }();
  return registry;
}

}  // namespace wmr
