# Writes <generated>/control/controller_set.hpp from src/control/controllers/list.cmake: the
# controllers' includes and the tuple of their parameter structs, so that adding a controller
# is its file plus its line in the list. Sets WMR_CONTROLLER_SOURCES to the sources to compile.
include(${CMAKE_CURRENT_LIST_DIR}/names.cmake)

function(wmr_controller_set controllers_dir generated_dir)
  include(${controllers_dir}/list.cmake)  # an included file reconfigures when it changes
  # A file nobody listed would be a controller, or part of one, that silently does not exist;
  # the glob also reconfigures when one is added or removed.
  file(GLOB files CONFIGURE_DEPENDS RELATIVE ${controllers_dir} ${controllers_dir}/*.hpp
       ${controllers_dir}/*.cpp)
  foreach(file ${files})
    string(REGEX REPLACE "\\.(hpp|cpp)$" "" name "${file}")
    if(NOT name IN_LIST WMR_CONTROLLERS)
      message(FATAL_ERROR "${controllers_dir}/${file}: not in ${controllers_dir}/list.cmake; "
                          "add the line ${name} there")
    endif()
  endforeach()
  set(includes "")
  set(types "")
  set(checks "")
  set(sources "")
  foreach(name ${WMR_CONTROLLERS})
    if(NOT name MATCHES "^[a-z][a-z0-9]*(_[a-z0-9]+)*$")
      message(FATAL_ERROR "${controllers_dir}/list.cmake: '${name}' is not a snake_case name")
    endif()
    if(NOT EXISTS ${controllers_dir}/${name}.hpp)
      message(FATAL_ERROR "${controllers_dir}/list.cmake: ${name} has no header ${name}.hpp")
    endif()
    # carrot_iol gives CarrotIolParams.
    wmr_camel_case(${name} type)
    string(APPEND type "Params")
    string(APPEND includes "#include \"control/controllers/${name}.hpp\"\n")
    list(APPEND types "${type}")
    string(APPEND checks "static_assert(${type}::kName == std::string_view(\"${name}\"),\n"
                         "              \"${name}.hpp: ${type}::kName must be its file's name\");\n")
    if(EXISTS ${controllers_dir}/${name}.cpp)
      list(APPEND sources ${controllers_dir}/${name}.cpp)
    endif()
  endforeach()
  list(JOIN types ", " type_list)
  file(CONFIGURE OUTPUT ${generated_dir}/control/controller_set.hpp @ONLY CONTENT
"#pragma once
// Written by CMake (cmake/controller_set.cmake) from src/control/controllers/list.cmake.

#include <string_view>
#include <tuple>

@includes@
namespace wmr {

/// The closed set of controllers, in the list's order.
using ControllerParamsSet = std::tuple<@type_list@>;

@checks@
}  // namespace wmr
")
  set(WMR_CONTROLLER_SOURCES ${sources} PARENT_SCOPE)
endfunction()
