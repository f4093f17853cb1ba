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
  glint_doctest(test_allocations "allocations: ")
endif()

# The module graph (top-level CMakeLists.txt, glint_module): two probes compiled as code that
# links glint_raster alone, outside the default build; probe.cmake builds both and passes only
# when the declared include compiles and the undeclared one fails for want of the header.
add_library(graph_probe_declared OBJECT EXCLUDE_FROM_ALL module_graph/declared_include.cpp)
target_link_libraries(graph_probe_declared PRIVATE glint_raster)
add_library(graph_probe_undeclared OBJECT EXCLUDE_FROM_ALL module_graph/undeclared_include.cpp)
target_link_libraries(graph_probe_undeclared PRIVATE glint_raster)
add_test(NAME "graph: undeclared include fails to compile"
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/module_graph/probe.cmake)
# Every module includes only what it declares, and docs/architecture.md draws that graph.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME "graph: includes and docs/architecture.md match the declared graph"
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_module_graph.py
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/module_graph.txt)
# Its rules on libraries and clients (ports/<name>), on a tree made for them.
add_test(NAME "graph: undeclared libraries and clients' includes are errors"
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/module_graph/check_rules_test.py
                 ${PROJECT_SOURCE_DIR}/tools/check_module_graph.py)
# A value added to each closed set (shading model, light kind, blend, camera kind) is a compile
# error at every place tools/exhaustive_switches.txt lists, and nowhere else (issue 25).
add_test(NAME "graph: a new value of a closed set fails to compile at each of its switches"
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_exhaustive.py
                 ${CMAKE_BINARY_DIR} --expect ${PROJECT_SOURCE_DIR}/tools/exhaustive_switches.txt)
set_tests_properties("graph: a new value of a closed set fails to compile at each of its switches"
                     PROPERTIES PROCESSORS 2)
# The raster stage's hot files call no std::min, std::max or std::fill out of line, the
# fragment batch no memset, snapping no nearbyint and the vertex loop neither outcode nor
# to_window (issue 27's steps; tests/raster/check_inlined.py reads the archive's
# x86-64 relocations, so GCC on x86-64 only, where the pragma and the SSE2 path are; and an
# optimised build without sanitizers, since -O0 and the sanitizers' instrumentation keep calls
# out of line on purpose: elsewhere the test skips, saying why).
set(inlined_test "raster: the hot files call no min, max, fill, memset, nearbyint, outcode or to_window out of line")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$" AND NOT GLINT_SANITIZE)
  add_test(NAME "${inlined_test}"
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/raster/check_inlined.py
                   $<TARGET_FILE:glint_raster>)
else()
  add_test(NAME "${inlined_test}"
           COMMAND bash -c "echo 'skipped: needs GCC on x86-64, a Release or RelWithDebInfo build, no sanitizers (this build: ${CMAKE_CXX_COMPILER_ID} ${CMAKE_SYSTEM_PROCESSOR} ${CMAKE_BUILD_TYPE}, GLINT_SANITIZE=${GLINT_SANITIZE})'; exit 77")
  set_tests_properties("${inlined_test}" PROPERTIES SKIP_RETURN_CODE 77)
