# The plant registry's contract (cmake -P): a new plant is its folder (plant.cmake and
# <name>_plant.hpp) plus one line in list.cmake; a folder left out of the list, a listed name
# without a folder, a folder without a header, a bad declaration, and a `both` that is missing
# or names an unlisted plant stop the configure with a message naming the file.
# WMR_SOURCE_DIR is the repository root, WORK_DIR a scratch folder of this test's own, GENERATOR
# the CMake generator to configure the fixtures with.
set(fixture ${CMAKE_CURRENT_LIST_DIR})
include(${CMAKE_CURRENT_LIST_DIR}/../configure_fixtures.cmake)

# A folder of plants: `list_text` as list.cmake; `plants` a list of name=declaration pairs,
# each a folder with that plant.cmake and a header (no header when the name ends in `!`, and
# settings <name>_params.hpp too when it ends in `+`);
# `bare` folders with nothing in them.
function(configure_fixture name list_text plants bare out_result out_log)
  set(dir ${WORK_DIR}/${name})
  file(REMOVE_RECURSE ${dir})
  file(MAKE_DIRECTORY ${dir}/plants)
  file(WRITE ${dir}/plants/list.cmake "${list_text}")
  foreach(plant ${plants})
    string(REGEX MATCH "^[^=]+" plant_name "${plant}")
    string(REGEX REPLACE "^[^=]+=" "" declaration "${plant}")
    set(header ON)
    set(params OFF)
    if(plant_name MATCHES "[+]$")
      string(REGEX REPLACE "[+]$" "" plant_name "${plant_name}")
      set(params ON)
    endif()
    if(plant_name MATCHES "!$")
      string(REGEX REPLACE "!$" "" plant_name "${plant_name}")
      set(header OFF)
    endif()
    file(MAKE_DIRECTORY ${dir}/plants/${plant_name})
    file(WRITE ${dir}/plants/${plant_name}/plant.cmake "${declaration}\n")
    if(header)
      file(WRITE ${dir}/plants/${plant_name}/${plant_name}_plant.hpp "// fixture\n")
    endif()
    if(params)
      file(WRITE ${dir}/plants/${plant_name}/${plant_name}_params.hpp "// fixture\n")
    endif()
    file(WRITE ${dir}/plants/${plant_name}/${plant_name}_plant.cpp "// fixture\n")
  endforeach()
  foreach(folder ${bare})
    file(MAKE_DIRECTORY ${dir}/plants/${folder})
  endforeach()
  configure_project(${fixture} ${dir}/build result log -DWMR_SOURCE_DIR=${WMR_SOURCE_DIR}
                    -DPLANTS_DIR=${dir}/plants)
  set(${out_result} ${result} PARENT_SCOPE)
  set(${out_log} "${log}" PARENT_SCOPE)
endfunction()

function(expect_refused name list_text plants bare part)
  configure_fixture(${name} "${list_text}" "${plants}" "${bare}" result log)
  expect_stopped(${name} "${result}" "${log}" "${part}")
endfunction()

