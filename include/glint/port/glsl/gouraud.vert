#version 450
// include/glint/port/glsl/gouraud.vert -- Blinn-Phong per vertex; the colour is interpolated
// (FAULT_GOURAUD_NOPERSPECTIVE, a glint-gl fault build: linearly in screen space).
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "clip.glsl"
#include "lighting.glsl"
layout(location = 0) in vec3 position_object;
layout(location = 1) in vec3 normal_object;
#ifdef FAULT_GOURAUD_NOPERSPECTIVE
layout(location = 0) noperspective out vec3 vertex_colour;
#else
layout(location = 0) out vec3 vertex_colour;
#endif
void main() {
  vec3 p = transform(world_from_object, position_object).xyz;
  vertex_colour = blinn_phong(p, unit(normal_from_object * normal_object));
  gl_Position = clip_position(position_object);
}
