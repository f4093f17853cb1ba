#version 450
// ports/vk/shaders/points.comp -- the maximum specular points' per-triangle solve (docs/
// method.md §2, paper eqs. 4-6) in float32, one triangle per invocation: the halfway vector
// H_i at its three vertices, D_i = N_i - H_i (N_i the render normals), the 3x2 least-squares
// solve of alpha (D_0 - D_2) + beta (D_1 - D_2) = -D_2 by a column-pivoted QR (columns scaled
// so the larger is unit; rank test |R_11| > rank_threshold |R_00|), the residual test
// |A x - b| <= max_relative_residual max_i |D_i| and the barycentric test (eps). The GL
// port's compute shader (ports/gl/gpu_points.cpp), with push constants for its uniforms.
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
  result[t] = vec4(0.0);
  bool light_point = light_vector.w != 0.0, eye_orthographic = eye_vector.w != 0.0;
  float eps = limits.x, max_relative_residual = limits.y, rank_threshold = limits.z;
  vec3 d[3];
  float d_max = 0.0;
  for (int k = 0; k < 3; ++k) {
    int v = triangle[t][k];
    vec3 x = position[v].xyz;
    vec3 l = light_point ? normalize(light_vector.xyz - x) : normalize(light_vector.xyz);
    vec3 e = eye_orthographic ? normalize(eye_vector.xyz) : normalize(eye_vector.xyz - x);
    vec3 s = l + e;
    if (length(s) < 1e-6) return;  // H undefined: the light straight behind
    d[k] = normal[v].xyz - normalize(s);
    d_max = max(d_max, length(d[k]));
  }
  vec3 a0 = d[0] - d[2], a1 = d[1] - d[2], b = -d[2];
  float scale = max(length(a0), length(a1));
  if (!(scale > 1e-6)) return;
  a0 /= scale;
  a1 /= scale;
  vec3 bs = b / scale;
  // Column-pivoted QR of [a0 a1]: the longer column first.
  bool swapped = length(a1) > length(a0);
  vec3 c0 = swapped ? a1 : a0, c1 = swapped ? a0 : a1;
  float r00 = length(c0);
  vec3 q0 = c0 / r00;
  float r01 = dot(q0, c1);
  vec3 w = c1 - r01 * q0;
  float r11 = length(w);
  if (!(r11 > rank_threshold * r00)) return;
  vec3 q1 = w / r11;
  float y1 = dot(q1, bs) / r11;
  float y0 = (dot(q0, bs) - r01 * y1) / r00;
  float alpha = swapped ? y1 : y0, beta = swapped ? y0 : y1;
  float residual = length(alpha * (d[0] - d[2]) + beta * (d[1] - d[2]) - b);
  float relative = d_max > 0.0 ? residual / d_max : 0.0;
  if (isnan(alpha) || isnan(beta) || isinf(alpha) || isinf(beta)) return;
  if (relative > max_relative_residual) return;
  float gamma = 1.0 - alpha - beta;
  float lo = -eps, hi = 1.0 + eps;
  if (alpha < lo || beta < lo || gamma < lo || alpha > hi || beta > hi || gamma > hi) return;
  result[t] = vec4(alpha, beta, relative, 1.0);
}
