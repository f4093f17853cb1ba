# Command-line tests: each tests/cli/*.cmake registers its own with glint_cli_test().
#
# glint_cli_test(NAME EXIT_CODE REGEX COMMAND args...): runs build/glint with args (in the
# build directory, SOURCE standing for the source tree), passes only when the exit code is
# EXIT_CODE and stderr+stdout match the extended regular expression REGEX.
function(glint_cli_test name code regex)
  add_test(NAME "cli: ${name}"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh ${code} ${regex}
                   $<TARGET_FILE:glint> ${ARGN}
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties("cli: ${name}" PROPERTIES ENVIRONMENT "SOURCE=${PROJECT_SOURCE_DIR}")
endfunction()

file(GLOB cli_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/cli/*.cmake)
foreach(f ${cli_tests})
  include(${f})
endforeach()
