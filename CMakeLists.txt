cmake_minimum_required(VERSION 3.25)
project(wmr VERSION 0.1.0 LANGUAGES CXX DESCRIPTION "Differential-drive tracking simulator")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WMR_WERROR "Treat compiler warnings as errors" OFF)
option(WMR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WMR_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(WMR_BUILD_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(WMR_BUILD_REPRODUCE "Build wmr_reproduce, which regenerates the reports (needs both engines)" ON)
option(WMR_UNITY_BUILD "Compile each library of src/ as unity sources of a few files each" ON)
option(WMR_TEST_FOURTH_PLANT "Test a fourth plant added as a folder and a line (builds a copy of wmr)"
       OFF)
option(WMR_WITH_FRAMES "Build the off-screen frames (needs OSMesa and stb)" ON)
# The Python module is built by default wherever pybind11, Python's headers and numpy are found
# (Debian's pybind11-dev, python3-dev, python3-numpy). The system interpreter is preferred to
# any other python3 on PATH (a pyenv one may lack numpy).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the module")
endif()
set(Python3_FIND_UNVERSIONED_NAMES FIRST)
find_package(Python3 3.9 QUIET COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 2.6 QUIET CONFIG)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(wmr_python_found ON)
else()
  set(wmr_python_found OFF)
endif()
option(WMR_WITH_PYTHON "Build the Python module wmr (needs pybind11, Python 3 and numpy)"
       ${wmr_python_found})
if(WMR_WITH_PYTHON AND NOT wmr_python_found)
  message(FATAL_ERROR "WMR_WITH_PYTHON is ON but pybind11, Python 3's headers or numpy are not "
                      "found: install pybind11-dev python3-dev python3-numpy or configure with "
                      "-DWMR_WITH_PYTHON=OFF")
endif()

# Static libraries end up in the frames plugin, a shared module, too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
# The wmr program links yaml-cpp's static archive where there is one (Debian's libyaml-cpp-dev
# ships it, built position-independent): one shared library fewer to map and relocate is about
# 11 fewer page faults for every start (README, Speed). Everything else links the shared one.
option(WMR_STATIC_YAML_CPP "Link the wmr program with yaml-cpp's static archive if found" ON)
if(WMR_STATIC_YAML_CPP AND TARGET yaml-cpp)
  # Only the archive beside the shared library find_package found (the same build of yaml-cpp),
  # and only if a program links with it as this compiler links them (a PIE needs PIC objects).
  get_target_property(yaml_cpp_library yaml-cpp LOCATION)
  if(yaml_cpp_library)
    get_filename_component(yaml_cpp_dir "${yaml_cpp_library}" DIRECTORY)
    find_library(WMR_YAML_CPP_ARCHIVE NAMES libyaml-cpp.a PATHS ${yaml_cpp_dir} NO_DEFAULT_PATH)
  endif()
  if(WMR_YAML_CPP_ARCHIVE)
    include(CheckCXXSourceCompiles)
    get_target_property(CMAKE_REQUIRED_INCLUDES yaml-cpp INTERFACE_INCLUDE_DIRECTORIES)
    set(CMAKE_REQUIRED_LIBRARIES "${WMR_YAML_CPP_ARCHIVE}")
    set(CMAKE_REQUIRED_QUIET ON)
    check_cxx_source_compiles("#include <yaml-cpp/yaml.h>
int main() { return YAML::Load(\"a: 1\")[\"a\"].as<int>() == 1 ? 0 : 1; }"
                              WMR_YAML_CPP_ARCHIVE_LINKS)
    unset(CMAKE_REQUIRED_INCLUDES)
    unset(CMAKE_REQUIRED_LIBRARIES)
    unset(CMAKE_REQUIRED_QUIET)
    if(NOT WMR_YAML_CPP_ARCHIVE_LINKS)
      message(STATUS "wmr: ${WMR_YAML_CPP_ARCHIVE} does not link into a program; using the shared yaml-cpp")
      unset(WMR_YAML_CPP_ARCHIVE CACHE)
    endif()
  endif()
endif()
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(urdfdom REQUIRED IMPORTED_TARGET urdfdom tinyxml)
# The plants (src/plant/list.cmake): each folder's plant.cmake declares its option
# (WMR_WITH_BULLET, WMR_WITH_MUJOCO) and finds what its engine needs.
include(cmake/plant_set.cmake)
wmr_plant_set_declare(${PROJECT_SOURCE_DIR}/src/plant)
if(WMR_WITH_FRAMES)
  pkg_check_modules(osmesa REQUIRED IMPORTED_TARGET osmesa)
  pkg_check_modules(stb REQUIRED IMPORTED_TARGET stb)
  # The frames' text (FreeType draws DejaVu Sans, which fontconfig finds) and PNGs (zlib).
  pkg_check_modules(render_libs REQUIRED IMPORTED_TARGET freetype2 fontconfig zlib)
else()
  # Only the tests that decode PNG plots use it then.
  pkg_check_modules(stb QUIET IMPORTED_TARGET stb)
endif()
find_package(CLI11 QUIET CONFIG)
if(NOT CLI11_FOUND)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()

# Warnings apply to our own targets only; third-party headers come in as SYSTEM.
add_library(wmr_warnings INTERFACE)
target_compile_options(wmr_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                              -Wno-sign-conversion)
# GCC 12 reports -Wrestrict on std::string concatenation at -O3 where nothing overlaps (GCC
# bugs 105329 and 105651, fixed in GCC 13).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(wmr_warnings INTERFACE -Wno-restrict)
endif()
if(WMR_WERROR)
  target_compile_options(wmr_warnings INTERFACE -Werror)
endif()

add_subdirectory(src)

if(WMR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(WMR_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is skipped")
  endif()
endif()
