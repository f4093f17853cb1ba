// ports/vk/spirv.cpp -- the SPIR-V words glslc made (build/ports/vk/spirv/NAME.spv.inc, a
// braced list of 32-bit words: `glslc -mfmt=c`).
#include "vk/spirv.h"

#include <cstddef>
#include <iterator>

namespace glint_vk {
namespace {

// clang-format off
constexpr uint32_t kSurfaceVert[] =
#include "surface.vert.spv.inc"
;
constexpr uint32_t kPhongFrag[] =
#include "phong.frag.spv.inc"
;
constexpr uint32_t kCartoonFrag[] =
#include "cartoon.frag.spv.inc"
;
constexpr uint32_t kGouraudVert[] =
#include "gouraud.vert.spv.inc"
;
constexpr uint32_t kGouraudFrag[] =
#include "gouraud.frag.spv.inc"
;
constexpr uint32_t kHighlightVert[] =
#include "highlight.vert.spv.inc"
;
constexpr uint32_t kHighlightFrag[] =
#include "highlight.frag.spv.inc"
;
constexpr uint32_t kResolveComp[] =
#include "resolve.comp.spv.inc"
;
constexpr uint32_t kPointsComp[] =
#include "points.comp.spv.inc"
;
// clang-format on

struct Entry {
  const char* file;
  std::span<const uint32_t> words;
};
// In the order of enum Shader.
const Entry kShaders[] = {{"surface.vert", kSurfaceVert},     {"phong.frag", kPhongFrag},
                          {"cartoon.frag", kCartoonFrag},     {"gouraud.vert", kGouraudVert},
                          {"gouraud.frag", kGouraudFrag},     {"highlight.vert", kHighlightVert},
                          {"highlight.frag", kHighlightFrag}, {"resolve.comp", kResolveComp},
                          {"points.comp", kPointsComp}};
static_assert(std::size(kShaders) == std::size(kAllShaders));

}  // namespace

std::span<const uint32_t> spirv(Shader shader) { return kShaders[size_t(shader)].words; }
const char* shader_file(Shader shader) { return kShaders[size_t(shader)].file; }

}  // namespace glint_vk
