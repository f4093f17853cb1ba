#version 450
// include/glint/port/glsl/highlight.vert -- the highlight pass (docs/method.md §6, eq. 9), one
// draw per projector over its kept triangles: u = 0.5 + 0.5 q.x / q.w, v = 0.5 - 0.5 q.y / q.w
// with q = projector_clip_from_object x (the texture's top row at the projector's +up),
// interpolated perspective-correctly. Texture coordinate (0, 0) is the first texel in memory,
// the texture's top row as uploaded, in Vulkan and in GL: no flip of v for either.
// glint-gl's fault builds: FAULT_NOPERSPECTIVE (uv interpolated linearly in screen space),
// FAULT_V_NOT_FLIPPED (v = 0.5 + 0.5 q.y / q.w).
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "clip.glsl"
#include "projector.glsl"
layout(location = 0) in vec3 position_object;
#ifdef FAULT_NOPERSPECTIVE
layout(location = 0) noperspective out vec2 uv;
#else
layout(location = 0) out vec2 uv;
#endif
void main() {
  vec4 q = transform(projector_clip_from_object, position_object);
#ifdef FAULT_V_NOT_FLIPPED
  uv = vec2(0.5 + 0.5 * q.x / q.w, 0.5 + 0.5 * q.y / q.w);
#elif defined(VARIANT_FMA)
  uv = vec2(fma(0.5, q.x / q.w, 0.5), fma(-0.5, q.y / q.w, 0.5));
#else
  uv = vec2(0.5 + 0.5 * q.x / q.w, 0.5 - 0.5 * q.y / q.w);
#endif
  gl_Position = clip_position(position_object);
}
