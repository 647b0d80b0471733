# The Python package `wmr`: the native module _wmr and the package's Python files, laid out in
# <build>/python/wmr/ so that PYTHONPATH=<build>/python imports it from the build tree, and
# installed into WMR_PYTHON_INSTALL_DIR under the prefix. The module finds wmr's plugins and
# data from its own place (module.cpp, find_install_root).
set(WMR_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the package wmr, under the prefix")

# NO_EXTRAS: no link-time optimisation or stripping, which the static libraries are not built for.
pybind11_add_module(wmr_python MODULE NO_EXTRAS module.cpp interrupts.cpp python_controller.cpp
                    python_path.cpp path_bindings.cpp native_run.cpp sweep_bindings.cpp)
target_link_libraries(wmr_python PRIVATE wmr_run_outputs nlohmann_json::nlohmann_json wmr_warnings)
set_target_properties(wmr_python PROPERTIES OUTPUT_NAME _wmr CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/wmr)

set(wmr_python_files wmr/__init__.py wmr/errors.py wmr/results.py)
foreach(file ${wmr_python_files})
  configure_file(${file} ${PROJECT_BINARY_DIR}/python/${file} COPYONLY)
endforeach()

install(TARGETS wmr_python LIBRARY DESTINATION ${WMR_PYTHON_INSTALL_DIR}/wmr)
list(TRANSFORM wmr_python_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
install(FILES ${wmr_python_files} DESTINATION ${WMR_PYTHON_INSTALL_DIR}/wmr)
