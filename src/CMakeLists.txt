configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp @ONLY)

# The kinematic core: no Bullet, no GL. Everything the loop, the scenarios and the outputs need.
add_library(wmr_core STATIC
  core/diff_drive.cpp
  core/format.cpp
  trajectory/analytic.cpp
  trajectory/mixed.cpp
  trajectory/polyline.cpp
  trajectory/samples.cpp
  trajectory/trajectory.cpp
  control/carrot_iol.cpp
  plant/kinematic_plant.cpp
  sim/metrics.cpp
  sim/simulation.cpp
  io/json_writer.cpp
  io/log_csv.cpp
  io/output_dir.cpp
  io/read_file.cpp
  scenario/load.cpp
  scenario/samples_csv.cpp
  scenario/yaml_fields.cpp
  experiment/run.cpp
  experiment/sweep.cpp
)
target_include_directories(wmr_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(wmr_core PUBLIC Eigen3::Eigen yaml-cpp Threads::Threads PRIVATE wmr_warnings)

add_library(wmr_cli STATIC apps/cli.cpp)
target_link_libraries(wmr_cli PUBLIC wmr_core PRIVATE CLI11::CLI11 wmr_warnings)

add_executable(wmr apps/main.cpp)
target_link_libraries(wmr PRIVATE wmr_cli wmr_warnings)
