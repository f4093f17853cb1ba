# tools/: programs outside the default test run (benchmarks against llvmpipe, studies).

# frame_bench: the base pass of a procedural scene, timed, without writing images
# (tools/perf/frame_bench.cpp). Linked with --as-needed so that it carries no OpenImageIO
# at run time, for valgrind.
add_executable(frame_bench perf/frame_bench.cpp)
target_link_libraries(frame_bench PRIVATE glint_render glint_scene glint_shading glint_raster
  glint_mesh glint_core)
target_link_options(frame_bench PRIVATE -Wl,--as-needed)
set_target_properties(frame_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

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
