// glint/port/frame_uniforms.h -- the frame's uniform block of every port's surface stages, byte
// for byte (std140; its GLSL side is include/glint/port/glsl/frame.glsl, which both ports
// compile: glint-gl binds it as uniform buffer 0, glint-vk as set 0, binding 0), and the one
// function that fills it from the frame, so that the two ports light a frame from the same
// numbers.
//
// std140 is where ports go wrong: every element of an array of scalars or vec3s takes 16
// bytes, a mat3 takes three 16-byte columns (48 bytes, not glm::mat3's 36), a vec3 is aligned
// to 16 but a following scalar fills its fourth word. The structs below spell out each pad;
// the static_asserts pin the offsets, and ctest "vk: uniform layouts" reads every member's
// Offset decoration out of glint-vk's SPIR-V and compares it with offsetof here, so that the
// two cannot drift apart.
//
// Conventions: float32, as the shaders compute; matrices column-major, as GLSL's; world space
// for the lights and the eye (the surface stages light in world space), the host set-up in
// double (render/frame_inputs.h) rounded to float once.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "glint/render/frame_inputs.h"
#include "glint/scene/scene.h"

namespace glint::port {

inline constexpr int kMaxLights = 16;         // frame.glsl's kMaxLights
inline constexpr int kMaxRampThresholds = 8;  // kMaxRamp; the levels are one more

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

struct FrameUniforms {
  glm::mat4 clip_from_object{1.0f};  // column-major, as GLSL's mat4
  glm::mat4 world_from_object{1.0f};
  glm::vec4 normal_from_object[3] = {};  // mat3: columns, each padded to a vec4
  int32_t light_count = 0;
  int32_t pad0[3] = {};
  Std140Int light_point[kMaxLights];  // 1: light_vector is a position; 0: it is L
  Std140Vec3 light_vector[kMaxLights];
  Std140Vec3 light_color[kMaxLights];
  int32_t orthographic = 0;  // 1: V is the constant to_eye
  int32_t pad1[3] = {};
  glm::vec3 eye_world{0.0f};
  float pad2 = 0;
  glm::vec3 to_eye{0.0f};
  float pad3 = 0;
  glm::vec3 albedo{0.0f};
  float k_a = 0;  // in albedo's fourth word
  float k_d = 0, k_s = 0, shininess = 0;
  int32_t ramp_count = 0;  // thresholds; the levels are ramp_count + 1
  Std140Float ramp_threshold[kMaxRampThresholds];
  Std140Float ramp_level[kMaxRampThresholds + 1];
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

// The block for frame `in` of `scene` (its material; at most kMaxLights lights and
// kMaxRampThresholds thresholds, which check_limits ensures): clip_from_object = the camera's
// clip_from_world times world_from_object, the normal matrix the inverse transpose of
// world_from_object's 3x3, each directional light's L normalised, the ramp's levels past its
// own padded with 1.
FrameUniforms frame_uniforms(const scene::Scene& scene, const render::FrameInputs& in);

}  // namespace glint::port
