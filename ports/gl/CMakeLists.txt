# ports/gl: glint-gl, the GLSL port (OpenGL 4.5 core over EGL; docs/porting.md), a client of
# the library like build/glint: it declares what it includes (glint_client, top-level
# CMakeLists.txt; tools/check_module_graph.py holds it to that). Each port bug the goldens
# must catch is built in as a fault executable of its own, build/faults/glint-gl-<fault> (a
# compile definition, no run-time hook), the way tests/golden/fault builds glint with one.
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
# Correct-port variants (gl/shaders.h, docs/porting.md "Margins"): the port as real GPUs may
# compute it within their specs, build/variants/glint-gl-<variant>, each a compile definition
# GLINT_GL_VARIANT_<NAME>. snap4 is measured, not required to pass (Vulkan's minimum of 4
# sub-pixel bits moves silhouettes by up to 1/32 pixel; glint snaps to 8).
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

# Faults of the port kit's own computation (src/port/projector.cpp, eqs. 7-8): the fault
# executable links the kit's projector compiled with GLINT_PORT_FAULT_<NAME> as an object of
# its own, which the linker takes in place of the archive's (the same symbols, defined first).
set(GLINT_PORT_KIT_FAULTS swap_frame half_width rotation_sign)

# What no fault changes is compiled once.
add_library(glint_gl_common OBJECT main.cpp gpu_points.cpp)
function(glint_gl_target target)
  target_compile_definitions(${target} PRIVATE ${ARGN})
  target_link_libraries(${target} PRIVATE glint_gl_kit ${GLINT_CLIENT_DEPS})
endfunction()
glint_gl_target(glint_gl_common)
# One executable: the port (switch "") or one fault or variant build (switch FAULT_<NAME> or
# VARIANT_<NAME>), which is GLINT_GL_<switch> to the host code and GLINT_GL_GLSL_SWITCH to the
# GLSL: port_renderer.cpp gives every stage "#define <switch>", and the stages that do not
# test it ignore it, so that no list of the GLSL's switches is kept anywhere but here.
function(glint_gl_executable name switch)
  add_executable(${name} port_renderer.cpp)
  if(switch)
    glint_gl_target(${name} GLINT_GL_${switch} GLINT_GL_GLSL_SWITCH="${switch}")
  else()
    glint_gl_target(${name})
  endif()
  target_link_libraries(${name} PRIVATE glint_gl_common glint_large_pages)
endfunction()
glint_gl_executable(glint-gl "")
set_target_properties(glint-gl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
foreach(fault ${GLINT_GL_FAULTS})
  string(TOUPPER ${fault} upper)
  glint_gl_executable(glint-gl-${fault} FAULT_${upper})
  set_target_properties(glint-gl-${fault} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/faults)
  if(fault IN_LIST GLINT_PORT_KIT_FAULTS)
    add_library(glint_port_projector_${fault} OBJECT ${PROJECT_SOURCE_DIR}/src/port/projector.cpp)
    target_compile_definitions(glint_port_projector_${fault} PRIVATE GLINT_PORT_FAULT_${upper})
    target_link_libraries(glint_port_projector_${fault} PRIVATE glint_port)
    target_sources(glint-gl-${fault} PRIVATE $<TARGET_OBJECTS:glint_port_projector_${fault}>)
  endif()
endforeach()
foreach(variant ${GLINT_GL_VARIANTS})
  string(TOUPPER ${variant} upper)
  glint_gl_executable(glint-gl-variant-${variant} VARIANT_${upper})
  set_target_properties(glint-gl-variant-${variant} PROPERTIES
    OUTPUT_NAME glint-gl-${variant} RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/variants)
endforeach()
