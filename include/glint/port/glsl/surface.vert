#version 450
// ports/vk/shaders/surface.vert -- Phong's and cartoon's vertex stage: world position and
// world normal (not renormalised after interpolation; the fragment stage normalises),
// interpolated perspective-correctly.
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "clip.glsl"
layout(location = 0) in vec3 position_object;
layout(location = 1) in vec3 normal_object;
layout(location = 0) out vec3 position_world;
layout(location = 1) out vec3 normal_world;
void main() {
  position_world = (world_from_object * vec4(position_object, 1.0)).xyz;
  normal_world = normal_from_object * normal_object;
  gl_Position = clip_position(position_object);
}
