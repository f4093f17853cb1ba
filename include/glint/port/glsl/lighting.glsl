// include/glint/port/glsl/lighting.glsl -- glint's shading (include/glint/shading/material.h,
// blinn_phong.h) in GLSL, in float, in the same order of operations: the one copy both ports
// compile. It reads the frame's uniform block (frame.glsl, included before it): light_count,
// light_point[] (1: light_vector[i] is a position, 0: it is L), light_vector[], light_color[],
// orthographic (1: V is the constant to_eye), eye_world, to_eye, albedo, k_a, k_d, k_s,
// shininess, ramp_count, ramp_threshold[], ramp_level[], cartoon_specular.
//  - Blinn-Phong: c = k_a albedo + sum_lights color (k_d max(N.L,0) albedo + k_s max(N.H,0)^n
//    [N.L > 0]); with k_s = 0 the specular term is left out (H included);
//  - cartoon (Lake et al. 2000): the diffuse factor a step function of N.L, a hard specular
//    step at (N.H)^n >= 0.5 when cartoon_specular is set.
// Correct-port variants (ports/gl/shaders.h, docs/porting.md "Margins"): glint-gl's
// variant builds define VARIANT_FMA (the multiply-adds a GPU compiler contracts, as fma())
// or VARIANT_SPEC_PRECISION (pow at the worst error the Vulkan spec allows); without them
// dot3, unit, mad3 and spec_pow are dot, normalize, a * b + c and pow.
#ifdef VARIANT_FMA
float dot3(vec3 a, vec3 b) { return fma(a.z, b.z, fma(a.y, b.y, a.x * b.x)); }
vec3 unit(vec3 v) { return v * inversesqrt(dot3(v, v)); }
vec3 mad3(vec3 a, vec3 b, vec3 c) { return fma(a, b, c); }
#else
float dot3(vec3 a, vec3 b) { return dot(a, b); }
vec3 unit(vec3 v) { return normalize(v); }
vec3 mad3(vec3 a, vec3 b, vec3 c) { return a * b + c; }
#endif
#ifdef VARIANT_SPEC_PRECISION
// k ulps towards +infinity (finite, non-zero r; 0 moves to the smallest denormals).
float ulps_up(float r, int k) {
  return r < 0.0 ? uintBitsToFloat(floatBitsToUint(r) - uint(k))
                 : uintBitsToFloat(floatBitsToUint(r) + uint(k));
}
float worst_log2(float x) {
  float r = log2(x);
  if (isinf(r)) return r;
  return x >= 0.5 && x <= 2.0 ? r + 4.76837158203125e-7 : ulps_up(r, 3);  // 2^-21
}
float worst_exp2(float x) {
  float r = exp2(x);
  return isinf(x) ? r : ulps_up(r, 3 + int(2.0 * abs(x)));
}
float spec_pow(float x, float y) { return worst_exp2(y * worst_log2(x)); }
#else
float spec_pow(float x, float y) { return pow(x, y); }
#endif
vec3 light_direction(int i, vec3 p) {
  return light_point[i] != 0 ? unit(light_vector[i] - p) : light_vector[i];
}
vec3 view_direction(vec3 p) {
  return orthographic != 0 ? to_eye : unit(eye_world - p);
}
vec3 blinn_phong(vec3 p, vec3 n) {
  vec3 v = k_s != 0.0 ? view_direction(p) : vec3(0.0);
  vec3 c = k_a * albedo;
  for (int i = 0; i < light_count; ++i) {
    vec3 l = light_direction(i, p);
    float n_dot_l = dot3(n, l);
    if (n_dot_l <= 0.0) continue;
    float spec = k_s;
    if (k_s != 0.0) {
      vec3 h = unit(l + v);
      spec = k_s * spec_pow(max(dot3(n, h), 0.0), shininess);
    }
    c = mad3(light_color[i], mad3(vec3(k_d * n_dot_l), albedo, vec3(spec)), c);
  }
  return c;
}
vec3 cartoon(vec3 p, vec3 n) {
  vec3 v = view_direction(p);
  vec3 c = k_a * albedo;
  for (int i = 0; i < light_count; ++i) {
    vec3 l = light_direction(i, p);
    float n_dot_l = dot3(n, l);
    int band = 0;
    while (band < ramp_count && n_dot_l >= ramp_threshold[band]) ++band;
    c = mad3(light_color[i], k_d * ramp_level[band] * albedo, c);
    if (cartoon_specular != 0 && n_dot_l > 0.0) {
      vec3 h = unit(l + v);
      if (spec_pow(max(dot3(n, h), 0.0), shininess) >= 0.5) c = mad3(light_color[i], vec3(k_s), c);
    }
  }
  return c;
}
