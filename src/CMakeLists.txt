# Each library is compiled as unity sources of a few files each rather than one object a file:
# the headers its files share (Eigen, yaml-cpp, the standard library) are then parsed once a
# batch, which cuts the build of each of scripts/test.sh's configurations and clang-tidy's pass
# (docs/testing.md). Names at file scope must therefore differ between a library's files.
if(WMR_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp @ONLY)
if(WMR_WITH_FRAMES)
  set(WMR_WITH_FRAMES_VALUE 1)
else()
  set(WMR_WITH_FRAMES_VALUE 0)
endif()
# The plants' options, one line each, and the core sources of the plants built in.
wmr_plant_set_sources(wmr_plant_core_sources WMR_PLANT_FEATURES)
configure_file(wmr_features.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/wmr_features.hpp @ONLY)
# The commit, looked up at every build; the header changes only with it.
add_custom_target(wmr_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.hpp
  COMMENT "wmr: the git commit")

include(${PROJECT_SOURCE_DIR}/cmake/controller_set.cmake)
wmr_controller_set(${CMAKE_CURRENT_SOURCE_DIR}/control/controllers
                   ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The kinematic core, layer by layer (see docs/design.md, "Layers"): no Bullet, no GL.
add_library(wmr_core STATIC
  core/diff_drive.cpp
  core/format.cpp
  core/paths.cpp
  core/plugin.cpp
  core/process.cpp
  core/progress.cpp
  core/read_file.cpp
  core/stop.cpp
  core/text.cpp
  model/deep_stack.cpp
  model/drive_joints.cpp
  model/fixed_links.cpp
  model/mesh_paths.cpp
  model/model_error.cpp
  model/stl_mesh.cpp
  model/standing_pose.cpp
  model/static_load.cpp
  model/robot_description.cpp
  model/urdf_loader.cpp
  model/urdf_xml.cpp
  model/xml_depth.cpp
  trajectory/analytic.cpp
  trajectory/mixed.cpp
  trajectory/polyline.cpp
  trajectory/samples.cpp
  trajectory/trajectory.cpp
  ${WMR_CONTROLLER_SOURCES}
  control/command_stage.cpp
  control/controller.cpp
  control/controller_spec.cpp
  control/drive_limits.cpp
  ${wmr_plant_core_sources}
  ${CMAKE_CURRENT_BINARY_DIR}/generated/plant/plant_set.cpp
  plant/odometry.cpp
  plant/registry.cpp
  plant/rigid_body_plant.cpp
  plant/runaway.cpp
  plant/sensed_plant.cpp
  sim/metrics.cpp
  sim/physics_warnings.cpp
  sim/plant_run.cpp
  sim/engine_agreement.cpp
  sim/effort_metrics.cpp
  sim/simulation.cpp
  scenario/load.cpp
  scenario/physics_steps.cpp
  scenario/keys.cpp
  scenario/samples_csv.cpp
  scenario/yaml_fields.cpp
  scenario/yaml_reader.cpp
  output/log_csv.cpp
  output/folder_ops.cpp
  output/manifest.cpp
  output/output_dir.cpp
  output/resolved_scenario.cpp
  output/robot_report.cpp
  output/run_files.cpp
)
add_dependencies(wmr_core wmr_git_commit)
target_include_directories(wmr_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                           $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
                                           $<INSTALL_INTERFACE:include/wmr>)
# yaml-cpp: the static archive for a target of this build that asks for it (the property
# WMR_STATIC_YAML_CPP, set on the wmr program only), else the shared library, which is all that
# consumers of the installed package ever get.
set(wmr_yaml_cpp yaml-cpp)
if(WMR_STATIC_YAML_CPP AND WMR_YAML_CPP_ARCHIVE)
  set(wmr_yaml_cpp
      "$<BUILD_INTERFACE:$<IF:$<BOOL:$<TARGET_PROPERTY:WMR_STATIC_YAML_CPP>>,${WMR_YAML_CPP_ARCHIVE},yaml-cpp>>"
      "$<INSTALL_INTERFACE:yaml-cpp>")
endif()
target_link_libraries(wmr_core PUBLIC Eigen3::Eigen ${wmr_yaml_cpp} Threads::Threads ${CMAKE_DL_LIBS}
                               PRIVATE PkgConfig::urdfdom nlohmann_json::nlohmann_json wmr_warnings)

# The plants with an engine (src/plant/<name>/plant.cmake: ENGINE_SOURCES): each the static
# library wmr_<name> and the plugin libwmr_plant_<name>.so, which programs load from <build or
# install root>/lib/wmr when a run uses it; and the registry, plant/plant_set.{hpp,cpp}.
wmr_plant_set_targets(${CMAKE_CURRENT_BINARY_DIR}/generated ${PROJECT_BINARY_DIR}/lib/wmr)

# Plots through gnuplot (an external program; no GL).
add_library(wmr_plot STATIC plot/plots.cpp plot/figure_script.cpp plot/gnuplot.cpp)
target_link_libraries(wmr_plot PUBLIC wmr_core PRIVATE wmr_warnings)

# Off-screen frames and videos: the only code that includes OSMesa, GL, FreeType and
# fontconfig. wmr itself does not link them: it loads libwmr_frames.so from <build or install
# root>/lib/wmr when frames are asked for (experiment/frames_plugin.hpp).
if(WMR_WITH_FRAMES)
  add_library(wmr_render STATIC render/camera.cpp render/scene_renderer.cpp render/png.cpp
                                render/font.cpp render/overlay.cpp render/video.cpp
                                render/frames.cpp)
  target_link_libraries(wmr_render PUBLIC wmr_core PRIVATE PkgConfig::osmesa
                                                           PkgConfig::render_libs
                                                           Threads::Threads wmr_warnings)
  add_library(wmr_frames MODULE render/plugin.cpp)
  target_link_libraries(wmr_frames PRIVATE wmr_render wmr_warnings)
  set_target_properties(wmr_frames PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/wmr)
endif()

# wmr's own models and scenarios, where the programs of this build find them (core/paths.hpp).
add_custom_target(wmr_data ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/models
          ${PROJECT_BINARY_DIR}/share/wmr/models
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/scenarios
          ${PROJECT_BINARY_DIR}/share/wmr/scenarios
  COMMENT "wmr: models and scenarios into share/wmr")

# Runs of scenarios on the plants, sweeps and comparisons.
add_library(wmr_experiment STATIC experiment/run.cpp experiment/scenario_checks.cpp
                                   experiment/step_refinement.cpp experiment/sweep.cpp
                                   experiment/compare.cpp experiment/parallel.cpp)
target_link_libraries(wmr_experiment PUBLIC wmr_core ${CMAKE_DL_LIBS}
                                     PRIVATE nlohmann_json::nlohmann_json wmr_warnings)
# Every program that runs scenarios needs the plugins of this build beside it.
foreach(plugin ${WMR_PLANT_PLUGINS} wmr_frames)
  if(TARGET ${plugin})
    add_dependencies(wmr_experiment ${plugin})
  endif()
endforeach()
add_dependencies(wmr_experiment wmr_data)

# A run's output folder as `wmr run --out` writes it (files, plots, frames through the frames
# plugin), for the command line and the Python module alike.
add_library(wmr_run_outputs STATIC experiment/run_outputs.cpp experiment/frames_plugin.cpp
                            experiment/sweep_outputs.cpp)
target_link_libraries(wmr_run_outputs PUBLIC wmr_experiment wmr_plot PRIVATE wmr_warnings)

add_library(wmr_cli STATIC apps/cli.cpp apps/command_args.cpp apps/command_inspect.cpp apps/command_run.cpp
                           apps/command_sweep.cpp apps/command_compare.cpp apps/console.cpp
                           apps/parse_messages.cpp apps/signals.cpp)
target_link_libraries(wmr_cli PUBLIC wmr_run_outputs PRIVATE CLI11::CLI11 wmr_warnings)

add_executable(wmr apps/main.cpp)
target_link_libraries(wmr PRIVATE wmr_cli wmr_warnings)
set_target_properties(wmr PROPERTIES WMR_STATIC_YAML_CPP ON)
# What a run needs and nothing else (the program, its plugins and data, through wmr_experiment):
# scripts/demo.sh builds this, not the tests and benchmarks.
add_custom_target(wmr_programs)
add_dependencies(wmr_programs wmr)

# The Python module `wmr` (src/python/), beside the programs.
if(WMR_WITH_PYTHON)
  add_subdirectory(python)
endif()

# The paper's analysis, above the runs (src/paper/): the held step's linearisation, the claims'
# verdicts, the stability limit, the region of attraction, the grid search and the reports'
# templates.
add_library(wmr_paper STATIC paper/sampled_data.cpp paper/delayed_loop.cpp paper/claims.cpp
                             paper/stability_limit.cpp
                             paper/attraction.cpp paper/tuning.cpp paper/template_text.cpp)
target_link_libraries(wmr_paper PUBLIC wmr_experiment PRIVATE wmr_warnings)

# The report's runs, its common tables and how it draws its figures, in each format asked for
# (tested on their own).
add_library(wmr_report_figures STATIC paper/report/figures.cpp paper/report/geometry_figure.cpp
                                      paper/report/runs.cpp paper/report/tables.cpp)
target_link_libraries(wmr_report_figures PUBLIC wmr_paper wmr_plot PRIVATE wmr_warnings)

# Regenerates docs/reproduction.md and docs/comparison.md from docs/templates/ (see
# scripts/reproduce.sh); it needs both physics plants. Its reports are src/paper/report/.
if(WMR_BUILD_REPRODUCE AND WMR_WITH_BULLET AND WMR_WITH_MUJOCO)
  add_executable(wmr_reproduce
    apps/reproduce/main.cpp
    paper/report/stability.cpp
    paper/report/attraction.cpp
    paper/report/paper_form.cpp
    paper/report/sensitivity.cpp
    paper/report/statistics.cpp
    paper/report/robustness.cpp
    paper/report/singularity.cpp
    paper/report/swing_lifetimes.cpp
    paper/report/internal_dynamics.cpp
    paper/report/dynamics.cpp
    paper/report/comparison.cpp)
  target_link_libraries(wmr_reproduce PRIVATE wmr_report_figures wmr_cli wmr_warnings)
endif()

# cmake --install: the program, its plugins, models and scenarios, and the kinematic core as a
# CMake package for C++ users (find_package(wmr) gives wmr::wmr_core).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# The program, its plugins and its data keep one layout under the prefix, the build tree's:
# bin/wmr finds lib/wmr/ and share/wmr/ from its own place (core/paths.cpp). The plugins are
# private to wmr, not libraries for others, so a multiarch CMAKE_INSTALL_LIBDIR
# (lib/x86_64-linux-gnu) must not move them; only the public core library follows it.
install(TARGETS wmr RUNTIME DESTINATION bin)
foreach(plugin ${WMR_PLANT_PLUGINS} wmr_frames)
  if(TARGET ${plugin})
    install(TARGETS ${plugin} LIBRARY DESTINATION lib/wmr)
  endif()
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/scenarios
        DESTINATION share/wmr)
install(TARGETS wmr_core wmr_warnings EXPORT wmrTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(wmr_engine_patterns "")
foreach(folder ${WMR_PLANT_ENGINE_FOLDERS})
  list(APPEND wmr_engine_patterns PATTERN ${folder} EXCLUDE)
endforeach()
foreach(layer core model trajectory control plant sim scenario output)
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${layer} DESTINATION include/wmr
          FILES_MATCHING PATTERN "*.hpp" ${wmr_engine_patterns})
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp
              ${CMAKE_CURRENT_BINARY_DIR}/generated/wmr_features.hpp
              ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.hpp
        DESTINATION include/wmr)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/control/controller_set.hpp
        DESTINATION include/wmr/control)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/plant/plant_settings.hpp
        DESTINATION include/wmr/plant)
foreach(plant ${WMR_PLANT_SETTINGS})
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/plant/${plant}/${plant}_params.hpp
          DESTINATION include/wmr/plant/${plant})
endforeach()
install(EXPORT wmrTargets NAMESPACE wmr:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wmr)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/wmrConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/wmrConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wmr)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/wmrConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/wmrConfig.cmake ${PROJECT_BINARY_DIR}/wmrConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wmr)
