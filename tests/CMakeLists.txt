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

# Allocation counts (tests/allocations): a program of its own, because it replaces the global
# operator new with one that counts, in place of glint_large_pages'.
file(GLOB allocation_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/allocations/*.cpp)
if(allocation_tests)
  add_executable(test_allocations ${allocation_tests} ${PROJECT_SOURCE_DIR}/tests/doctest_main.cpp)
  set_target_properties(test_allocations PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_include_directories(test_allocations PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(test_allocations PRIVATE glint_highlight doctest::doctest)
  doctest_discover_tests(test_allocations TEST_PREFIX "allocations: "
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

# Fuzz targets: the replay of seed corpora and kept findings; libFuzzer programs with
# GLINT_FUZZ=ON (tests/fuzz/CMakeLists.txt, tools/fuzz.sh).
add_subdirectory(fuzz)
