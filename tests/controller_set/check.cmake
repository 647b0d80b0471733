# The controller registry's contract (cmake -P): a new controller is its header plus one line
# in list.cmake; its source is compiled only when it has one; a header or source left out of
# the list, or a listed name with no header, stops the configure with a message naming the
# file. (That each kName is its file's name is a static_assert in the generated header; here
# only its text is checked.)
# WMR_SOURCE_DIR is the repository root, WORK_DIR a scratch folder of this test's own, GENERATOR
# the CMake generator to configure the fixtures with.
set(fixture ${CMAKE_CURRENT_LIST_DIR})

function(configure_fixture name list_text files out_result out_log)
  set(dir ${WORK_DIR}/${name})
  file(REMOVE_RECURSE ${dir})
  file(MAKE_DIRECTORY ${dir}/controllers)
  file(WRITE ${dir}/controllers/list.cmake "${list_text}")
  foreach(file ${files})
    file(WRITE ${dir}/controllers/${file} "// fixture\n")
  endforeach()
  execute_process(COMMAND ${CMAKE_COMMAND} -G ${GENERATOR} -S ${fixture} -B ${dir}/build
                          -DWMR_SOURCE_DIR=${WMR_SOURCE_DIR} -DCONTROLLERS_DIR=${dir}/controllers
                  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  set(${out_result} ${result} PARENT_SCOPE)
  string(REGEX REPLACE "[ \n]+" " " output "${output}")  # CMake wraps long messages
  set(${out_log} "${output}" PARENT_SCOPE)
endfunction()

# Two controllers, one of them a single header: both reach the tuple, in the list's order.
configure_fixture(added "set(WMR_CONTROLLERS\n  paper_law\n  my_new_law\n)\n"
                  "paper_law.hpp;paper_law.cpp;my_new_law.hpp" result log)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the fixture did not configure: ${log}")
endif()
file(READ ${WORK_DIR}/added/build/generated/control/controller_set.hpp header)
string(FIND "${header}" "std::tuple<PaperLawParams, MyNewLawParams>" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "the tuple does not list PaperLawParams, MyNewLawParams:\n${header}")
endif()
string(FIND "${header}" "#include \"control/controllers/my_new_law.hpp\"" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "my_new_law.hpp is not included:\n${header}")
endif()
string(FIND "${header}" "MyNewLawParams::kName == std::string_view(\"my_new_law\")" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "no check that my_new_law's kName is its file's name:\n${header}")
endif()
file(READ ${WORK_DIR}/added/build/sources.txt sources)
if(NOT sources STREQUAL "${WORK_DIR}/added/controllers/paper_law.cpp")
  message(FATAL_ERROR "the sources should be paper_law.cpp alone, not: ${sources}")
endif()

# A header nobody listed.
configure_fixture(unlisted "set(WMR_CONTROLLERS paper_law)\n" "paper_law.hpp;forgotten.hpp"
                  result log)
if(result EQUAL 0)
  message(FATAL_ERROR "an unlisted controller header configured")
endif()
string(FIND "${log}" "forgotten.hpp: not in" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "the message does not name forgotten.hpp: ${log}")
endif()

# A source nobody listed, beside a listed controller.
configure_fixture(orphan "set(WMR_CONTROLLERS paper_law)\n" "paper_law.hpp;stray.cpp" result log)
if(result EQUAL 0)
  message(FATAL_ERROR "an unlisted controller source configured")
endif()
string(FIND "${log}" "stray.cpp: not in" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "the message does not name stray.cpp: ${log}")
endif()

# A listed name with no header.
configure_fixture(missing "set(WMR_CONTROLLERS paper_law ghost)\n" "paper_law.hpp" result log)
if(result EQUAL 0)
  message(FATAL_ERROR "a listed controller without a header configured")
endif()
string(FIND "${log}" "ghost has no header ghost.hpp" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "the message does not name ghost: ${log}")
endif()

file(REMOVE_RECURSE ${WORK_DIR})
message(STATUS "controller registry: a header and its line make a controller")
