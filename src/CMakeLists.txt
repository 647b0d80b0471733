configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp @ONLY)

# The kinematic core: no Bullet, no GL. The loop, the scenarios, the robot model and the outputs.
add_library(wmr_core STATIC
  core/diff_drive.cpp
  core/format.cpp
  core/interrupt.cpp
  core/text.cpp
  trajectory/analytic.cpp
  trajectory/mixed.cpp
  trajectory/polyline.cpp
  trajectory/samples.cpp
  trajectory/trajectory.cpp
  control/carrot_iol.cpp
  control/classic.cpp
  control/controller.cpp
  control/controller_spec.cpp
  model/urdf_loader.cpp
  model/xml_depth.cpp
  plant/kinematic_plant.cpp
  plant/runaway.cpp
  sim/metrics.cpp
  sim/simulation.cpp
  io/json_writer.cpp
  io/log_csv.cpp
  io/output_dir.cpp
  io/process.cpp
  io/read_file.cpp
  scenario/load.cpp
  scenario/samples_csv.cpp
  scenario/yaml_fields.cpp
)
target_include_directories(wmr_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(wmr_core PRIVATE WMR_PROJECT_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(wmr_core PUBLIC Eigen3::Eigen yaml-cpp Threads::Threads
                               PRIVATE PkgConfig::urdfdom nlohmann_json::nlohmann_json wmr_warnings)

# The physics plant: the only code that includes Bullet (float64 build).
add_library(wmr_bullet STATIC plant/bullet_plant.cpp)
target_link_libraries(wmr_bullet PUBLIC wmr_core PRIVATE PkgConfig::bullet wmr_warnings)

# Plots through gnuplot (an external program; no GL).
add_library(wmr_plot STATIC plot/plots.cpp plot/gnuplot.cpp)
target_link_libraries(wmr_plot PUBLIC wmr_core PRIVATE wmr_warnings)

# Off-screen frames: the only code that includes OSMesa, GL and stb.
add_library(wmr_render STATIC render/camera.cpp render/scene_renderer.cpp render/png.cpp
                              render/frames.cpp)
target_link_libraries(wmr_render PUBLIC wmr_core PRIVATE PkgConfig::osmesa PkgConfig::stb
                                                         Threads::Threads wmr_warnings)

# Runs of scenarios on the plants, and sweeps.
add_library(wmr_experiment STATIC experiment/run.cpp experiment/sweep.cpp experiment/claims.cpp
                                   experiment/compare.cpp experiment/tuning.cpp experiment/parallel.cpp)
target_link_libraries(wmr_experiment PUBLIC wmr_core PRIVATE wmr_bullet wmr_warnings)

add_library(wmr_cli STATIC apps/cli.cpp)
target_link_libraries(wmr_cli PUBLIC wmr_experiment wmr_render wmr_plot
                        PRIVATE CLI11::CLI11 wmr_warnings)

add_executable(wmr apps/main.cpp)
target_link_libraries(wmr PRIVATE wmr_cli wmr_warnings)

# Regenerates docs/reproduction.md (see scripts/reproduce.sh).
add_executable(wmr_reproduce apps/reproduce.cpp apps/comparison_report.cpp)
target_link_libraries(wmr_reproduce PRIVATE wmr_experiment wmr_plot wmr_warnings)
