# ports/gl: glint-gl, the GLSL port (OpenGL 4.5 core over EGL; docs/porting.md), a client of
# the library like build/glint: it declares what it includes (glint_client;
# tools/check_module_graph.py holds it to that) and is built with its fault and variant
# executables (glint_port_builds; both in cmake/GlintPort.cmake).
#
# Needs EGL and desktop OpenGL (Debian: libegl-dev, libgl-dev, libegl-mesa0, libgl1-mesa-dri).
# Without them nothing here is built, and tests/cli/port.cmake registers the port's tests as
# skipped, by name, with the reason: the rest of the build and of the suite is unaffected.
glint_client(gl DEPS glint_port glint_render glint_scene glint_highlight glint_mesh glint_image
  glint_raster glint_shading glint_core OpenGL::OpenGL OpenGL::EGL glm::glm)
set(GLINT_GL_FAULTS half_pixel depth_range texel_centre noperspective v_not_flipped
  swap_frame half_width pass_order
  # issue 24's classes: controls, blends, resolve, camera kinds, lights, shading models,
  # texture sampling, precision of targets
  rotation_sign intensity_ignored add_as_over resolve_first_sample ortho_view_negated
  light_colour_ignored gouraud_noperspective filter_nearest target_rgba8)
set(GLINT_GL_FAULTS ${GLINT_GL_FAULTS} PARENT_SCOPE)  # tests/cli/port.cmake: one test each
# Correct-port variants (gl/shaders.h, docs/porting.md "Margins"). snap4 is measured, not
# required to pass (Vulkan's minimum of 4 sub-pixel bits moves silhouettes by up to 1/32 pixel;
# glint snaps to 8).
set(GLINT_GL_VARIANTS filter8 half_target spec_precision fma snap4)
set(GLINT_GL_VARIANTS ${GLINT_GL_VARIANTS} PARENT_SCOPE)
find_package(OpenGL COMPONENTS OpenGL EGL)
if(NOT TARGET OpenGL::OpenGL OR NOT TARGET OpenGL::EGL)
  set(missing "no EGL/OpenGL at configure time (install libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri)")
  message(STATUS "ports/gl: ${missing}: glint-gl and llvmpipe_bench are not built")
  set(GLINT_GL_MISSING "${missing}" PARENT_SCOPE)
  return()
endif()

# What a GL program needs, shared with the llvmpipe benchmark peer (studies/llvmpipe_bench):
# the headless context and the one program-building helper. Core-profile entry points are
# exported by GLVND's libOpenGL, so prototypes suffice.
add_library(glint_gl_kit STATIC egl_context.cpp program.cpp mesh_buffers.cpp)
target_include_directories(glint_gl_kit PUBLIC ${PROJECT_SOURCE_DIR}/ports)
# The GLSL both ports compile (include/glint/port/glsl: the stages and what they include), every
# file as a string in gl/glsl_library.h, by name, remade when a file there changes.
file(GLOB shared_glsl CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/glint/port/glsl/*)
set(GLINT_GLSL_FILES "")
foreach(path ${shared_glsl})
  get_filename_component(name ${path} NAME)
  file(READ ${path} text)
  string(APPEND GLINT_GLSL_FILES "    {\"${name}\", R\"glsl(${text})glsl\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
endforeach()
configure_file(glsl_library.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/gl/glsl_library.h @ONLY)
target_include_directories(glint_gl_kit PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(glint_gl_kit PUBLIC GL_GLEXT_PROTOTYPES)
target_link_libraries(glint_gl_kit PUBLIC glint_port OpenGL::OpenGL OpenGL::EGL)

# The port, then a build per fault and per variant of port_renderer.cpp, which gives every
# GLSL stage "#define <switch>" (GLINT_PORT_SWITCH); the stages that do not test it ignore it.
glint_port_builds(gl RENDERER port_renderer.cpp COMMON main.cpp gpu_points.cpp LINK glint_gl_kit
                  FAULTS ${GLINT_GL_FAULTS} VARIANTS ${GLINT_GL_VARIANTS})
