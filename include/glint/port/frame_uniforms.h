// ports/vk/frame_uniforms.h -- the C++ side of the Vulkan port's shader interfaces, byte for
// byte: the frame's uniform block (std140, shaders/frame.glsl), the highlight draw's push
// constants (std430, shaders/projector.glsl), the resolve's and the point search's.
//
// std140 is where ports go wrong: every element of an array of scalars or vec3s takes 16
// bytes, a mat3 takes three 16-byte columns (48 bytes, not glm::mat3's 36), a vec3 is aligned
// to 16 but a following scalar fills its fourth word. The structs below spell out each pad;
// the static_asserts pin the offsets, and ctest "vk: uniform layouts" reads every member's
// Offset decoration out of the compiled SPIR-V and compares it with offsetof here, so that the
// two cannot drift apart.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace glint_vk {

inline constexpr int kMaxLights = 16;     // shaders/frame.glsl kMaxLights
inline constexpr int kMaxRampLevels = 8;  // thresholds; levels has one more (kMaxRamp)

struct alignas(16) Std140Int {
  int32_t value = 0;
  int32_t pad[3] = {};
};
struct alignas(16) Std140Float {
  float value = 0;
  float pad[3] = {};
};
struct alignas(16) Std140Vec3 {
  glm::vec3 value{0.0f};
  float pad = 0;
};

// Set 0, binding 0, every graphics stage.
struct FrameUniforms {
  glm::mat4 clip_from_object{1.0f};  // column-major, as GLSL's mat4
  glm::mat4 world_from_object{1.0f};
  glm::vec4 normal_from_object[3] = {};  // mat3: columns, each padded to a vec4
  int32_t light_count = 0;
  int32_t pad0[3] = {};
  Std140Int light_point[kMaxLights];
  Std140Vec3 light_vector[kMaxLights];
  Std140Vec3 light_color[kMaxLights];
  int32_t orthographic = 0;
  int32_t pad1[3] = {};
  glm::vec3 eye_world{0.0f};
  float pad2 = 0;
  glm::vec3 to_eye{0.0f};
  float pad3 = 0;
  glm::vec3 albedo{0.0f};
  float k_a = 0;  // in albedo's fourth word
  float k_d = 0, k_s = 0, shininess = 0;
  int32_t ramp_count = 0;
  Std140Float ramp_threshold[kMaxRampLevels];
  Std140Float ramp_level[kMaxRampLevels + 1];
  int32_t cartoon_specular = 0;
};
static_assert(offsetof(FrameUniforms, normal_from_object) == 128);
static_assert(offsetof(FrameUniforms, light_count) == 176);
static_assert(offsetof(FrameUniforms, light_point) == 192);
static_assert(offsetof(FrameUniforms, light_vector) == 448);
static_assert(offsetof(FrameUniforms, light_color) == 704);
static_assert(offsetof(FrameUniforms, orthographic) == 960);
static_assert(offsetof(FrameUniforms, eye_world) == 976);
static_assert(offsetof(FrameUniforms, to_eye) == 992);
static_assert(offsetof(FrameUniforms, albedo) == 1008);
static_assert(offsetof(FrameUniforms, k_a) == 1020);
static_assert(offsetof(FrameUniforms, ramp_count) == 1036);
static_assert(offsetof(FrameUniforms, ramp_threshold) == 1040);
static_assert(offsetof(FrameUniforms, ramp_level) == 1168);
static_assert(offsetof(FrameUniforms, cartoon_specular) == 1312);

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

// Push constants of the point search (compute).
struct SearchPush {
  glm::vec4 light_vector{0.0f};  // w = 1: a position
  glm::vec4 eye_vector{0.0f};    // w = 1: orthographic (a direction)
  glm::vec4 limits{0.0f};        // barycentric eps, max relative residual, rank threshold
  int32_t triangle_count = 0;
};

}  // namespace glint_vk
