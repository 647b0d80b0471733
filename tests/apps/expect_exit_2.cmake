# Runs the wmr executable on a bad override and checks the exit code and the one-line message.
execute_process(COMMAND ${WMR} validate ${SCENARIO} --set controller.k_theta=abc
                RESULT_VARIABLE code ERROR_VARIABLE message OUTPUT_QUIET)
if(NOT code EQUAL 2)
  message(FATAL_ERROR "expected exit code 2, got ${code}")
endif()
if(NOT message MATCHES "^wmr: [^\n]*mixed.yaml: --set controller.k_theta: expected a number, got \"abc\"\n$")
  message(FATAL_ERROR "unexpected message: ${message}")
endif()
