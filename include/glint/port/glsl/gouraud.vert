#version 450
// ports/vk/shaders/gouraud.vert -- Blinn-Phong per vertex; the colour is interpolated.
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "clip.glsl"
#include "lighting.glsl"
layout(location = 0) in vec3 position_object;
layout(location = 1) in vec3 normal_object;
layout(location = 0) out vec3 vertex_colour;
void main() {
  vec3 p = (world_from_object * vec4(position_object, 1.0)).xyz;
  vertex_colour = blinn_phong(p, normalize(normal_from_object * normal_object));
  gl_Position = clip_position(position_object);
}
