#version 450
// ports/vk/shaders/highlight.vert -- the highlight pass (docs/method.md §6, eq. 9), one draw
// per projector over its kept triangles: u = 0.5 + 0.5 q.x / q.w, v = 0.5 - 0.5 q.y / q.w with
// q = projector_clip_from_object x (the texture's top row at the projector's +up),
// interpolated perspective-correctly. Vulkan's texture coordinate (0, 0) is the first texel
// in memory, the texture's top row as uploaded: no flip of v for Vulkan.
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "clip.glsl"
#include "projector.glsl"
layout(location = 0) in vec3 position_object;
layout(location = 0) out vec2 uv;
void main() {
  vec4 q = projector_clip_from_object * vec4(position_object, 1.0);
  uv = vec2(0.5 + 0.5 * q.x / q.w, 0.5 - 0.5 * q.y / q.w);
  gl_Position = clip_position(position_object);
}
