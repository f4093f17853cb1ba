// ports/vk/push_constants.h -- the C++ side of the Vulkan port's push-constant blocks, byte for
// byte (std430): the highlight draw's (shaders/projector.glsl) and the resolve's. The frame's
// uniform block and the point search's are the port kit's (port/frame_uniforms.h,
// port/device_data.h). ctest "vk: uniform layouts" reads every member's Offset decoration out
// of the compiled SPIR-V and compares it with offsetof here.
#pragma once

#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace glint_vk {

// Push constants of one highlight draw (vertex and fragment stages).
struct ProjectorPush {
  glm::mat4 projector_clip_from_object{1.0f};
  glm::vec4 tint{1.0f};  // rgb; alpha unused (1)
};
static_assert(sizeof(ProjectorPush) == 80);

// Push constants of the resolve (compute).
struct ResolvePush {
  int32_t width = 0, height = 0, factor = 1, pad = 0;
};

}  // namespace glint_vk
