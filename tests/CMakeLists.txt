find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per library, each linking only what its tests need, so that a test process
# loads only that: the core's tests start without Bullet, MuJoCo, OSMesa or LLVM (docs/testing.md,
# "How the tests are run"). Each program is registered twice over:
# - label `per_test`: one ctest entry per GoogleTest test, each its own process (the inner loop:
#   `ctest --preset dev -R Name`);
# - label `shard`: the program's tests dealt round-robin into SHARDS processes (GoogleTest's
#   GTEST_TOTAL_SHARDS), which is how scripts/test.sh runs them: a process start costs as much as
#   a typical test, ten times that under the sanitizers.
# The test presets pick one label or the other, never both. The per-test entries are listed by
# running each program once after it is built (WMR_TEST_PER_TEST; the asan and minimal presets,
# which only scripts/test.sh runs, go without).
option(WMR_TEST_PER_TEST "Register every GoogleTest test as a ctest entry of its own" ON)
# The test code's own flags, after the preset's. -O0 by default: at -O2 a test file took twice
# as long to build, and the run time is the libraries' (built as the preset says). The asan
# preset (clang) clears it: an inline function the libraries call without inlining (Eigen's, at
# clang's -O1) may be linked from a test object's -O0 copy, and the budgeted cross-track tests
# then ran 10 times slower.
set(WMR_TEST_CODE_FLAGS -O0 CACHE STRING "Compile flags of the test code itself (not the libraries)")
function(wmr_test_program name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SHARDS" "SOURCES;LIBRARIES")
  if(NOT arg_SHARDS GREATER 0)
    message(FATAL_ERROR "wmr_test_program(${name}) needs SHARDS, a positive count")
  endif()
  add_executable(${name} ${arg_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The test code is compiled as unity sources of six files (as src/ is, with WMR_UNITY_BUILD),
  # on one precompiled header of what most test files read, built once for every test program
  # (docs/testing.md).
  target_compile_options(${name} PRIVATE ${WMR_TEST_CODE_FLAGS})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${WMR_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 6)
  if(name STREQUAL "wmr_core_tests")
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Core>
                              <algorithm> <cmath> <filesystem> <functional> <map> <optional>
                              <string> <vector>)
  else()
    target_precompile_headers(${name} REUSE_FROM wmr_core_tests)
  endif()
  target_compile_definitions(${name} PRIVATE WMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             WMR_FUZZ_BASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz"
                                             WMR_BINARY="$<TARGET_FILE:wmr>")
  # Tests start the real wmr (and its plugins) as a user would.
  add_dependencies(${name} wmr)
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} nlohmann_json::nlohmann_json
                                        GTest::gtest GTest::gtest_main wmr_warnings)
  if(WMR_TEST_PER_TEST)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS per_test)
  endif()
  math(EXPR last_shard "${arg_SHARDS} - 1")
  foreach(shard RANGE ${last_shard})
    set(test ${name}.shard_${shard}_of_${arg_SHARDS})
    add_test(NAME ${test} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${test} PROPERTIES LABELS shard ENVIRONMENT
                         "GTEST_TOTAL_SHARDS=${arg_SHARDS};GTEST_SHARD_INDEX=${shard}")
  endforeach()
endfunction()

# The kinematic core: every layer up to output/.
wmr_test_program(wmr_core_tests
  SOURCES
    core/angles_test.cpp
    core/diff_drive_test.cpp
    core/format_test.cpp
    core/process_test.cpp
    core/progress_test.cpp
    core/text_test.cpp
    core/utf8_test.cpp
    model/published_robots_test.cpp
    model/static_load_test.cpp
    model/stl_mesh_test.cpp
    model/urdf_loader_test.cpp
    model/xml_depth_test.cpp
    trajectory/mixed_rounded_test.cpp
    trajectory/mixed_test.cpp
    trajectory/path_fixtures.cpp
    trajectory/polyline_test.cpp
    trajectory/samples_test.cpp
    trajectory/trajectory_test.cpp
    control/carrot_iol_test.cpp
    control/command_stage_test.cpp
    control/drive_limits_test.cpp
    control/tuning_window_test.cpp
    plant/kinematic_plant_test.cpp
    plant/odometry_test.cpp
    plant/sensed_plant_test.cpp
    sim/effort_metrics_test.cpp
    sim/engine_agreement_test.cpp
    sim/metrics_test.cpp
    sim/physics_warnings_test.cpp
    sim/simulation_test.cpp
    scenario/keys_test.cpp
    scenario/load_test.cpp
    scenario/samples_csv_test.cpp
    output/log_csv_test.cpp
    output/output_dir_test.cpp
    fuzz/replay_test.cpp
  LIBRARIES wmr_core SHARDS 3)

# The brute-force scans the path tests compare with run optimised (the test files do not).
set_source_files_properties(trajectory/path_fixtures.cpp PROPERTIES COMPILE_OPTIONS -O2
                                                                SKIP_PRECOMPILE_HEADERS ON)

# Runs, sweeps, the paper's claims, plots and the command line (which start the plants'
# plugins as wmr does: by name, when a run needs them).
set(wmr_experiment_test_sources
  control/classic_test.cpp
  experiment/motor_law_test.cpp
  experiment/parallel_test.cpp
  experiment/run_test.cpp
  experiment/scenario_checks_test.cpp
  experiment/sweep_test.cpp
  apps/cli_test.cpp
  apps/in_process_cli.cpp
  apps/hostile_input_test.cpp
  apps/interrupt_test.cpp
  apps/output_safety_test.cpp
  apps/published_robot_run_test.cpp
  apps/step_refinement_test.cpp
  plant/open_loop.cpp
  plot/gnuplot_test.cpp)