set(ideal "ideal=wmr_plant(DOC \"the ideal robot\" COLOUR 0.60 0.30 0.80 CORE_SOURCES ideal_plant.cpp)")
set(engine "engine=option(WMR_WITH_ENGINE \"an engine\" ON)
wmr_plant(DOC \"an engine\" OPTION WMR_WITH_ENGINE PHYSICS COLOUR 0.10 0.25 0.95
          ENGINE_SOURCES engine_plant.cpp)")
# A fourth kind of plant beside them: one folder and one line, run only when named.
set(point_mass "point_mass+=wmr_plant(DOC \"a point mass\" PHYSICS NOT_IN_ALL COLOUR 0.5 0.5 0.1
                                     CORE_SOURCES point_mass_plant.cpp)")

configure_fixture(added "set(WMR_PLANTS ideal engine point_mass)\nset(WMR_PLANT_BOTH ideal engine)\n"
                  "${ideal};${engine};${point_mass}" "" result log)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the fixture did not configure: ${log}")
endif()
file(READ ${WORK_DIR}/added/build/generated/plant/plant_set.hpp header)
expect_in("${header}" "std::array<PlantDeclaration, 3>" "the registry does not hold three plants")
expect_in("${header}" "{\"point_mass\", \"a point mass\", true, true, false,\n     {0.5f, 0.5f, 0.1f}, \"\"}"
          "point_mass is not declared as a physics plant outside `all`, built into the core")
expect_in("${header}" "{\"engine\", \"an engine\", true, true, true,\n     {0.10f, 0.25f, 0.95f}, \"libwmr_plant_engine.so\"}"
          "engine is not declared as a plugin plant")
expect_in("${header}" "kBothPlants{\"ideal\", \"engine\"}" "`both` is not ideal and engine")
file(READ ${WORK_DIR}/added/build/generated/plant/plant_set.cpp registry)
expect_in("${registry}" "  register_ideal_plant(registry);\n  registry.add(plugin_plant(kPlantDeclarations[1]));\n  register_point_mass_plant(registry);\n"
          "the plants are not registered in the list's order, the engine through its plugin")
file(READ ${WORK_DIR}/added/build/generated/plant/plant_settings.hpp settings)
expect_in("${settings}" "#include \"plant/point_mass/point_mass_params.hpp\""
          "the settings of point_mass are not included")
expect_in("${settings}" "using PlantParamsSet = std::tuple<PointMassParams>;"
          "the settings tuple is not PointMassParams alone")
expect_in("${settings}" "PointMassParams::kName == std::string_view(\"point_mass\")"
          "no check that point_mass's settings are named after it")
file(READ ${WORK_DIR}/added/build/sources.txt sources)
set(plants_dir ${WORK_DIR}/added/plants)
if(NOT sources STREQUAL "${plants_dir}/ideal/ideal_plant.cpp;${plants_dir}/point_mass/point_mass_plant.cpp")
  message(FATAL_ERROR "the core sources should be ideal's and point_mass's, not: ${sources}")
endif()
file(READ ${WORK_DIR}/added/build/features.txt features)
if(NOT features STREQUAL "#define WMR_WITH_ENGINE 1\n")
  message(FATAL_ERROR "the features should define WMR_WITH_ENGINE alone, not: ${features}")
endif()
file(READ ${WORK_DIR}/added/build/plugins.txt plugins)
if(NOT plugins STREQUAL "wmr_plant_engine")
  message(FATAL_ERROR "the plugins should be wmr_plant_engine alone, not: ${plugins}")
endif()

# A plant whose option is off is declared, not built: no sources, no plugin, a 0 feature.
configure_fixture(off "set(WMR_PLANTS ideal engine)\nset(WMR_PLANT_BOTH ideal engine)\n"
                  "${ideal};${engine}" "" result log)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the fixture off did not configure: ${log}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -DWMR_WITH_ENGINE=OFF ${WORK_DIR}/off/build
                RESULT_VARIABLE result OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the fixture off did not reconfigure with WMR_WITH_ENGINE=OFF: ${log}")
endif()
file(READ ${WORK_DIR}/off/build/generated/plant/plant_set.hpp header)
expect_in("${header}" "{\"engine\", \"an engine\", false," "the engine is not declared as not built")
file(READ ${WORK_DIR}/off/build/plugins.txt plugins)
if(NOT plugins STREQUAL "")
  message(FATAL_ERROR "no plugin should be built with the option off, not: ${plugins}")
endif()

expect_refused(unlisted "set(WMR_PLANTS ideal)\nset(WMR_PLANT_BOTH ideal)\n" "${ideal}" "forgotten"
               "forgotten/: not in")
expect_refused(missing "set(WMR_PLANTS ideal ghost)\nset(WMR_PLANT_BOTH ideal)\n" "${ideal}" ""
               "ghost has no folder with a plant.cmake")
expect_refused(undeclared "set(WMR_PLANTS ideal silent)\nset(WMR_PLANT_BOTH ideal)\n" "${ideal};silent=# nothing" ""
               "silent/plant.cmake: declares no plant")
expect_refused(colour "set(WMR_PLANTS ideal)\nset(WMR_PLANT_BOTH ideal)\n"
               "ideal=wmr_plant(DOC \"x\" COLOUR 1 0 0 CORE_SOURCES ideal_plant.cpp)" ""
               "COLOUR 1 is not a number from 0.0 to 1.0")
expect_refused(alias "set(WMR_PLANTS ideal all)\nset(WMR_PLANT_BOTH ideal)\n" "${ideal}" "" "'all' is a --plant alias")
expect_refused(both "set(WMR_PLANTS ideal)\nset(WMR_PLANT_BOTH ideal engine)\n" "${ideal}" ""
               "WMR_PLANT_BOTH names engine, which WMR_PLANTS does not list")
expect_refused(option "set(WMR_PLANTS ideal)\nset(WMR_PLANT_BOTH ideal)\n"
               "ideal=wmr_plant(DOC \"x\" OPTION WMR_NOWHERE COLOUR 0.1 0.1 0.1 CORE_SOURCES a.cpp)"
               "" "OPTION WMR_NOWHERE is not declared")

expect_refused(headless "set(WMR_PLANTS ideal)\nset(WMR_PLANT_BOTH ideal)\n"
               "ideal!=wmr_plant(DOC \"x\" COLOUR 0.1 0.1 0.1 CORE_SOURCES a.cpp)" ""
               "the plant has no header ideal_plant.hpp")
expect_refused(no_both "set(WMR_PLANTS ideal)\n" "${ideal}" "" "WMR_PLANT_BOTH (the plants")

file(REMOVE_RECURSE ${WORK_DIR})
message(STATUS "plant registry: a folder and its line make a plant")
