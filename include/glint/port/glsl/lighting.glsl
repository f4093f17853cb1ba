// include/glint/port/glsl/lighting.glsl -- glint's shading (include/glint/shading/material.h,
// blinn_phong.h) in GLSL, in float, in the same order of operations: the one copy both ports
// compile (glint-vk's shaders include it through glslc; glint-gl's program builder prepends
// it as text, ports/gl/CMakeLists.txt). Each port declares the names it reads, with these
// types: light_count, light_point[] (1: light_vector[i] is a position, 0: it is L),
// light_vector[], light_color[], orthographic (1: V is the constant to_eye), eye_world,
// to_eye, albedo, k_a, k_d, k_s, shininess, ramp_count, ramp_threshold[], ramp_level[],
// cartoon_specular (loose uniforms in GL, a uniform block's members in Vulkan).
//  - Blinn-Phong: c = k_a albedo + sum_lights color (k_d max(N.L,0) albedo + k_s max(N.H,0)^n
//    [N.L > 0]); with k_s = 0 the specular term is left out (H included);
//  - cartoon (Lake et al. 2000): the diffuse factor a step function of N.L, a hard specular
//    step at (N.H)^n >= 0.5 when cartoon_specular is set.
vec3 light_direction(int i, vec3 p) {
  return light_point[i] != 0 ? normalize(light_vector[i] - p) : light_vector[i];
}
vec3 view_direction(vec3 p) {
  return orthographic != 0 ? to_eye : normalize(eye_world - p);
}
vec3 blinn_phong(vec3 p, vec3 n) {
  vec3 v = k_s != 0.0 ? view_direction(p) : vec3(0.0);
  vec3 c = k_a * albedo;
  for (int i = 0; i < light_count; ++i) {
    vec3 l = light_direction(i, p);
    float n_dot_l = dot(n, l);
    if (n_dot_l <= 0.0) continue;
    float spec = k_s;
    if (k_s != 0.0) {
      vec3 h = normalize(l + v);
      spec = k_s * pow(max(dot(n, h), 0.0), shininess);
    }
    c += light_color[i] * (k_d * n_dot_l * albedo + vec3(spec));
  }
  return c;
}
vec3 cartoon(vec3 p, vec3 n) {
  vec3 v = view_direction(p);
  vec3 c = k_a * albedo;
  for (int i = 0; i < light_count; ++i) {
    vec3 l = light_direction(i, p);
    float n_dot_l = dot(n, l);
    int band = 0;
    while (band < ramp_count && n_dot_l >= ramp_threshold[band]) ++band;
    c += light_color[i] * (k_d * ramp_level[band] * albedo);
    if (cartoon_specular != 0 && n_dot_l > 0.0) {
      vec3 h = normalize(l + v);
      if (pow(max(dot(n, h), 0.0), shininess) >= 0.5) c += light_color[i] * vec3(k_s);
    }
  }
  return c;
}
