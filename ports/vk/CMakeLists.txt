# ports/vk: glint-vk, the Vulkan 1.3 port (headless, SPIR-V; docs/porting.md), a client of the
# library like build/glint. Its shaders (the kit's include/glint/port/glsl, and its own
# shaders/resolve.comp) are compiled to SPIR-V by glslc at build time and linked in as words
# (spirv.cpp). Each Vulkan-specific port bug the goldens or the validation layer must catch is
# built as an executable of its own, build/faults/glint-vk-<fault> (glint_port_builds,
# cmake/GlintPort.cmake).
#
# Needs the Vulkan loader and headers and glslc (Debian: libvulkan-dev glslc; at run time
# mesa-vulkan-drivers for lavapipe and vulkan-validationlayers for the tests). Without them
# nothing here is built, and tests/cli/port_vk.cmake registers the port's tests as skipped, by
# name, with the reason: the rest of the build and of the suite is unaffected.
glint_client(vk DEPS glint_port glint_render glint_scene glint_highlight glint_mesh glint_image
  glint_raster glint_shading glint_core Vulkan::Vulkan glm::glm)

# The Vulkan-specific port bugs (docs/porting.md, "Vulkan: the port author's checklist"),
# named here so that tests/cli/port_vk.cmake registers one test each, built or not.
set(GLINT_VK_FAULTS y_flip_twice viewport_origin depth_range front_face missing_barrier
  barrier_stage object_leak write_mask straight_alpha mat3_packing srgb_texture)
set(GLINT_VK_FAULTS ${GLINT_VK_FAULTS} PARENT_SCOPE)
find_package(Vulkan COMPONENTS glslc)
set(missing "")
if(NOT Vulkan_FOUND)
  set(missing "no Vulkan loader or headers (install libvulkan-dev)")
elseif(NOT TARGET Vulkan::glslc)
  set(missing "no glslc to compile the shaders to SPIR-V (install glslc)")
endif()
if(missing)
  message(STATUS "ports/vk: ${missing}: glint-vk is not built")
  set(GLINT_VK_MISSING "${missing}" PARENT_SCOPE)
  return()
endif()

# SPIR-V 1.6 for Vulkan 1.3, as a braced list of words (-mfmt=c) that spirv.cpp includes.
# No -O: the SPIR-V says what the GLSL says, and the driver's compiler optimises it.
set(spv_dir ${CMAKE_CURRENT_BINARY_DIR}/spirv)
file(MAKE_DIRECTORY ${spv_dir})
# The stages are the GLSL both ports compile (include/glint/port/glsl, with what they include),
# but for the resolve, a compute pass of glint-vk's own (shaders/resolve.comp).
set(shared_glsl ${PROJECT_SOURCE_DIR}/include/glint/port/glsl)
file(GLOB shader_includes CONFIGURE_DEPENDS ${shared_glsl}/*.glsl)
set(spv_outputs "")
foreach(source surface.vert phong.frag cartoon.frag gouraud.vert gouraud.frag highlight.vert
        highlight.frag points.comp ${CMAKE_CURRENT_SOURCE_DIR}/shaders/resolve.comp)
  get_filename_component(s ${source} NAME)
  get_filename_component(source ${source} ABSOLUTE BASE_DIR ${shared_glsl})
  add_custom_command(
    OUTPUT ${spv_dir}/${s}.spv.inc
    COMMAND Vulkan::glslc --target-env=vulkan1.3 -Werror -mfmt=c -I ${shared_glsl}
            -o ${spv_dir}/${s}.spv.inc ${source}
    DEPENDS ${source} ${shader_includes}
    COMMENT "glslc ${s}"
    VERBATIM)
  list(APPEND spv_outputs ${spv_dir}/${s}.spv.inc)
endforeach()
add_custom_target(glint_vk_spirv DEPENDS ${spv_outputs})

# What every glint-vk translation unit (and tests/vk's, on the SPIR-V) compiles with: the ports' folder, the SPIR-V words, and
# one warning off: Vulkan's idiom `VkXxxCreateInfo info{VK_STRUCTURE_TYPE_...};` names sType
# and zeroes the rest on purpose; -Wextra would flag every one.
add_library(glint_vk_build INTERFACE)
add_dependencies(glint_vk_build glint_vk_spirv)
target_include_directories(glint_vk_build INTERFACE ${PROJECT_SOURCE_DIR}/ports ${spv_dir})
target_compile_options(glint_vk_build INTERFACE -Wno-missing-field-initializers)
# The port, then a build per fault of vk_renderer.cpp (cmake/GlintPort.cmake).
glint_port_builds(vk RENDERER vk_renderer.cpp LINK glint_vk_build FAULTS ${GLINT_VK_FAULTS}
                  COMMON main.cpp vk_context.cpp vk_memory.cpp spirv.cpp vk_points.cpp vk_sync.cpp)
