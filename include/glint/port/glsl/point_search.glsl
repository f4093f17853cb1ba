// include/glint/port/glsl/point_search.glsl -- one triangle's maximum specular point
// (docs/method.md §2, paper eqs. 4-6) in float32, the per-invocation work of both ports'
// compute-shader search (points.comp): the halfway vector H_i at its three vertices (positions
// x[i], render normals n[i]), D_i = N_i - H_i, the 3x2 least-squares solve of
// alpha (D_0 - D_2) + beta (D_1 - D_2) = -D_2 by a column-pivoted QR (columns scaled so the
// larger is unit; rank test |R_11| > rank_threshold |R_00|), the residual test
// |A x - b| <= max_relative_residual max_i |D_i| and the barycentric test (eps).
// Returns (alpha, beta, relative residual, 1) for a candidate, else vec4(0). Light: a
// position (light_point) or the direction towards it; eye: a position, or (orthographic) the
// direction towards it. Object space.
vec4 point_candidate(vec3 x[3], vec3 n[3], bool light_point, vec3 light_vector,
                     bool eye_orthographic, vec3 eye_vector, float eps,
                     float max_relative_residual, float rank_threshold) {
  vec3 d[3];
  float d_max = 0.0;
  for (int k = 0; k < 3; ++k) {
    vec3 l = light_point ? normalize(light_vector - x[k]) : normalize(light_vector);
    vec3 e = eye_orthographic ? normalize(eye_vector) : normalize(eye_vector - x[k]);
    vec3 s = l + e;
    if (length(s) < 1e-6) return vec4(0.0);  // H undefined: the light straight behind
    d[k] = n[k] - normalize(s);
    d_max = max(d_max, length(d[k]));
  }
  vec3 a0 = d[0] - d[2], a1 = d[1] - d[2], b = -d[2];
  float scale = max(length(a0), length(a1));
  if (!(scale > 1e-6)) return vec4(0.0);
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
  if (!(r11 > rank_threshold * r00)) return vec4(0.0);
  vec3 q1 = w / r11;
  float y1 = dot(q1, bs) / r11;
  float y0 = (dot(q0, bs) - r01 * y1) / r00;
  float alpha = swapped ? y1 : y0, beta = swapped ? y0 : y1;
  float residual = length(alpha * (d[0] - d[2]) + beta * (d[1] - d[2]) - b);
  float relative = d_max > 0.0 ? residual / d_max : 0.0;
  if (isnan(alpha) || isnan(beta) || isinf(alpha) || isinf(beta)) return vec4(0.0);
  if (relative > max_relative_residual) return vec4(0.0);
  float gamma = 1.0 - alpha - beta;
  float lo = -eps, hi = 1.0 + eps;
  if (alpha < lo || beta < lo || gamma < lo || alpha > hi || beta > hi || gamma > hi)
    return vec4(0.0);
  return vec4(alpha, beta, relative, 1.0);
}
