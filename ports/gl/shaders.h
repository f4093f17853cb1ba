// ports/gl/shaders.h -- the port's GLSL (OpenGL 4.5 core), one string per stage.
//
// These re-state glint's shading (include/glint/shading/material.h, blinn_phong.h) in GLSL,
// in float, in the same order of operations, as a GPU port of the method would:
//  - surface vertex stage: world position and world normal (not renormalised after
//    interpolation; the fragment stage normalises), perspective-correct (GLSL's default);
//  - Blinn-Phong: c = k_a albedo + sum_lights color (k_d max(N.L,0) albedo + k_s max(N.H,0)^n
//    [N.L > 0]); with k_s = 0 the specular term is left out (H included);
//  - Gouraud: the same function per vertex, its colour interpolated;
//  - cartoon (Lake et al. 2000): the diffuse factor a step function of N.L, a hard specular
//    step at (N.H)^n >= 0.5 when cartoon_specular is set;
//  - resolve: the N x N box filter of the supersampled target, summed row by row.
// Up to kMaxLights lights and kMaxRampLevels cartoon levels: a scene with more is refused
// by the port (exit 2, naming the feature), never drawn differently.
#pragma once

namespace glint_gl {

inline constexpr int kMaxLights = 16;
inline constexpr int kMaxRampLevels = 8;  // thresholds; levels has one more

// The declarations every lighting stage shares (prepended to the stages that light, with
// include/glint/port/glsl/lighting.glsl's functions, kSharedLighting, which read them).
inline const char* const kLightingGlsl = R"(
const int kMaxLights = 16;
const int kMaxRamp = 8;
uniform int light_count;
uniform int light_point[kMaxLights];   // 1: `light_vector` is a position; 0: it is L
uniform vec3 light_vector[kMaxLights];
uniform vec3 light_color[kMaxLights];
uniform int orthographic;              // 1: V is the constant `to_eye`
uniform vec3 eye_world;
uniform vec3 to_eye;
uniform vec3 albedo;
uniform float k_a, k_d, k_s, shininess;
uniform int ramp_count;                // thresholds; levels has ramp_count + 1
uniform float ramp_threshold[kMaxRamp];
uniform float ramp_level[kMaxRamp + 1];
uniform int cartoon_specular;

)";

// Every stage that draws the surface declares gl_Position invariant and computes it by the
// same expression, so the highlight pass's depth equals the base pass's bit for bit and its
// LEQUAL test keeps exactly the visible surface (as glint's HighlightVertexShader does).
// GLINT_GL_FAULT_HALF_PIXEL (a fault build): the projection shifted by half a pixel.
inline const char* const kClipPosition = R"(
invariant gl_Position;
uniform mat4 clip_from_object;
uniform vec2 half_pixel_fault;  // (0, 0) except in the half-pixel fault build
vec4 clip_position(vec3 x) {
  vec4 c = clip_from_object * vec4(x, 1.0);
  c.xy += half_pixel_fault * c.w;
  return c;
}
)";

inline const char* const kSurfaceVertex = R"(
layout(location = 0) in vec3 position_object;
layout(location = 1) in vec3 normal_object;
uniform mat4 world_from_object;
uniform mat3 normal_from_object;  // inverse transpose of world_from_object's 3x3
out vec3 position_world;
out vec3 normal_world;
void main() {
  position_world = (world_from_object * vec4(position_object, 1.0)).xyz;
  normal_world = normal_from_object * normal_object;
  gl_Position = clip_position(position_object);
}
)";

inline const char* const kPhongFragment = R"(
in vec3 position_world;
in vec3 normal_world;
layout(location = 0) out vec4 colour;
void main() { colour = vec4(blinn_phong(position_world, normalize(normal_world)), 1.0); }
)";

inline const char* const kCartoonFragment = R"(
in vec3 position_world;
in vec3 normal_world;
layout(location = 0) out vec4 colour;
void main() { colour = vec4(cartoon(position_world, normalize(normal_world)), 1.0); }
)";

inline const char* const kGouraudVertex = R"(
layout(location = 0) in vec3 position_object;
layout(location = 1) in vec3 normal_object;
uniform mat4 world_from_object;
uniform mat3 normal_from_object;
out vec3 vertex_colour;
void main() {
  vec3 p = (world_from_object * vec4(position_object, 1.0)).xyz;
  vertex_colour = blinn_phong(p, normalize(normal_from_object * normal_object));
  gl_Position = clip_position(position_object);
}
)";

inline const char* const kGouraudFragment = R"(
in vec3 vertex_colour;
layout(location = 0) out vec4 colour;
void main() { colour = vec4(vertex_colour, 1.0); }
)";

// The highlight pass (docs/method.md §6, eq. 9): one draw per projector over its kept
// triangles. The vertex stage computes the projector's texture coordinates,
// u = 0.5 + 0.5 q.x / q.w, v = 0.5 - 0.5 q.y / q.w with q = projector_clip_from_object x
// (the texture's top row at the projector's +up), interpolated perspective-correctly; the
// fragment stage samples the premultiplied RGBA texture (bilinear, clamped to a transparent
// border: GL_CLAMP_TO_BORDER, border 0) and multiplies by the tint (alpha 1).
inline const char* const kHighlightVertex = R"(
layout(location = 0) in vec3 position_object;
uniform mat4 projector_clip_from_object;
#ifdef FAULT_NOPERSPECTIVE
noperspective out vec2 uv;
#else
out vec2 uv;
#endif
void main() {
  vec4 q = projector_clip_from_object * vec4(position_object, 1.0);
#ifdef FAULT_V_NOT_FLIPPED
  uv = vec2(0.5 + 0.5 * q.x / q.w, 0.5 + 0.5 * q.y / q.w);
#else
  uv = vec2(0.5 + 0.5 * q.x / q.w, 0.5 - 0.5 * q.y / q.w);
#endif
  gl_Position = clip_position(position_object);
}
)";

inline const char* const kHighlightFragment = R"(
#ifdef FAULT_NOPERSPECTIVE
noperspective in vec2 uv;
#else
in vec2 uv;
#endif
uniform sampler2D highlight_texture;
uniform vec3 tint;
layout(location = 0) out vec4 colour;
void main() {
#ifdef FAULT_TEXEL_CENTRE
  // A port that takes texel coordinates as u * size, not u * size - 0.5.
  vec2 at = uv + 0.5 / vec2(textureSize(highlight_texture, 0));
#else
  vec2 at = uv;
#endif
  colour = texture(highlight_texture, at) * vec4(tint, 1.0);
}
)";

// A full-screen triangle; the resolve reads texels by gl_FragCoord.
inline const char* const kFullScreenVertex = R"(
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

inline const char* const kResolveFragment = R"(
uniform sampler2D supersampled;
uniform int factor;
layout(location = 0) out vec4 colour;
void main() {
  ivec2 base = ivec2(gl_FragCoord.xy) * factor;
  vec4 sum = vec4(0.0);
  for (int y = 0; y < factor; ++y)
    for (int x = 0; x < factor; ++x) sum += texelFetch(supersampled, base + ivec2(x, y), 0);
  colour = sum / float(factor * factor);
}
)";

}  // namespace glint_gl
