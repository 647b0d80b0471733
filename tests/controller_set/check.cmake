# The controller registry's contract (cmake -P): a new controller is its header plus one line
# in list.cmake; its source is compiled only when it has one; a header or source left out of
# the list, or a listed name with no header, stops the configure with a message naming the
# file. (That each kName is its file's name is a static_assert in the generated header; here
# only its text is checked.)
# WMR_SOURCE_DIR is the repository root, WORK_DIR a scratch folder of this test's own, GENERATOR
# the CMake generator to configure the fixtures with.
set(fixture ${CMAKE_CURRENT_LIST_DIR})
include(${CMAKE_CURRENT_LIST_DIR}/../configure_fixtures.cmake)

function(configure_fixture name list_text files out_result out_log)
  set(dir ${WORK_DIR}/${name})
  file(REMOVE_RECURSE ${dir})
  file(MAKE_DIRECTORY ${dir}/controllers)
  file(WRITE ${dir}/controllers/list.cmake "${list_text}")
  foreach(file ${files})
    file(WRITE ${dir}/controllers/${file} "// fixture\n")
  endforeach()
  configure_project(${fixture} ${dir}/build result log -DWMR_SOURCE_DIR=${WMR_SOURCE_DIR}
                    -DCONTROLLERS_DIR=${dir}/controllers)
  set(${out_result} ${result} PARENT_SCOPE)
  set(${out_log} "${log}" PARENT_SCOPE)
endfunction()

# A fixture whose configure must stop with a message holding `part`.
function(expect_refused name list_text files part)
  configure_fixture(${name} "${list_text}" "${files}" result log)
  expect_stopped(${name} "${result}" "${log}" "${part}")
endfunction()

# Two controllers, one of them a single header: both reach the tuple, in the list's order.
configure_fixture(added "set(WMR_CONTROLLERS\n  paper_law\n  my_new_law\n)\n"
                  "paper_law.hpp;paper_law.cpp;my_new_law.hpp" result log)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the fixture did not configure: ${log}")
endif()
file(READ ${WORK_DIR}/added/build/generated/control/controller_set.hpp header)
expect_in("${header}" "std::tuple<PaperLawParams, MyNewLawParams>"
          "the tuple does not list PaperLawParams, MyNewLawParams")
expect_in("${header}" "#include \"control/controllers/my_new_law.hpp\""
          "my_new_law.hpp is not included")
expect_in("${header}" "MyNewLawParams::kName == std::string_view(\"my_new_law\")"
          "no check that my_new_law's kName is its file's name")
file(READ ${WORK_DIR}/added/build/sources.txt sources)
if(NOT sources STREQUAL "${WORK_DIR}/added/controllers/paper_law.cpp")
  message(FATAL_ERROR "the sources should be paper_law.cpp alone, not: ${sources}")
endif()

# A header nobody listed; a source nobody listed, beside a listed controller; a listed name
# with no header.
expect_refused(unlisted "set(WMR_CONTROLLERS paper_law)\n" "paper_law.hpp;forgotten.hpp"
               "forgotten.hpp: not in")
expect_refused(orphan "set(WMR_CONTROLLERS paper_law)\n" "paper_law.hpp;stray.cpp"
               "stray.cpp: not in")
expect_refused(missing "set(WMR_CONTROLLERS paper_law ghost)\n" "paper_law.hpp"
               "ghost has no header ghost.hpp")

file(REMOVE_RECURSE ${WORK_DIR})
message(STATUS "controller registry: a header and its line make a controller")
