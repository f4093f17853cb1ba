#version 450
// ports/vk/shaders/gouraud.frag -- the interpolated vertex colour.
layout(location = 0) in vec3 vertex_colour;
layout(location = 0) out vec4 colour;
void main() { colour = vec4(vertex_colour, 1.0); }
