#version 450
// include/glint/port/glsl/cartoon.frag -- per-pixel cartoon shading.
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "lighting.glsl"
layout(location = 0) in vec3 position_world;
layout(location = 1) in vec3 normal_world;
layout(location = 0) out vec4 colour;
void main() { colour = vec4(cartoon(position_world, unit(normal_world)), 1.0); }
