#version 450
// include/glint/port/glsl/points.comp -- the maximum specular points' per-triangle solve, one
// triangle per invocation (point_search.glsl), both ports' compute stage. Its parameters are
// port::SearchUniforms (port/device_data.h): glint-vk's push constants, glint-gl's uniform
// buffer 1 (std140 and std430 lay these four members out alike).
#extension GL_GOOGLE_include_directive : require
#include "point_search.glsl"
layout(local_size_x = 64) in;
#ifdef VULKAN
#define SEARCH_BUFFER(n) layout(set = 0, binding = n, std430)
layout(push_constant, std430) uniform Search {
#else
#define SEARCH_BUFFER(n) layout(binding = n, std430)
layout(binding = 1, std140) uniform Search {
#endif
  vec4 light_vector;  // xyz; w = 1: a position, 0: the direction towards the light
  vec4 eye_vector;    // xyz; w = 1 (orthographic): the direction towards the eye, 0: its position
  vec4 limits;        // eps, max_relative_residual, rank_threshold
  int triangle_count;
};
// The mesh as the port draws it (port/device_data.h, its vertex and index buffers): per vertex
// x, y, z and the render normal's x, y, z; per triangle its three vertex indices.
SEARCH_BUFFER(0) readonly buffer Vertices { float vertex[]; };
SEARCH_BUFFER(1) readonly buffer Indices { uint index[]; };
// Per triangle: alpha, beta, relative residual, 1 when it is a candidate (else 0).
SEARCH_BUFFER(2) writeonly buffer Results { vec4 result[]; };
void main() {
  int t = int(gl_GlobalInvocationID.x);
  if (t >= triangle_count) return;
  vec3 x[3], n[3];
  for (int k = 0; k < 3; ++k) {
    uint v = 6u * index[3 * t + k];
    x[k] = vec3(vertex[v], vertex[v + 1u], vertex[v + 2u]);
    n[k] = vec3(vertex[v + 3u], vertex[v + 4u], vertex[v + 5u]);
  }
  result[t] = point_candidate(x, n, light_vector.w != 0.0, light_vector.xyz,
                              eye_vector.w != 0.0, eye_vector.xyz, limits.x, limits.y, limits.z);
}
