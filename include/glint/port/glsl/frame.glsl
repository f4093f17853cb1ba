// include/glint/port/glsl/frame.glsl -- the frame's uniform block that every surface stage of
// both ports reads (std140; its C++ side is include/glint/port/frame_uniforms.h, checked
// member by member against glint-vk's SPIR-V by ctest "vk: uniform layouts"): glint-vk's set
// 0, binding 0 (VULKAN is defined when glslc compiles for Vulkan), glint-gl's uniform buffer
// binding 0. (Both ports resolve #include "NAME" from this folder: glslc for glint-vk, the
// program builder for glint-gl, ports/gl/program.h.)
//
// The block has no instance name, so its members read as plain names, and include/glint/port/
// glsl/lighting.glsl reads them.
// std140 gives every element of a scalar or vec3 array a 16-byte stride and a mat3 three
// 16-byte columns: the C++ side pads them (frame_uniforms.h).
const int kMaxLights = 16;
const int kMaxRamp = 8;
#ifdef VULKAN
layout(set = 0, binding = 0, std140) uniform Frame {
#else
layout(binding = 0, std140) uniform Frame {
#endif
  mat4 clip_from_object;
  mat4 world_from_object;
  mat3 normal_from_object;  // inverse transpose of world_from_object's 3x3
  int light_count;
  int light_point[kMaxLights];  // 1: `light_vector` is a position; 0: it is L
  vec3 light_vector[kMaxLights];
  vec3 light_color[kMaxLights];
  int orthographic;  // 1: V is the constant `to_eye`
  vec3 eye_world;
  vec3 to_eye;
  vec3 albedo;
  float k_a, k_d, k_s, shininess;
  int ramp_count;  // thresholds; levels has ramp_count + 1
  float ramp_threshold[kMaxRamp];
  float ramp_level[kMaxRamp + 1];
  int cartoon_specular;
};
