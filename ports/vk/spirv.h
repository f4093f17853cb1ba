// ports/vk/spirv.h -- the Vulkan port's shaders (include/glint/port/glsl, both ports'; shaders/
// resolve.comp, its own), compiled to SPIR-V 1.6 for Vulkan 1.3 by glslc at build time and
// linked into the program as words: nothing is read or compiled at run time.
#pragma once

#include <cstdint>
#include <span>

namespace glint_vk {

enum class Shader {
  kSurfaceVert,    // surface.vert: Phong's and cartoon's vertex stage
  kPhongFrag,      // phong.frag
  kCartoonFrag,    // cartoon.frag
  kGouraudVert,    // gouraud.vert: Blinn-Phong per vertex
  kGouraudFrag,    // gouraud.frag
  kHighlightVert,  // highlight.vert: eq. 9's texture coordinates
  kHighlightFrag,  // highlight.frag
  kResolveComp,    // resolve.comp: the box resolve into the read-back buffer
  kPointsComp,     // points.comp: the per-triangle point search
};
inline constexpr Shader kAllShaders[] = {
    Shader::kSurfaceVert,   Shader::kPhongFrag,   Shader::kCartoonFrag,
    Shader::kGouraudVert,   Shader::kGouraudFrag, Shader::kHighlightVert,
    Shader::kHighlightFrag, Shader::kResolveComp, Shader::kPointsComp};

std::span<const uint32_t> spirv(Shader shader);
const char* shader_file(Shader shader);  // "phong.frag"

}  // namespace glint_vk
