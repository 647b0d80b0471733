#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/stop.hpp"
#include "core/types.hpp"
#include "model/robot_description.hpp"
#include "plant/physics_params.hpp"
#include "plant/plant.hpp"
#include "plant/plant_settings.hpp"

namespace wmr {

/// What a plant is built from: the robot, the physics settings and the run's stop token.
struct PlantSetup {
  const RobotDescription* model = nullptr;  // must outlive the plant
  DiffDriveGeometry geometry;               // the true r and b, the model's
  DiffDriveGeometry believed_geometry;      // what the controller (and odometry) believe
  PhysicsParams physics;
  StopToken stop;           // long physics work (settling, sub-steps) stops for it
  PlantParamsSet settings;  // each plant's own settings (plant/<name>/<name>_params.hpp)
  std::optional<double> motor_time_constant;  // [s], the kinematic plant's wheel lag, if any
};

/// A plant of src/plant/list.cmake as its folder's plant.cmake declares it (the generated
/// plant/plant_set.hpp holds them all): known by name whether or not this build has it.
struct PlantDeclaration {
  std::string_view name;          // what --plant and the files call it
  std::string_view doc;           // what it is, one line
  bool built = false;             // this build has it (its CMake option is on)
  bool physics = false;           // steps a physics engine
  bool in_all = true;             // --plant all runs it
  std::array<float, 3> colour{};  // [0, 1] RGB of its body and trail in frames
  std::string_view plugin;        // its engine's plugin library, or "" when built into wmr_core
};

/// The declaration of the listed plant called `name`, or null.
const PlantDeclaration* find_plant_declaration(std::string_view name);

/// One kind of plant a run can use, by name.
struct PlantEntry {
  std::string name;      // "kinematic", "bullet", "mujoco": what --plant and the files call it
  bool physics = false;  // steps a physics engine: its work is bounded by kMaxPhysicsSteps
  std::function<std::string()> engine;  // that engine and its version ("Bullet 3.24"), or ""
  std::function<std::unique_ptr<Plant>(const PlantSetup& setup)> make;
  /// Builds what the engine makes of the robot, without settling or running it, and throws
  /// InputError where the engine refuses it: `wmr validate` and the checks before a run call
  /// it, so that their ok means the plant can be made. Empty where the loader's checks suffice.
  std::function<void(const PlantSetup& setup)> check = {};
};

/// The closed set of plants built into this program, in the order runs use them (the ideal
/// one first, the reference the others are compared with): src/plant/list.cmake's. Each plant
/// adds itself through its registration function, register_<name>_plant; an engine's plant
/// lives in a plugin, loaded the first time one of its plants is made (plugin_plant).
class PlantRegistry {
 public:
  void add(PlantEntry kind) { kinds_.push_back(std::move(kind)); }
  /// The kind called `name`, or null.
  const PlantEntry* find(std::string_view name) const;
  const std::vector<PlantEntry>& kinds() const { return kinds_; }

 private:
  std::vector<PlantEntry> kinds_;
};

/// The entry of a plant that lives in a plugin (declaration.plugin), known by name and kind
/// before the plugin is loaded: it loads the plugin when first asked for the engine, a plant
/// or a check.
PlantEntry plugin_plant(const PlantDeclaration& declaration);

/// The plants built in (src/plant/list.cmake), made once.
const PlantRegistry& builtin_plants();

}  // namespace wmr
