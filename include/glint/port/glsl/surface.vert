#version 450
// include/glint/port/glsl/surface.vert -- Phong's and cartoon's vertex stage: world position
// and world normal (not renormalised after interpolation; the fragment stage normalises),
// interpolated perspective-correctly.
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "clip.glsl"
layout(location = 0) in vec3 position_object;
layout(location = 1) in vec3 normal_object;
layout(location = 0) out vec3 position_world;
layout(location = 1) out vec3 normal_world;
void main() {
  position_world = transform(world_from_object, position_object).xyz;
  normal_world = normal_from_object * normal_object;
  gl_Position = clip_position(position_object);
}
