# tools/: programs outside the default test run (benchmarks against llvmpipe, studies).
#
# llvmpipe_bench needs EGL and desktop OpenGL (Debian: libegl-dev, libgl-dev, libegl-mesa0,
# libgl1-mesa-dri) and the mesh module. When either is missing the target is skipped with a
# message, so the default build never fails because of it.
find_package(OpenGL COMPONENTS OpenGL EGL)
if(NOT TARGET OpenGL::OpenGL OR NOT TARGET OpenGL::EGL)
  message(STATUS "tools: EGL/OpenGL not found, skipping llvmpipe_bench "
                 "(install libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri)")
elseif(NOT TARGET glint_mesh OR NOT TARGET glint_core)
  message(STATUS "tools: glint_mesh not built yet, skipping llvmpipe_bench")
else()
  add_executable(llvmpipe_bench
    llvmpipe_bench/main.cpp
    llvmpipe_bench/headless_gl.cpp
    llvmpipe_bench/blinn_phong_pass.cpp)
  # build/tools/llvmpipe_bench, beside nothing of glint's own.
  set_target_properties(llvmpipe_bench PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
  target_include_directories(llvmpipe_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Core-profile entry points are exported by GLVND's libOpenGL, so prototypes suffice.
  target_compile_definitions(llvmpipe_bench PRIVATE GL_GLEXT_PROTOTYPES)
  target_link_libraries(llvmpipe_bench PRIVATE glint_mesh glint_core OpenGL::OpenGL OpenGL::EGL
    OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json glm::glm)
endif()
