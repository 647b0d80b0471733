# The same robot in MuJoCo, the second engine: the only code that includes MuJoCo, loaded as the
# plugin libwmr_plant_mujoco.so when a run uses it. Built by default wherever the library is
# found (Debian's libmujoco-dev).
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  set(wmr_mujoco_found ON)
else()
  set(wmr_mujoco_found OFF)
endif()
option(WMR_WITH_MUJOCO "Build the MuJoCo physics plant (needs libmujoco)" ${wmr_mujoco_found})
if(WMR_WITH_MUJOCO)
  if(NOT wmr_mujoco_found)
    message(FATAL_ERROR "WMR_WITH_MUJOCO is ON but MuJoCo (mujoco/mujoco.h, libmujoco) is not "
                        "found: install libmujoco-dev or configure with -DWMR_WITH_MUJOCO=OFF")
  endif()
  # Debian's mujocoConfig.cmake names an include folder it does not install (libqhull_r),
  # which CMake refuses, so the target is made here from the header and the library.
  add_library(wmr_mujoco_library INTERFACE IMPORTED)
  target_include_directories(wmr_mujoco_library SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(wmr_mujoco_library INTERFACE ${MUJOCO_LIBRARY})
endif()
wmr_plant(
  DOC "the same robot in MuJoCo, to tell physics from an engine's artifact"
  OPTION WMR_WITH_MUJOCO
  PHYSICS
  COLOUR 0.05 0.60 0.30
  ENGINE_SOURCES mjcf.cpp mujoco_plant.cpp
  ENGINE_LIBRARIES wmr_mujoco_library
)
