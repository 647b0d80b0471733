add_executable(wmr_bench kinematic_bench.cpp)
target_compile_definitions(wmr_bench PRIVATE WMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(wmr_bench PRIVATE wmr_experiment benchmark::benchmark
                                        benchmark::benchmark_main wmr_warnings)
if(WMR_WITH_BULLET)
  target_sources(wmr_bench PRIVATE bullet_bench.cpp)
  target_link_libraries(wmr_bench PRIVATE wmr_bullet)
endif()
if(WMR_WITH_MUJOCO)
  target_sources(wmr_bench PRIVATE mujoco_bench.cpp)
  target_link_libraries(wmr_bench PRIVATE wmr_mujoco)
endif()
if(WMR_WITH_FRAMES)
  target_sources(wmr_bench PRIVATE render_bench.cpp)
  target_link_libraries(wmr_bench PRIVATE wmr_render PkgConfig::stb)
endif()

# Starting wmr as a process: time and peak memory, beside a baseline binary (see the source).
add_executable(wmr_startup_bench startup_bench.cpp)
target_compile_definitions(wmr_startup_bench PRIVATE WMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    WMR_BINARY="$<TARGET_FILE:wmr>")
target_link_libraries(wmr_startup_bench PRIVATE benchmark::benchmark benchmark::benchmark_main
                                                wmr_warnings)
add_dependencies(wmr_startup_bench wmr)

# The one-hour soak of the Bullet plant (not a timed test; see the README).
if(WMR_WITH_BULLET)
  add_executable(wmr_soak soak.cpp)
  target_compile_definitions(wmr_soak PRIVATE WMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(wmr_soak PRIVATE wmr_experiment wmr_bullet wmr_warnings)
endif()
