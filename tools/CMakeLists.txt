# tools/: programs outside the default test run (benchmarks against llvmpipe, studies).

# frame_bench: the base pass of a procedural scene, timed, without writing images
# (tools/perf/frame_bench.cpp). Linked with --as-needed so that it carries no OpenImageIO
# at run time, for valgrind.
add_executable(frame_bench perf/frame_bench.cpp)
target_link_libraries(frame_bench PRIVATE glint_render glint_scene glint_shading glint_raster
  glint_mesh glint_core)
target_link_options(frame_bench PRIVATE -Wl,--as-needed)
set_target_properties(frame_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

# scene_coverage: which features of the scene format the goldens judge (docs/porting.md, "What
# the goldens cover"; ctest "golden: scene coverage"). build/tools/scene_coverage.
add_executable(scene_coverage coverage/scene_coverage.cpp)
target_link_libraries(scene_coverage PRIVATE glint_scene glint_core nlohmann_json::nlohmann_json)
set_target_properties(scene_coverage PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

# port_study: a port's error by kind of pixel (silhouette, texture border, interior), for
# tools/port_study.sh and docs/porting.md. build/tools/port_study.
add_executable(port_study glint_gl/port_study.cpp)
set_target_properties(port_study PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
target_link_libraries(port_study PRIVATE glint_image glint_core nlohmann_json::nlohmann_json)

# llvmpipe_bench needs EGL and desktop OpenGL (Debian: libegl-dev, libgl-dev, libegl-mesa0,
# libgl1-mesa-dri). Without them the target is skipped with a message: the default build
# never fails because of an optional benchmark's system libraries.
find_package(OpenGL COMPONENTS OpenGL EGL)
if(NOT TARGET OpenGL::OpenGL OR NOT TARGET OpenGL::EGL)
  message(STATUS "tools: EGL/OpenGL not found, skipping llvmpipe_bench "
                 "(install libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri)")
  return()
endif()
add_executable(llvmpipe_bench
  llvmpipe_bench/main.cpp
  llvmpipe_bench/headless_gl.cpp
  llvmpipe_bench/blinn_phong_pass.cpp
  llvmpipe_bench/workload_scene.cpp)
# build/tools/llvmpipe_bench, beside nothing of glint's own.
set_target_properties(llvmpipe_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
target_include_directories(llvmpipe_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Core-profile entry points are exported by GLVND's libOpenGL, so prototypes suffice.
target_compile_definitions(llvmpipe_bench PRIVATE GL_GLEXT_PROTOTYPES)
target_link_libraries(llvmpipe_bench PRIVATE glint_scene glint_mesh glint_image glint_core
  OpenGL::OpenGL OpenGL::EGL nlohmann_json::nlohmann_json glm::glm)

# glint-gl: the GLSL port (OpenGL 4.5 core over EGL; docs/porting.md). It shares scene
# loading, the prepared scene and each frame's projectors with glint (glint_render) and draws
# everything itself: build/glint-gl. Each port bug the goldens must catch is built in as a
# fault executable of its own, build/faults/glint-gl-<fault> (a compile definition, no run-time
# hook), the way tests/golden/fault builds glint with one.
# What no fault changes is compiled once.
add_library(glint_gl_common OBJECT glint_gl/main.cpp glint_gl/egl_context.cpp glint_gl/gpu_points.cpp)
function(glint_gl_target target)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE GL_GLEXT_PROTOTYPES ${ARGN})
  target_link_libraries(${target} PRIVATE glint_render glint_scene glint_image glint_core
    OpenGL::OpenGL OpenGL::EGL nlohmann_json::nlohmann_json glm::glm)
endfunction()
glint_gl_target(glint_gl_common)
function(glint_gl_executable name)
  add_executable(${name} glint_gl/port_renderer.cpp glint_gl/port_projector.cpp)
  glint_gl_target(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE glint_gl_common glint_large_pages)
endfunction()
glint_gl_executable(glint-gl)
set_target_properties(glint-gl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(GLINT_GL_FAULTS half_pixel depth_range texel_centre noperspective v_not_flipped
  swap_frame half_width pass_order)
foreach(fault ${GLINT_GL_FAULTS})
  string(TOUPPER ${fault} upper)
  glint_gl_executable(glint-gl-${fault} GLINT_GL_FAULT_${upper})
  set_target_properties(glint-gl-${fault} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/faults)
endforeach()
set(GLINT_GL_FAULTS ${GLINT_GL_FAULTS} PARENT_SCOPE)
