# Helpers of the configure-time contract tests (controller_set/check.cmake,
# plant_set/check.cmake), which configure small CMake projects on fixture folders.

# Configures the project in `source` into `build` with the extra -D arguments that follow;
# sets `out_result` to CMake's exit code and `out_log` to its output on one line (CMake wraps
# long messages). GENERATOR is the caller's.
function(configure_project source build out_result out_log)
  execute_process(COMMAND ${CMAKE_COMMAND} -G ${GENERATOR} -S ${source} -B ${build} ${ARGN}
                  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  set(${out_result} ${result} PARENT_SCOPE)
  string(REGEX REPLACE "[ \n]+" " " output "${output}")
  set(${out_log} "${output}" PARENT_SCOPE)
endfunction()

# Stops unless `text` holds `part`; `what` says what was looked for.
function(expect_in text part what)
  string(FIND "${text}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}:\n${text}")
  endif()
endfunction()

# Stops unless a fixture's configure (`result`, `log` of configure_project) stopped with a
# message holding `part`.
function(expect_stopped name result log part)
  if(result EQUAL 0)
    message(FATAL_ERROR "the fixture ${name} configured; it should stop with '${part}'")
  endif()
  expect_in("${log}" "${part}" "the fixture ${name}'s message does not say '${part}'")
endfunction()
