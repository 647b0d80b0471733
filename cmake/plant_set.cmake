include(${CMAKE_CURRENT_LIST_DIR}/names.cmake)

# The plants of src/plant/list.cmake, as controller_set.cmake does it for the controllers: a plant
# is its folder src/plant/<name>/ plus its line in the list. The folder's plant.cmake declares
# the plant with wmr_plant(); this file checks the declarations, makes the libraries and writes
# <generated>/plant/plant_set.hpp and plant_set.cpp, the registry of the plants built in.
#
# wmr_plant(
#   DOC "..."                  what the plant is, one line (wmr keys, the docs)
#   [OPTION WMR_WITH_X]        the CMake option that builds it (a plant without one is always
#                              built); plant.cmake declares the option and finds what it needs
#   [PHYSICS]                  it steps a physics engine (its work is bounded by kMaxPhysicsSteps)
#   [NOT_IN_ALL]               --plant all leaves it out (it runs only when named)
#   COLOUR r g b               its body and trail colour in frames, each 0 to 1 (0.10f style)
#   [CORE_SOURCES f.cpp ...]   compiled into wmr_core: plants without an engine library
#   [ENGINE_SOURCES f.cpp ...] its engine's code: the static library wmr_<name>, and the plugin
#                              libwmr_plant_<name>.so that programs load when a run uses it
#   [ENGINE_LIBRARIES t ...]   what the engine code links (PRIVATE)
# )
# Its header <name>/<name>_plant.hpp declares register_<name>_plant(PlantRegistry&). A plant with
# settings of its own (a scenario section named after it) has <name>/<name>_params.hpp, which
# declares <Name>Params (kName, kDoc, fields(); its own step: kStepKey, step(), default_step(),
# and kIterationsKey, iterations_per_step()); it is compiled into every layer that reads
# scenarios, so it holds no engine code.

