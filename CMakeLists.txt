# glint: a deterministic CPU reference rasterizer for stylized specular highlights.
#
# The tree is one static library per stage of the data's path (src/<module>, headers in
# include/glint/<module>), one doctest executable per module (tests/<module>), and the
# command-line program build/glint (src/cli). A module's files are found by glob so that
# adding a file needs no edit here; adding an include of another module needs its DEPS.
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
# -Wmissing-declarations: a function with external linkage has a declaration in a header (or
# sits in an anonymous namespace), so no definition is reachable by accident from elsewhere.
# -Werror=switch: every switch over a closed set (shading model, light kind, blend, camera
# kind, ...) names each value and has no default, so a new value is a compile error at every
# place that must handle it (issue 25), not a silent fall to another branch.
add_compile_options(-Wall -Wextra -Wpedantic -Wmissing-declarations -Werror=switch -ffp-contract=off
                    -fno-fast-math)
# Warnings as errors for CI (.ci/run, preset "ci"); off by default so a newer compiler's new
# warning does not stop a user's build.
option(GLINT_WERROR "Treat compiler warnings as errors" OFF)
if(GLINT_WERROR)
  add_compile_options(-Werror)
endif()
# The binary lands at build/glint, as the README promises.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
# Image files: EXR through OpenEXR, PNG through libpng (cheap to load, on every hot path).
# OpenImageIO only in the module glint_oiio (below), for the other formats.
find_package(OpenEXR REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenImageIO)
if(TARGET OpenImageIO::OpenImageIO)
  # Debian 12's OpenImageIO config names /usr/include/opencv4 as an include directory
  # although nothing of OpenCV is needed (or installed); drop it so CMake does not reject it.
  foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
    if(dirs)
      list(FILTER dirs EXCLUDE REGEX "opencv")
      set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
    endif()
  endforeach()
endif()
find_package(nlohmann_json 3 REQUIRED)
# SHA-256 for the run identity of report parts (golden/run_identity.h): libmd (BSD licence,
# Debian's libmd-dev), linked statically, so that no run maps one more shared library.
find_library(GLINT_LIBMD_STATIC NAMES libmd.a REQUIRED)
find_path(GLINT_LIBMD_INCLUDE sha2.h REQUIRED)
add_library(libmd::libmd STATIC IMPORTED)
set_target_properties(libmd::libmd PROPERTIES IMPORTED_LOCATION ${GLINT_LIBMD_STATIC}
                                              INTERFACE_INCLUDE_DIRECTORIES ${GLINT_LIBMD_INCLUDE})
find_package(doctest REQUIRED)
include(doctest)

# The real meshes some scenes use (CGAL's head, mannequin-devil, knot1) and the benchmarks'
# scanned models and knots (armadillo, bunny00, knot, knot2: studies/perf/speed_table.py) come
# from Debian's libcgal-demo archive, extracted at configure time into build/meshes, which is
# where a scene's "$GLINT_MESH_DIR/..." resolves unless the environment's GLINT_MESH_DIR says
# otherwise (docs/scene-format.md). So any build folder works; nothing is downloaded.
set(GLINT_MESH_ARCHIVE /usr/share/doc/libcgal-dev/data.tar.gz CACHE FILEPATH
    "CGAL's data archive (Debian: libcgal-demo) holding data/meshes/{head,mannequin-devil,knot,knot1,knot2,armadillo,bunny00}.off")
set(GLINT_MESH_DIR ${CMAKE_BINARY_DIR}/meshes)
set(glint_meshes head.off mannequin-devil.off knot.off knot1.off knot2.off armadillo.off bunny00.off)
set(glint_meshes_missing FALSE)
foreach(m ${glint_meshes})
  if(NOT EXISTS ${GLINT_MESH_DIR}/${m})
    set(glint_meshes_missing TRUE)
  endif()
