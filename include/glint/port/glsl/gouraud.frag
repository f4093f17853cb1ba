#version 450
// include/glint/port/glsl/gouraud.frag -- the interpolated vertex colour.
#ifdef FAULT_GOURAUD_NOPERSPECTIVE
layout(location = 0) noperspective in vec3 vertex_colour;
#else
layout(location = 0) in vec3 vertex_colour;
#endif
layout(location = 0) out vec4 colour;
void main() { colour = vec4(vertex_colour, 1.0); }
