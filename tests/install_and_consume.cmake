# Installs this build into a fresh prefix, then builds and runs examples/consumer against it
# through find_package(wmr), and runs the installed wmr from elsewhere: the package, the
# installed models and plugins, and no path into the source or build tree.
# BUILD_DIR, SOURCE_DIR, WORK (a scratch folder), and the build's CXX, CXX_FLAGS and LINK_FLAGS
# are given.
file(REMOVE_RECURSE "${WORK}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK}/prefix"
                RESULT_VARIABLE failed OUTPUT_QUIET)
if(failed)
  message(FATAL_ERROR "cmake --install failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/consumer" -B "${WORK}/build"
                        -G Ninja -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release
                        -DCMAKE_CXX_COMPILER=${CXX} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
                        "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}"
                RESULT_VARIABLE failed OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(failed)
  message(FATAL_ERROR "the consumer does not configure:\n${log}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK}/build" RESULT_VARIABLE failed
                OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(failed)
  message(FATAL_ERROR "the consumer does not build:\n${log}")
endif()
# From the prefix's own scenarios, in a folder that is neither the source nor the build tree.
execute_process(COMMAND "${WORK}/build/track_a_circle" "${WORK}/prefix/share/wmr/scenarios/circle.yaml"
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE failed OUTPUT_VARIABLE out
                ERROR_VARIABLE log)
if(failed OR NOT out MATCHES "^rows 801 ")
  message(FATAL_ERROR "the consumer did not run: ${out} ${log}")
endif()
execute_process(COMMAND "${WORK}/prefix/bin/wmr" run "${WORK}/prefix/share/wmr/scenarios/line.yaml"
                        --no-plots -q --out "${WORK}/out"
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE failed ERROR_VARIABLE log)
if(failed OR NOT EXISTS "${WORK}/out/summary.json")
  message(FATAL_ERROR "the installed wmr did not run: ${log}")
endif()
# The installed Python module, with no PYTHONPATH into the build tree: it finds the prefix's
# scenarios, models and plugins from its own place. PYTHON and PYTHON_DIR (the module's folder
# under the prefix) are given when the module is built.
if(PYTHON)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${WORK}/prefix/${PYTHON_DIR}"
                          ${PYTHON} -c "import wmr; r = wmr.run('${WORK}/prefix/share/wmr/scenarios/line.yaml', plants=wmr.plants()); print(wmr.__file__, len(r[wmr.plants()[-1]]['t']))"
                  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE failed OUTPUT_VARIABLE python_out
                  ERROR_VARIABLE log)
  if(failed OR NOT python_out MATCHES "^${WORK}/prefix/")
    message(FATAL_ERROR "the installed Python module did not run: ${python_out} ${log}")
  endif()
endif()
file(REMOVE_RECURSE "${WORK}")
message(STATUS "installed, consumed and run: ${out} ${python_out}")