endif()
# A test that needs a program tools/setup.sh installs: COMMAND... where the program (the
# variable PROGRAM, a find_program result) was found; elsewhere a skip that says MISSING.
function(glint_test_needing name program missing)
  if(${program})
    add_test(NAME "${name}" COMMAND ${ARGN})
  else()
    add_test(NAME "${name}" COMMAND bash -c "echo 'skipped: ${missing}'; exit 77")
    set_tests_properties("${name}" PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endfunction()
# Every C++ file as clang-format writes it (docs/architecture.md).
find_program(GLINT_CLANG_FORMAT NAMES clang-format clang-format-14)
glint_test_needing("style: every C++ file is clang-format clean" GLINT_CLANG_FORMAT
                   "no clang-format (tools/setup.sh installs it)"
                   Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_format.py
                   ${GLINT_CLANG_FORMAT} ${PROJECT_SOURCE_DIR})
# The AVX2 blocks compile with clang as with GCC (tools/fuzz.sh builds the tree with clang, and
# the two spell a block's target differently: GLINT_AVX2_BEGIN, core/vector_isa.h).
find_program(GLINT_CLANGXX NAMES clang++-14 clang++)
glint_test_needing("build: the AVX2 blocks compile with clang" GLINT_CLANGXX
                   "no clang++ (tools/setup.sh installs clang-14)"
                   Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_clang.py
                   ${GLINT_CLANGXX} ${PROJECT_BINARY_DIR})
# Every "method.md §N" / "Table N" in the sources and docs names a part of docs/method.md.
add_test(NAME "docs: method.md citations resolve"
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_method_citations.py
                 ${PROJECT_SOURCE_DIR})

# The named stability suite (issue 19; docs/stability.md lists every case). Not a module, so
# registered here: test_stability links the whole library chain. Its precision cases compare
# the base pass with the reference's float arithmetic against the same pass in double: the
# object library below builds src/shading/phong_pixel_shader.cpp a second time with
# GLINT_BASE_PASS_DOUBLE (its class then has another name, surface_shaders.h), together with
# the harness that draws with it (tests/stability/base_pass.cpp, also built plain).
file(GLOB stability_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/stability/*_test.cpp)
add_library(stability_base_pass_double OBJECT
  ${PROJECT_SOURCE_DIR}/src/shading/phong_pixel_shader.cpp
  ${PROJECT_SOURCE_DIR}/tests/stability/base_pass.cpp)
target_compile_definitions(stability_base_pass_double PRIVATE GLINT_BASE_PASS_DOUBLE)
target_include_directories(stability_base_pass_double PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(stability_base_pass_double PRIVATE glint_render)
add_executable(test_stability ${stability_tests} ${PROJECT_SOURCE_DIR}/tests/stability/base_pass.cpp
  ${PROJECT_SOURCE_DIR}/tests/doctest_main.cpp $<TARGET_OBJECTS:stability_base_pass_double>)
set_target_properties(test_stability PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
target_include_directories(test_stability PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_stability PRIVATE glint_render glint_diff doctest::doctest
  glint_large_pages)
target_compile_definitions(test_stability PRIVATE
  GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLINT_BINARY_DIR="${CMAKE_BINARY_DIR}")
glint_doctest(test_stability "stability: ")
# The page and the suite name the same cases (tests/stability/page_matches_suite.sh).
add_test(NAME "stability page: docs/stability.md lists exactly the suite's cases"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/stability/page_matches_suite.sh
                 $<TARGET_FILE:test_stability> ${PROJECT_SOURCE_DIR}/docs/stability.md)

# Fuzz targets: the replay of seed corpora and kept findings; libFuzzer programs with
# GLINT_FUZZ=ON (tests/fuzz/CMakeLists.txt, tools/fuzz.sh).
add_subdirectory(fuzz)
# The error-against-time study's quick run and its checker (tests/study/CMakeLists.txt).
add_subdirectory(study)

# The installed tree and the Debian package (cmake/GlintInstall.cmake; README, "Installing"):
# a consumer project against `cmake --install`, and the .deb unpacked into a scratch root.
add_test(NAME "install: a consumer project builds against the installed tree"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/consumer.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-scratch/install-consumer)
add_test(NAME "install: the Debian package runs from a scratch root"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/package.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-scratch/install-package)

# The CI templates (docs/ci/): each file parsed and its jobs run in order on this machine as
# its engine would (tests/ci/run_ci.py), N = 3 shards, the jobs installing the package the
# fixture makes.
add_test(NAME "ci: the package the CI jobs install"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/ci/make_package.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_BINARY_DIR}/test-scratch/ci-package)
set_tests_properties("ci: the package the CI jobs install" PROPERTIES FIXTURES_SETUP glint_ci_package)
foreach(ci "github GitHub-Actions github-actions.yml" "gitlab GitLab-CI gitlab-ci.yml"
           "kubernetes Kubernetes-Indexed-Job kubernetes.yaml")
  separate_arguments(ci)
  list(GET ci 0 engine)
  list(GET ci 1 title)
  list(GET ci 2 file)
  string(REPLACE "-" " " title "${title}")
  add_test(NAME "ci: ${title} (docs/ci/${file}) runs with 3 shards"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/ci/ci_templates.sh ${engine}
                   ${PROJECT_SOURCE_DIR}/docs/ci/${file} ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/test-scratch/ci-${engine})
  set_tests_properties("ci: ${title} (docs/ci/${file}) runs with 3 shards" PROPERTIES
                       FIXTURES_REQUIRED glint_ci_package)
endforeach()

# Every doctest program's case names as ctest can run them: doctest_discover_tests keeps a
# case's name in a CMake list, so a ';' splits it, the case's ctest test filters on a name no
# case has, runs nothing and passes.
get_property(doctest_targets GLOBAL PROPERTY GLINT_DOCTEST_TARGETS)
set(doctest_files)
foreach(t ${doctest_targets})
  list(APPEND doctest_files $<TARGET_FILE:${t}>)
endforeach()
add_test(NAME "tests: every doctest case runs as its own ctest test"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/doctest_case_names.sh ${doctest_files})
