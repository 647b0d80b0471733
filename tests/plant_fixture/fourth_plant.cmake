# A fourth plant added as a contributor adds one (tests/plant_fixture/README.md), built and run
# (cmake -P). WMR_SOURCE_DIR is the repository root, WORK_DIR a scratch folder of this test's
# own, GENERATOR the CMake generator and CXX the C++ compiler to build the copy with.
include(${CMAKE_CURRENT_LIST_DIR}/../configure_fixtures.cmake)
set(plant dynamic_unicycle)
set(tree ${WORK_DIR}/source)
set(build ${WORK_DIR}/build)
set(out ${WORK_DIR}/runs)

# wmr's sources, and then the two steps of adding a plant: its folder, and its line in the list.
file(REMOVE_RECURSE ${tree} ${out})
# A copy built before by another compiler would make CMake drop its cache and configure again
# without the -D arguments below: that build starts afresh.
set(compiler_stamp ${WORK_DIR}/compiler.txt)
if(EXISTS ${compiler_stamp})
  file(READ ${compiler_stamp} built_with)
  if(NOT built_with STREQUAL CXX)
    file(REMOVE_RECURSE ${build})
  endif()
endif()
file(MAKE_DIRECTORY ${WORK_DIR})
file(WRITE ${compiler_stamp} "${CXX}")
file(MAKE_DIRECTORY ${tree} ${out})
foreach(part CMakeLists.txt cmake src models scenarios)
  file(COPY ${WMR_SOURCE_DIR}/${part} DESTINATION ${tree})
endforeach()
file(COPY ${CMAKE_CURRENT_LIST_DIR}/${plant} DESTINATION ${tree}/src/plant)
file(READ ${tree}/src/plant/list.cmake list_text)
string(REPLACE "  mujoco\n)" "  mujoco\n  ${plant}\n)" list_text "${list_text}")
string(FIND "${list_text}" "  ${plant}\n" listed)
if(listed EQUAL -1)
  message(FATAL_ERROR "src/plant/list.cmake no longer ends its WMR_PLANTS with mujoco; "
                      "update this test's one-line edit")
endif()
file(WRITE ${tree}/src/plant/list.cmake "${list_text}")

# Only the core and the command-line program, unoptimised, as unity sources: the test is about
# the wiring. (scripts/check-includes.sh builds one object a file, on demand: it took 73 s of
# this test's 75, 2026-12-24.)
configure_project(${tree} ${build} result log -DCMAKE_CXX_COMPILER=${CXX}
                  -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_FLAGS=-O0 -DWMR_WERROR=ON -DWMR_UNITY_BUILD=ON
                  -DWMR_WITH_BULLET=OFF -DWMR_WITH_MUJOCO=OFF -DWMR_WITH_FRAMES=OFF
                  -DWMR_WITH_PYTHON=OFF -DWMR_BUILD_TESTS=OFF -DWMR_BUILD_BENCH=OFF)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the copy with a fourth plant did not configure: ${log}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${build} --target wmr -j 2
                RESULT_VARIABLE result OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the copy with a fourth plant did not build:\n${log}")
endif()
set(wmr ${build}/src/wmr)

# Registered and declared: its settings in `wmr keys`, its name in --plant's help.
execute_process(COMMAND ${wmr} keys RESULT_VARIABLE result OUTPUT_VARIABLE keys ERROR_VARIABLE keys)
expect_in("${keys}" "${plant}.servo_gain: number [N s/m], default 20"
          "wmr keys does not list the plant's own settings")
execute_process(COMMAND ${wmr} run --help OUTPUT_VARIABLE help ERROR_VARIABLE help)
expect_in("${help}" "${plant}" "wmr run --help does not offer the plant")

# Runs `wmr run scenarios/circle.yaml` on the kinematic plant and the fourth one into
# ${out}/<name>, with the --set arguments that follow; sets `out_gap` to summary.json's
# largest position gap between the two [m].
function(run_pair name out_gap)
  set(arguments "")
  foreach(assignment ${ARGN})
    list(APPEND arguments --set ${assignment})
  endforeach()
  execute_process(COMMAND ${wmr} run ${tree}/scenarios/circle.yaml --plant kinematic,${plant}
                          --no-plots -q --out ${out}/${name} --set physics.wheel_effort=100
                          ${arguments}
                  RESULT_VARIABLE result OUTPUT_VARIABLE log ERROR_VARIABLE log)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "wmr run --plant kinematic,${plant} (${name}) failed: ${log}")
  endif()
  if(NOT EXISTS ${out}/${name}/${plant}.csv)
    message(FATAL_ERROR "the run ${name} wrote no ${plant}.csv")
  endif()
  file(READ ${out}/${name}/summary.json summary)
  string(JSON b GET "${summary}" comparisons 0 b)
  if(NOT b STREQUAL plant)
    message(FATAL_ERROR "summary.json compares kinematic with ${b}, not with ${plant}")
  endif()
  string(JSON gap GET "${summary}" comparisons 0 max_position_gap)
  set(${out_gap} ${gap} PARENT_SCOPE)
endfunction()

# With m b^2 / 4 as its yaw inertia and its wheel force inside the limit, the dynamic unicycle
# is the kinematic plant with a first-order wheel lag of tau = m / 2k (2 kg, 20 N s/m: 0.05 s):
# the same equations, integrated two ways (RK4 at 1 ms against exact wheel speeds and
# mean-twist arcs). Without the lag the kinematic robot is centimetres away.
run_pair(lagged lagged_gap robot.motor_time_constant=0.05)
run_pair(ideal ideal_gap)
message(STATUS "largest position gap to the kinematic plant: ${lagged_gap} m with its lag, "
               "${ideal_gap} m without")
# Measured: 0.6 um (2026-12-24).
if(NOT lagged_gap LESS 1e-5)
  message(FATAL_ERROR "the dynamic unicycle is ${lagged_gap} m from the kinematic plant with "
                      "the same wheel lag; the two methods should agree within 10 um")
endif()
if(NOT ideal_gap GREATER 5e-3)
  message(FATAL_ERROR "the dynamic unicycle is only ${ideal_gap} m from the ideal robot; its "
                      "dynamics did not act")
endif()
