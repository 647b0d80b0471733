# A C++ program that uses wmr's kinematic core through its CMake package, as a user would:
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=<wmr's install prefix>
cmake_minimum_required(VERSION 3.25)
project(wmr_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(wmr REQUIRED)
add_executable(track_a_circle track_a_circle.cpp)
target_link_libraries(track_a_circle PRIVATE wmr::wmr_core)