endforeach()
if(glint_meshes_missing)
  if(NOT EXISTS ${GLINT_MESH_ARCHIVE})
    message(FATAL_ERROR "glint: ${GLINT_MESH_ARCHIVE} not found (install libcgal-demo, or set "
                        "GLINT_MESH_ARCHIVE): the scenes and tests need its meshes")
  endif()
  set(staging ${CMAKE_BINARY_DIR}/meshes-extract)
  file(REMOVE_RECURSE ${staging})
  list(TRANSFORM glint_meshes PREPEND "data/meshes/" OUTPUT_VARIABLE members)
  file(ARCHIVE_EXTRACT INPUT ${GLINT_MESH_ARCHIVE} DESTINATION ${staging} PATTERNS ${members})
  file(MAKE_DIRECTORY ${GLINT_MESH_DIR})
  foreach(m ${glint_meshes})
    file(COPY_FILE ${staging}/data/meshes/${m} ${GLINT_MESH_DIR}/${m})
  endforeach()
  file(REMOVE_RECURSE ${staging})
endif()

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

# The module graph is enforced, not only drawn. Each module's public headers are reachable
# only through a staging folder of its own, build/include/<module>/glint/<module> (a symlink
# to include/glint/<module>), which is glint_<module>'s one PUBLIC include directory; a module
# sees another module's headers only through target_link_libraries, i.e. only when it
# declares that module (directly, or through a module it declares). An #include of anything
# else fails to compile (test "graph: undeclared include fails to compile"). Private headers
# (src/<module>/*.h, included as "<module>/x.h") are staged the same way under
# build/private/<module>, visible to that module's sources alone. No file moves: headers stay
# where they are edited.
function(glint_stage_headers target name)
  if(EXISTS ${PROJECT_SOURCE_DIR}/include/glint/${name})
    set(public ${CMAKE_BINARY_DIR}/include/${name})
    file(MAKE_DIRECTORY ${public}/glint)
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/glint/${name} ${public}/glint/${name} SYMBOLIC)
    # Installed, the headers are include/glint/<module>/ under the prefix (cmake/GlintInstall.cmake).
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${public}>
                                                $<INSTALL_INTERFACE:include>)
  endif()
  set(private ${CMAKE_BINARY_DIR}/private/${name})
  file(MAKE_DIRECTORY ${private})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${name} ${private}/${name} SYMBOLIC)
  target_include_directories(${target} PRIVATE ${private})
endfunction()

