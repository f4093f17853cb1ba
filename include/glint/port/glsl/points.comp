#version 450
// ports/vk/shaders/points.comp -- the maximum specular points' per-triangle solve, one
// triangle per invocation (include/glint/port/glsl/point_search.glsl, the GL port's too), the
// GL port's uniforms as push constants.
#extension GL_GOOGLE_include_directive : require
#include "point_search.glsl"
layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) readonly buffer Positions { vec4 position[]; };
layout(set = 0, binding = 1, std430) readonly buffer Normals { vec4 normal[]; };
layout(set = 0, binding = 2, std430) readonly buffer Triangles { ivec4 triangle[]; };
// Per triangle: alpha, beta, relative residual, 1 when it is a candidate (else 0).
layout(set = 0, binding = 3, std430) writeonly buffer Results { vec4 result[]; };
layout(push_constant, std430) uniform Search {
  vec4 light_vector;  // xyz; w = 1: a position, 0: the direction towards the light
  vec4 eye_vector;    // xyz; w = 1 (orthographic): the direction towards the eye, 0: its position
  vec4 limits;        // eps, max_relative_residual, rank_threshold
  int triangle_count;
};
void main() {
  int t = int(gl_GlobalInvocationID.x);
  if (t >= triangle_count) return;
  vec3 x[3], n[3];
  for (int k = 0; k < 3; ++k) {
    x[k] = position[triangle[t][k]].xyz;
    n[k] = normal[triangle[t][k]].xyz;
  }
  result[t] = point_candidate(x, n, light_vector.w != 0.0, light_vector.xyz,
                              eye_vector.w != 0.0, eye_vector.xyz, limits.x, limits.y, limits.z);
}