# Pass 1, at the top level before the options are used: reads the list and every declaration.
macro(wmr_plant_set_declare plants_dir)
  include(${plants_dir}/list.cmake)  # an included file reconfigures when it changes
  # A folder nobody listed would be a plant that silently does not exist.
  file(GLOB wmr_plant_folders CONFIGURE_DEPENDS LIST_DIRECTORIES true RELATIVE ${plants_dir}
       ${plants_dir}/*)
  foreach(wmr_folder ${wmr_plant_folders})
    if(IS_DIRECTORY ${plants_dir}/${wmr_folder} AND NOT wmr_folder IN_LIST WMR_PLANTS)
      message(FATAL_ERROR "${plants_dir}/${wmr_folder}/: not in ${plants_dir}/list.cmake; add "
                          "the line ${wmr_folder} there")
    endif()
  endforeach()
  if(NOT WMR_PLANTS)
    message(FATAL_ERROR "${plants_dir}/list.cmake: WMR_PLANTS lists no plant")
  endif()
  set(WMR_PLANTS_DIR ${plants_dir})
  if(NOT WMR_PLANT_BOTH)
    message(FATAL_ERROR "${plants_dir}/list.cmake: WMR_PLANT_BOTH (the plants --plant both "
                        "stands for) is not set")
  endif()
  foreach(wmr_plant_name ${WMR_PLANT_BOTH})
    if(NOT wmr_plant_name IN_LIST WMR_PLANTS)
      message(FATAL_ERROR "${plants_dir}/list.cmake: WMR_PLANT_BOTH names ${wmr_plant_name}, "
                          "which WMR_PLANTS does not list")
    endif()
  endforeach()
  foreach(wmr_plant_name ${WMR_PLANTS})
    if(NOT wmr_plant_name MATCHES "^[a-z][a-z0-9]*(_[a-z0-9]+)*$")
      message(FATAL_ERROR "${plants_dir}/list.cmake: '${wmr_plant_name}' is not a snake_case name")
    endif()
    if(wmr_plant_name MATCHES "^(all|both)$")
      message(FATAL_ERROR "${plants_dir}/list.cmake: '${wmr_plant_name}' is a --plant alias, "
                          "not a name a plant can take")
    endif()
    if(NOT EXISTS ${plants_dir}/${wmr_plant_name}/plant.cmake)
      message(FATAL_ERROR "${plants_dir}/list.cmake: ${wmr_plant_name} has no folder with a "
                          "plant.cmake (${plants_dir}/${wmr_plant_name}/plant.cmake)")
    endif()
    set(WMR_PLANT_DECLARED OFF)
    include(${plants_dir}/${wmr_plant_name}/plant.cmake)
    if(NOT WMR_PLANT_DECLARED)
      message(FATAL_ERROR "${plants_dir}/${wmr_plant_name}/plant.cmake: declares no plant "
                          "(call wmr_plant(...))")
    endif()
  endforeach()
endmacro()

# Called by a plant.cmake, whose folder names the plant.
function(wmr_plant)
  cmake_parse_arguments(PARSE_ARGV 0 arg "PHYSICS;NOT_IN_ALL" "DOC;OPTION"
                        "COLOUR;CORE_SOURCES;ENGINE_SOURCES;ENGINE_LIBRARIES")
  set(name ${wmr_plant_name})
  set(where "${WMR_PLANTS_DIR}/${name}/plant.cmake")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "${where}: wmr_plant: unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_DOC)
    message(FATAL_ERROR "${where}: wmr_plant: DOC is required")
  endif()
  if(arg_DOC MATCHES "[\"\\]")
    message(FATAL_ERROR "${where}: wmr_plant: DOC may hold no quote or backslash")
  endif()
  list(LENGTH arg_COLOUR channels)
  if(NOT channels EQUAL 3)
    message(FATAL_ERROR "${where}: wmr_plant: COLOUR takes three numbers from 0 to 1")
  endif()
  foreach(channel ${arg_COLOUR})
    if(NOT channel MATCHES "^(0\\.[0-9]+|1\\.0+)$")
      message(FATAL_ERROR "${where}: wmr_plant: COLOUR ${channel} is not a number from 0.0 to "
                          "1.0 written with a point")
    endif()
  endforeach()
  if(arg_CORE_SOURCES AND arg_ENGINE_SOURCES)
    message(FATAL_ERROR "${where}: wmr_plant: a plant has CORE_SOURCES or ENGINE_SOURCES, not both")
  endif()
  if(NOT EXISTS ${WMR_PLANTS_DIR}/${name}/${name}_plant.hpp)
    message(FATAL_ERROR "${where}: the plant has no header ${name}_plant.hpp")
  endif()
  set(built ON)
  if(arg_OPTION)
    if(NOT DEFINED ${arg_OPTION})
      message(FATAL_ERROR "${where}: wmr_plant: OPTION ${arg_OPTION} is not declared (option())")
    endif()
    set(built ${${arg_OPTION}})
  endif()
  set(prefix WMR_PLANT_${name})
  set(${prefix}_DOC "${arg_DOC}" PARENT_SCOPE)
  set(${prefix}_OPTION "${arg_OPTION}" PARENT_SCOPE)
  set(${prefix}_BUILT ${built} PARENT_SCOPE)
  set(${prefix}_PHYSICS ${arg_PHYSICS} PARENT_SCOPE)
  set(${prefix}_NOT_IN_ALL ${arg_NOT_IN_ALL} PARENT_SCOPE)
  set(${prefix}_COLOUR "${arg_COLOUR}" PARENT_SCOPE)
  set(${prefix}_CORE_SOURCES "${arg_CORE_SOURCES}" PARENT_SCOPE)
  set(${prefix}_ENGINE_SOURCES "${arg_ENGINE_SOURCES}" PARENT_SCOPE)
  set(${prefix}_ENGINE_LIBRARIES "${arg_ENGINE_LIBRARIES}" PARENT_SCOPE)
  set(WMR_PLANT_DECLARED ON PARENT_SCOPE)
endfunction()

# The core sources of the plants built in (into wmr_core), and the features lines of the plants
# that have an option, for wmr_features.hpp: set in the caller's scope.
function(wmr_plant_set_sources out_sources out_features)
  set(sources "")
  set(features "")
  foreach(name ${WMR_PLANTS})
    set(prefix WMR_PLANT_${name})
    if(${prefix}_BUILT)
      foreach(file ${${prefix}_CORE_SOURCES})
        list(APPEND sources ${WMR_PLANTS_DIR}/${name}/${file})
      endforeach()
    endif()
    if(${prefix}_OPTION)
      if(${prefix}_BUILT)
        string(APPEND features "#define ${${prefix}_OPTION} 1\n")
      else()
        string(APPEND features "#define ${${prefix}_OPTION} 0\n")
      endif()
    endif()
  endforeach()
  set(${out_sources} ${sources} PARENT_SCOPE)
  set(${out_features} "${features}" PARENT_SCOPE)
endfunction()

# Pass 2, in src/: the engine libraries and plugins, and the generated registry. Sets
# WMR_PLANT_PLUGINS to the plugin targets, WMR_PLANT_ENGINE_FOLDERS to the folders of the
# plants with an engine (whose headers are no part of the installed core, but for their
# settings) and WMR_PLANT_SETTINGS to the plants with settings of their own.
function(wmr_plant_set_targets generated_dir plugin_dir)
  set(plugins "")
  set(engine_folders "")
  set(includes "")
  set(declarations "")
  set(registrations "")
  set(next_index 0)
  foreach(name ${WMR_PLANTS})
    set(index ${next_index})
    math(EXPR next_index "${next_index} + 1")
    set(prefix WMR_PLANT_${name})
    set(built false)
    set(physics false)
    set(in_all true)
    set(library "")
    if(${prefix}_BUILT)
      set(built true)
    endif()
    if(${prefix}_PHYSICS)
      set(physics true)
    endif()
    if(${prefix}_NOT_IN_ALL)
      set(in_all false)
    endif()
    if(${prefix}_ENGINE_SOURCES)
      set(library "libwmr_plant_${name}.so")
      list(APPEND engine_folders ${name})
    endif()
    list(JOIN ${prefix}_COLOUR "f, " colour)
    string(APPEND declarations
           "    {\"${name}\", \"${${prefix}_DOC}\", ${built}, ${physics}, ${in_all},\n"
           "     {${colour}f}, \"${library}\"},\n")
    if(NOT ${prefix}_BUILT)
      continue()
    endif()
    if(${prefix}_ENGINE_SOURCES)
      set(sources "")
      foreach(file ${${prefix}_ENGINE_SOURCES})
        list(APPEND sources ${WMR_PLANTS_DIR}/${name}/${file})
      endforeach()
      add_library(wmr_${name} STATIC ${sources})
      target_link_libraries(wmr_${name} PUBLIC wmr_core
                                        PRIVATE ${${prefix}_ENGINE_LIBRARIES} wmr_warnings)
      # The plugin's entry point, wmr_plants_v1, adds the plant to wmr's registry.
      file(CONFIGURE OUTPUT ${generated_dir}/plant/${name}_plugin.cpp @ONLY CONTENT
"// Written by CMake (cmake/plant_set.cmake): the entry point of libwmr_plant_@name@.so, which
// wmr loads only when a run uses the plant, so that other runs never load its engine.
#include \"plant/@name@/@name@_plant.hpp\"

extern \"C\" __attribute__((visibility(\"default\"))) void wmr_plants_v1(wmr::PlantRegistry* registry) {
  wmr::register_@name@_plant(*registry);
}
")
      add_library(wmr_plant_${name} MODULE ${generated_dir}/plant/${name}_plugin.cpp)
      target_link_libraries(wmr_plant_${name} PRIVATE wmr_${name} wmr_warnings)
      set_target_properties(wmr_plant_${name} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                            LIBRARY_OUTPUT_DIRECTORY ${plugin_dir})
      list(APPEND plugins wmr_plant_${name})
      string(APPEND registrations "  registry.add(plugin_plant(kPlantDeclarations[${index}]));\n")
    else()
      string(APPEND includes "#include \"plant/${name}/${name}_plant.hpp\"\n")
      string(APPEND registrations "  register_${name}_plant(registry);\n")
    endif()
  endforeach()
  # Every listed plant's settings, built in or not, so that a scenario reads the same keys in
  # every build (a plant not built in is refused by --plant, not by its keys).
  set(settings_plants "")
  set(settings_includes "")
  set(settings_types "")
  set(settings_checks "")
  foreach(name ${WMR_PLANTS})
    if(NOT EXISTS ${WMR_PLANTS_DIR}/${name}/${name}_params.hpp)
      continue()
    endif()
    wmr_camel_case(${name} type)
    string(APPEND type "Params")
    list(APPEND settings_plants ${name})
    string(APPEND settings_includes "#include \"plant/${name}/${name}_params.hpp\"\n")
    list(APPEND settings_types ${type})
    string(APPEND settings_checks
           "static_assert(${type}::kName == std::string_view(\"${name}\"),\n"
           "              \"${name}_params.hpp: ${type}::kName must be its plant's name\");\n")
  endforeach()
  list(JOIN settings_types ", " settings_list)
  file(CONFIGURE OUTPUT ${generated_dir}/plant/plant_settings.hpp @ONLY CONTENT
"#pragma once
// Written by CMake (cmake/plant_set.cmake) from src/plant/list.cmake.

#include <string_view>
#include <tuple>

@settings_includes@
namespace wmr {

/// The plants' own settings, one scenario section each, in the list's order.
using PlantParamsSet = std::tuple<@settings_list@>;

@settings_checks@
}  // namespace wmr
")
  list(LENGTH WMR_PLANTS count)
  list(LENGTH WMR_PLANT_BOTH both_count)
  list(JOIN WMR_PLANT_BOTH "\", \"" both)
  file(CONFIGURE OUTPUT ${generated_dir}/plant/plant_set.hpp @ONLY CONTENT
"#pragma once
// Written by CMake (cmake/plant_set.cmake) from src/plant/list.cmake.

#include <array>
#include <string_view>

#include \"plant/registry.hpp\"

namespace wmr {

/// The plants `--plant both` stands for.
inline constexpr std::array<std::string_view, @both_count@> kBothPlants{\"@both@\"};

/// Every listed plant, built in or not, in the list's order.
inline constexpr std::array<PlantDeclaration, @count@> kPlantDeclarations{{
@declarations@}};

/// Adds the plants built in, in the list's order: those of wmr_core themselves, those of a
/// plugin by name (the plugin is loaded when one is first made).
void register_builtin_plants(PlantRegistry& registry);

}  // namespace wmr
")
  file(CONFIGURE OUTPUT ${generated_dir}/plant/plant_set.cpp @ONLY CONTENT
"// Written by CMake (cmake/plant_set.cmake) from src/plant/list.cmake.
#include \"plant/plant_set.hpp\"

@includes@
namespace wmr {

void register_builtin_plants(PlantRegistry& registry) {
@registrations@}

}  // namespace wmr
")
  set(WMR_PLANT_PLUGINS ${plugins} PARENT_SCOPE)
  set(WMR_PLANT_ENGINE_FOLDERS ${engine_folders} PARENT_SCOPE)
  set(WMR_PLANT_SETTINGS ${settings_plants} PARENT_SCOPE)
endfunction()
