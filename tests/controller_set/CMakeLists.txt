# A project of nothing but cmake/controller_set.cmake, configured by check.cmake on fixture folders.
cmake_minimum_required(VERSION 3.22)
project(controller_set_fixture NONE)
include(${WMR_SOURCE_DIR}/cmake/controller_set.cmake)
wmr_controller_set(${CONTROLLERS_DIR} ${CMAKE_BINARY_DIR}/generated)
file(WRITE ${CMAKE_BINARY_DIR}/sources.txt "${WMR_CONTROLLER_SOURCES}")