set(wmr_experiment_test_libraries wmr_cli wmr_plot)
if(TARGET PkgConfig::stb)
  list(APPEND wmr_experiment_test_sources plot/plots_test.cpp)
  list(APPEND wmr_experiment_test_libraries PkgConfig::stb)
endif()
wmr_test_program(wmr_experiment_tests SOURCES ${wmr_experiment_test_sources}
                 LIBRARIES ${wmr_experiment_test_libraries} SHARDS 8)

# The paper's analysis (src/paper/).
wmr_test_program(wmr_paper_tests
  SOURCES paper/attraction_test.cpp paper/claims_test.cpp paper/delayed_loop_test.cpp
          paper/report_figures_test.cpp paper/report_tables_test.cpp
          paper/sampled_data_test.cpp
          paper/stability_limit_test.cpp paper/template_text_test.cpp paper/tuning_test.cpp
  LIBRARIES wmr_report_figures SHARDS 2)

# Each engine's plant, linked in, and the frames.
if(WMR_WITH_BULLET)
  wmr_test_program(wmr_bullet_tests
    SOURCES plant/open_loop.cpp plant/spin_slide_oracle.cpp plant/bullet_plant_test.cpp plant/bullet_fault_test.cpp plant/bullet_contact_test.cpp
            experiment/bullet_run_test.cpp
    LIBRARIES wmr_bullet wmr_experiment SHARDS 2)
endif()
if(WMR_WITH_MUJOCO)
  wmr_test_program(wmr_mujoco_tests SOURCES plant/open_loop.cpp plant/spin_slide_oracle.cpp
                                             plant/mujoco_plant_test.cpp
                   LIBRARIES wmr_mujoco wmr_cli SHARDS 2)
endif()
if(WMR_WITH_FRAMES)
  wmr_test_program(wmr_render_tests SOURCES render/render_test.cpp
                   LIBRARIES wmr_render wmr_experiment PkgConfig::stb SHARDS 3)
endif()

# The real executable, as a user runs it: version, help, and a bad scenario's exit code.
add_test(NAME wmr_cli.version COMMAND wmr --version)
set_tests_properties(wmr_cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^wmr [0-9]+\\.[0-9]+\\.[0-9]+")
add_test(NAME wmr_cli.help COMMAND wmr run --help)
set_tests_properties(wmr_cli.help PROPERTIES PASS_REGULAR_EXPRESSION "--set")
add_test(NAME wmr_cli.bad_input_exits_2
         COMMAND ${CMAKE_COMMAND} -DWMR=$<TARGET_FILE:wmr> -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/mixed.yaml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_exit_2.cmake)

if(WMR_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

# A controller is its header plus its line in src/control/controllers/list.cmake.
add_test(NAME controller_registry
         COMMAND ${CMAKE_COMMAND} -DWMR_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/controller_registry_work
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/controller_set/check.cmake)
# A plant is its folder plus its line in src/plant/list.cmake.
add_test(NAME plant_registry
         COMMAND ${CMAKE_COMMAND} -DWMR_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/plant_registry_work
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/plant_set/check.cmake)
# ... and a fourth plant added that way builds, registers, runs and shows in `wmr keys`. It
# builds its own copy of wmr (about 100 s on 2 cores), so it runs in one configuration only.
if(WMR_TEST_FOURTH_PLANT)
  # The copy's compiler: the minimal preset gives g++, so that gcc builds the kinematic core and
  # the command line with warnings as errors in scripts/test.sh, where every preset uses clang.
  set(WMR_FOURTH_PLANT_CXX ${CMAKE_CXX_COMPILER} CACHE STRING "C++ compiler of the fourth-plant copy")
  add_test(NAME fourth_plant
           COMMAND ${CMAKE_COMMAND} -DWMR_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fourth_plant_work
                   -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${WMR_FOURTH_PLANT_CXX}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/plant_fixture/fourth_plant.cmake)
  set_tests_properties(fourth_plant PROPERTIES PROCESSORS 2 TIMEOUT 900)
endif()
# Includes point down the layers only (see tests/layering.cmake).
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                               -P ${CMAKE_CURRENT_SOURCE_DIR}/layering.cmake)

# cmake --install, then a C++ program built on the installed package (examples/consumer).
# The consumer is built with this build's compiler and flags (the sanitizers', under asan).
add_test(NAME install_and_consume
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${PROJECT_BINARY_DIR}/install_test -DCXX=${CMAKE_CXX_COMPILER}
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINK_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 "-DPYTHON=$<$<BOOL:${WMR_WITH_PYTHON}>:${Python3_EXECUTABLE}>"
                 "-DPYTHON_DIR=${WMR_PYTHON_INSTALL_DIR}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)

# The Python module (tests/python/, pytest) on this build's module and wmr program, and the
# notebook examples/notebook.ipynb. Skipped, saying so, where pytest is missing.
if(WMR_WITH_PYTHON)
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_dependencies(wmr_experiment_tests wmr_python)
  set_tests_properties(python_module PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;WMR_BINARY=$<TARGET_FILE:wmr>;WMR_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg"
    TIMEOUT 300 SKIP_REGULAR_EXPRESSION "No module named pytest")
endif()
