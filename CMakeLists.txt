# glint: a deterministic CPU reference rasterizer for stylized specular highlights.
#
# The tree is one static library per stage of the data's path (src/<module>, headers in
# include/glint/<module>), one doctest executable per module (tests/<module>), and the
# command-line program build/glint (src/cli). Modules are found by glob so that adding a
# file needs no edit here; a module with no sources yet is skipped.
cmake_minimum_required(VERSION 3.25)
project(glint VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
# Golden images must not change with the compiler's whims: no FMA contraction, no fast-math,
# no -march=native (see README, "Determinism"). -O2 rather than -O3 keeps the default build
# conventional; both are bit-identical under these flags.
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math)
# The binary lands at build/glint, as the README promises.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(OpenImageIO REQUIRED)
# Debian 12's OpenImageIO config names /usr/include/opencv4 as an include directory although
# nothing of OpenCV is needed (or installed); drop it so CMake does not reject the target.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    list(FILTER dirs EXCLUDE REGEX "opencv")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
  endif()
endforeach()
find_package(nlohmann_json 3 REQUIRED)
find_package(doctest REQUIRED)
include(doctest)

# ASan + UBSan (tools/test.sh --sanitize builds build-sanitize/ with it). Any report aborts
# the program, so a test that triggers one fails.
option(GLINT_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(GLINT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(GLINT_SANITIZE=1)
endif()

# libFuzzer coverage for every library (tools/fuzz.sh builds build-fuzz/ with clang and
# this); the fuzz programs themselves link -fsanitize=fuzzer (tests/fuzz/CMakeLists.txt).
option(GLINT_FUZZ "instrument for libFuzzer (clang) and build tests/fuzz's fuzz_* programs" OFF)
if(GLINT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Every executable (glint, test programs, tools) links this: global operator new that puts
# blocks of 1 MiB and more on transparent huge pages (src/core/large_pages/operator_new.cpp).
# Not in a sanitizer build: its regions would hide 256 KiB - 1 MiB blocks from ASan, which
# sees only the region, not the blocks carved out of it.
if(GLINT_SANITIZE)
  add_library(glint_large_pages INTERFACE)
else()
  add_library(glint_large_pages OBJECT ${PROJECT_SOURCE_DIR}/src/core/large_pages/operator_new.cpp)
endif()

# glint_module(NAME DEPS ...): a static library from src/NAME/*.cpp, public headers in
# include/, and, when tests/NAME/*.cpp exist, the test executable test_NAME.
function(glint_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_library(glint_${name} STATIC ${sources})
  target_include_directories(glint_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include
                                             PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(glint_${name} PUBLIC ${M_DEPS})
  file(GLOB tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${name}/*.cpp)
  if(tests)
    add_executable(test_${name} ${tests} ${PROJECT_SOURCE_DIR}/tests/doctest_main.cpp)
    set_target_properties(test_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    target_link_libraries(test_${name} PRIVATE glint_${name} doctest::doctest glint_large_pages)
    target_compile_definitions(test_${name} PRIVATE
      GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLINT_BINARY_DIR="${CMAKE_BINARY_DIR}")
    doctest_discover_tests(test_${name} TEST_PREFIX "${name}: "
      WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  endif()
endfunction()

# Stage order = the data's path: scene -> mesh -> curvature -> highlight -> raster/shading ->
# image -> diff. Each module depends only on modules before it.
glint_module(core     DEPS glm::glm Threads::Threads)
glint_module(mesh     DEPS glint_core CGAL::CGAL Eigen3::Eigen)
glint_module(curvature DEPS glint_mesh Eigen3::Eigen nlohmann_json::nlohmann_json)
# -O3 for the curvature module alone: Eigen's 3x3 eigensolver and the ball walk run 9 % faster
# (glint curvature on the 51k-face torus, 0.046 -> 0.042 s); its CSVs are bit-identical.
target_compile_options(glint_curvature PRIVATE $<$<CONFIG:Release>:-O3>)
glint_module(raster   DEPS glint_core)
glint_module(image    DEPS glint_core OpenImageIO::OpenImageIO)
glint_module(shading  DEPS glint_raster glint_image)
glint_module(highlight DEPS glint_mesh glint_curvature Eigen3::Eigen nlohmann_json::nlohmann_json)
glint_module(scene    DEPS glint_mesh glint_curvature glint_highlight glint_shading nlohmann_json::nlohmann_json)
glint_module(render   DEPS glint_scene glint_curvature glint_highlight glint_shading glint_image)
glint_module(diff     DEPS glint_image)
glint_module(golden   DEPS glint_render glint_diff nlohmann_json::nlohmann_json)

file(GLOB cli_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
if(cli_sources)
  add_executable(glint ${cli_sources})
  target_include_directories(glint PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(glint PRIVATE glint_large_pages)
  foreach(m core mesh curvature raster image shading highlight scene render diff golden)
    if(TARGET glint_${m})
      target_link_libraries(glint PRIVATE glint_${m})
    endif()
  endforeach()
endif()

# Tools outside the default build's hot path (benchmarks against llvmpipe, studies).
if(EXISTS ${PROJECT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()

enable_testing()
# Command-line tests (exit codes, messages) and golden checks register themselves here.
if(EXISTS ${PROJECT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