# glint_doctest(TARGET PREFIX): every doctest case of TARGET as its own ctest test, named
# PREFIX + the case's name, run in the build folder; TARGET is listed for the test that holds
# case names to what ctest can pass back (tests/doctest_case_names.sh: a ';' in a name splits
# it, and the case then runs nothing and passes).
function(glint_doctest target prefix)
  doctest_discover_tests(${target} TEST_PREFIX "${prefix}" WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_property(GLOBAL APPEND PROPERTY GLINT_DOCTEST_TARGETS ${target})
endfunction()

# glint_module(NAME DEPS ...): the static library glint_NAME from src/NAME/*.cpp, public
# headers include/glint/NAME, linking exactly DEPS (other glint_ modules and external
# libraries); and the test executable test_NAME from tests/NAME/*.cpp, which sees what
# glint_NAME exports. The declared graph is written to build/module_graph.txt, which
# tools/check_module_graph.py compares with the sources' includes and docs/architecture.md.
function(glint_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(glint_${name} STATIC ${sources})
  glint_stage_headers(glint_${name} ${name})
  target_link_libraries(glint_${name} PUBLIC ${M_DEPS})
  list(JOIN M_DEPS " " deps)
  set_property(GLOBAL APPEND PROPERTY GLINT_MODULE_GRAPH "${name}: ${deps}")
  file(GLOB tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${name}/*.cpp)
  add_executable(test_${name} ${tests} ${PROJECT_SOURCE_DIR}/tests/doctest_main.cpp)
  set_target_properties(test_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_link_libraries(test_${name} PRIVATE glint_${name} doctest::doctest glint_large_pages)
  target_compile_definitions(test_${name} PRIVATE
    GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLINT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  glint_doctest(test_${name} "${name}: ")
endfunction()

# The graph, in the data's order; each module depends only on modules before it. A module
# includes headers only of the modules it lists here (tools/check_module_graph.py holds it
# to that; the compiler already refuses any module it does not reach). Why each edge exists:
#  - image -> raster: load_texture returns a raster::Texture for the sampler.
#  - shading -> mesh: the shaders read a TriangleMesh's vertices and normals.
#  - scene -> mesh, curvature, highlight, raster, shading: a scene file carries those
#    modules' own option structs (SurfaceParams, CurvatureOptions, projector settings, the
#    pipeline's state, materials), read and validated in one place.
glint_module(core      DEPS glm::glm Threads::Threads nlohmann_json::nlohmann_json)
glint_module(mesh      DEPS glint_core CGAL::CGAL Eigen3::Eigen glm::glm)
glint_module(curvature DEPS glint_core glint_mesh CGAL::CGAL Eigen3::Eigen glm::glm
                            nlohmann_json::nlohmann_json)
# -O3 for the curvature module alone: Eigen's 3x3 eigensolver and the ball walk run 9 % faster
# (glint curvature on the 51k-face torus, 0.046 -> 0.042 s); its CSVs are bit-identical.
target_compile_options(glint_curvature PRIVATE $<$<CONFIG:Release>:-O3>)
glint_module(highlight DEPS glint_core glint_mesh glint_curvature Eigen3::Eigen glm::glm
                            nlohmann_json::nlohmann_json)
glint_module(raster    DEPS glint_core glm::glm)
# EXR through OpenEXR's C core alone (src/image/exr_io.cpp says why not the C++ library).
glint_module(image     DEPS glint_core glint_raster OpenEXR::OpenEXRCore PNG::PNG ${CMAKE_DL_LIBS})
# The OpenImageIO module: a shared library the image module loads with dlopen when it meets
# a format other than EXR and PNG (src/image/oiio_module.h), so that no other run maps
# OpenImageIO's ~250 libraries. It lands beside build/glint, where the loader looks first;
# GLINT_OIIO_MODULE_DIR is where programs elsewhere (build/tests) find it.
target_compile_definitions(glint_image PRIVATE GLINT_OIIO_MODULE_DIR="${CMAKE_BINARY_DIR}")
if(TARGET OpenImageIO::OpenImageIO)
  add_library(glint_oiio MODULE ${PROJECT_SOURCE_DIR}/src/oiio/glint_oiio.cpp)
  set_target_properties(glint_oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                                              CXX_VISIBILITY_PRESET hidden)
  target_include_directories(glint_oiio PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(glint_oiio PRIVATE OpenImageIO::OpenImageIO)
  add_dependencies(glint_image glint_oiio)
else()
  message(STATUS "OpenImageIO not found: glint reads EXR and PNG only (no glint_oiio module)")
endif()
glint_module(shading   DEPS glint_core glint_mesh glint_raster glm::glm)
glint_module(scene     DEPS glint_core glint_mesh glint_curvature glint_highlight glint_raster
                            glint_shading glm::glm nlohmann_json::nlohmann_json)
# The folder a scene's "$GLINT_MESH_DIR/" names when the environment does not set it.
set_property(SOURCE ${PROJECT_SOURCE_DIR}/src/scene/load_scene.cpp APPEND PROPERTY
  COMPILE_DEFINITIONS GLINT_DEFAULT_MESH_DIR="${GLINT_MESH_DIR}")
glint_module(render    DEPS glint_core glint_mesh glint_curvature glint_highlight glint_raster
                            glint_shading glint_image glint_scene glm::glm)
glint_module(diff      DEPS glint_core glint_image nlohmann_json::nlohmann_json)
# -O3 for FLIP's tile pipeline alone: its convolutions' loops over a row's pixels vectorise.
# Each pixel's sum keeps its order of taps (no FMA, no reassociation), so the maps are
# bit-identical to -O2's (docs/flip.md, "Cost").
set_property(SOURCE ${PROJECT_SOURCE_DIR}/src/diff/flip.cpp APPEND PROPERTY COMPILE_OPTIONS
  $<$<CONFIG:Release>:-O3>)
glint_module(golden    DEPS glint_core glint_curvature glint_highlight glint_image glint_scene
                            glint_render glint_diff nlohmann_json::nlohmann_json libmd::libmd)
# The port kit (include/glint/port): what every GPU port and `glint render --dump` share --
# the frame source with its hook for a port's point search, the dump schema's writer, the
# port command line and its driver, the port's own projectors (eqs. 7-9).
glint_module(port      DEPS glint_core glint_mesh glint_curvature glint_highlight glint_image
                            glint_scene glint_render glm::glm nlohmann_json::nlohmann_json)
# Test programs that make and inspect image files with OpenEXR and libpng directly
# (tests/support/image_files.h), independently of the image module they test.
foreach(t test_image test_diff)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${t} PRIVATE OpenEXR::OpenEXR)
endforeach()
target_include_directories(test_image PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the readers' detail
target_include_directories(test_mesh PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the readers' detail


# The command line uses every module; its own headers are src/cli/*.h ("cli/args.h").
file(GLOB cli_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(glint ${cli_sources})
glint_stage_headers(glint cli)
target_link_libraries(glint PRIVATE glint_large_pages glint_core glint_mesh glint_curvature
  glint_raster glint_image glint_shading glint_highlight glint_scene glint_render glint_diff
  glint_golden glint_port)
# glint --version (src/cli/version.cpp): the commit, looked up at every build and rewritten only
# when it changed; GLINT_COMMIT names it where the source is no git checkout (a tarball).
set(GLINT_COMMIT "" CACHE STRING "the commit glint --version names (default: git's)")
add_custom_target(glint_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DCOMMIT=${GLINT_COMMIT}
          -DOUT=${CMAKE_BINARY_DIR}/version/glint_commit.h -P ${PROJECT_SOURCE_DIR}/cmake/GlintCommit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/version/glint_commit.h)
add_dependencies(glint glint_commit)
target_include_directories(glint PRIVATE ${CMAKE_BINARY_DIR}/version)
set_property(SOURCE ${PROJECT_SOURCE_DIR}/src/cli/version.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  GLINT_VERSION="${PROJECT_VERSION}" GLINT_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  GLINT_OIIO_VERSION="${OpenImageIO_VERSION}")
# The C++ runtime inside the executable: loading libstdc++.so and binding its ~5,000
# relocations was most of what remained of `glint --help` (1.9 of 2.4 million instructions,
# README "Start-up"). Safe beside the OpenImageIO module, which brings libstdc++.so, because
# nothing of C++ crosses that boundary (src/image/oiio_module.h). Not under the sanitizers,
# whose runtimes expect the shared one.
if(NOT GLINT_SANITIZE AND NOT GLINT_FUZZ)
  target_link_options(glint PRIVATE -static-libstdc++ -static-libgcc)
endif()

# The ports (ports/<name>: clients of the library, held against the goldens in ctest; what a
# port's build is: cmake/GlintPort.cmake), then the studies and benchmarks outside the default
# test run (studies/).
include(cmake/GlintPort.cmake)
add_subdirectory(ports/gl)
add_subdirectory(ports/vk)
add_subdirectory(studies)

get_property(graph GLOBAL PROPERTY GLINT_MODULE_GRAPH)
list(JOIN graph "\n" graph)
file(WRITE ${CMAKE_BINARY_DIR}/module_graph.txt "${graph}\n")

# cmake --install, the CMake package (glintConfig.cmake), pkg-config and cpack -G DEB.
include(cmake/GlintInstall.cmake)

enable_testing()
# Command-line tests (exit codes, messages), golden checks and the graph's checks.
add_subdirectory(tests)
