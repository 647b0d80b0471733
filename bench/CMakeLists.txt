add_executable(wmr_bench kinematic_bench.cpp bullet_bench.cpp render_bench.cpp)
target_compile_definitions(wmr_bench PRIVATE WMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(wmr_bench PRIVATE wmr_experiment wmr_bullet wmr_render PkgConfig::stb benchmark::benchmark benchmark::benchmark_main
                                        wmr_warnings)

# The one-hour soak of the Bullet plant (not a timed test; see the README).
add_executable(wmr_soak soak.cpp)
target_compile_definitions(wmr_soak PRIVATE WMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(wmr_soak PRIVATE wmr_experiment wmr_bullet wmr_warnings)
