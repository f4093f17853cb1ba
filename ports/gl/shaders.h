// ports/gl/shaders.h -- the port's GLSL (OpenGL 4.5 core), one string per stage.
//
// The stages that draw the surface read the frame's uniform block, include/glint/port/glsl/
// frame.glsl (kSharedFrame, both ports'; bound as uniform buffer 0), and light with glint's
// shading re-stated in float, include/glint/port/glsl/lighting.glsl (kSharedLighting):
//  - surface vertex stage: world position and world normal (not renormalised after
//    interpolation; the fragment stage normalises), perspective-correct (GLSL's default);
//  - Phong and cartoon per fragment; Gouraud per vertex, its colour interpolated;
//  - resolve: the N x N box filter of the supersampled target, summed row by row.
// Up to port::kMaxLights lights and port::kMaxRampThresholds cartoon thresholds: a scene with
// more is refused by the port (exit 2, naming the feature), never drawn differently.
//
// Correct-port variants (docs/porting.md, "Margins"): builds of the port that stand in for
// what real GPUs do within their specs, each a compile definition of its own executable
// (build/variants/glint-gl-NAME, never the default), switched here by a VARIANT_* define:
//  - VARIANT_FILTER8: bilinear weights with 8 fractional bits (D3D10+ samplers): the texel
//    coordinate u size - 0.5 rounded to 1/256 before the weights are taken;
//  - VARIANT_SPEC_PRECISION: pow as exp2(y log2(x)) with each at the worst error the
//    Vulkan spec allows, always in the direction that raises the result: log2 3 ulp
//    (2^-21 absolute inside [0.5, 2]), exp2 (3 + 2|x|) ulp;
//  - VARIANT_FMA: the multiply-adds a GPU compiler contracts (dot products, matrix-vector
//    products, the colour sums, eq. 9's texture coordinates) as fma();
//  - VARIANT_SNAP4: vertex positions snapped to 4 sub-pixel bits (Vulkan's minimum) in the
//    vertex stage; the rasterizer's own 8-bit snap then keeps them (1/16 is on its grid).
//  (VARIANT_FMA and VARIANT_SPEC_PRECISION act in the shared lighting, include/glint/port/
//  glsl/lighting.glsl; VARIANT_HALF_TARGET, an RGBA16F target, is host code: port_renderer.cpp.)
#pragma once

namespace glint_gl {

// Every stage that draws the surface declares gl_Position invariant and computes it by the
// same expression, so the highlight pass's depth equals the base pass's bit for bit and its
// LEQUAL test keeps exactly the visible surface (as glint's HighlightVertexShader does).
// FAULT_HALF_PIXEL (a fault build): the projection shifted by half a pixel of the target.
// VARIANT_SNAP4: x and y snapped to 1/16 pixel of the target (`target_size`) where the vertex
// lies in front of the eye (w > 0); a vertex the near plane clips is not (the rasterizer
// snaps the clipped vertices, which a vertex stage cannot see).
inline const char* const kClipPosition = R"(
invariant gl_Position;
uniform vec2 target_size;  // pixels of the (supersampled) target
vec4 transform(mat4 m, vec3 x) {
#ifdef VARIANT_FMA
  return fma(m[2], vec4(x.z), fma(m[1], vec4(x.y), fma(m[0], vec4(x.x), m[3])));
#else
  return m * vec4(x, 1.0);
#endif
}
vec4 clip_position(vec3 x) {
  vec4 c = transform(clip_from_object, x);
#ifdef FAULT_HALF_PIXEL
  c.xy += vec2(1.0, -1.0) / target_size * c.w;
#endif
#ifdef VARIANT_SNAP4
  if (c.w > 0.0) {
    vec2 s = (c.xy / c.w * 0.5 + 0.5) * target_size;
    s = floor(s * 16.0 + 0.5) / 16.0;
    c.xy = (s / target_size * 2.0 - 1.0) * c.w;
  }
#endif
  return c;
}
)";

inline const char* const kSurfaceVertex = R"(
layout(location = 0) in vec3 position_object;
layout(location = 1) in vec3 normal_object;
out vec3 position_world;
out vec3 normal_world;
void main() {
  position_world = transform(world_from_object, position_object).xyz;
  normal_world = normal_from_object * normal_object;
  gl_Position = clip_position(position_object);
}
)";

inline const char* const kPhongFragment = R"(
in vec3 position_world;
in vec3 normal_world;
layout(location = 0) out vec4 colour;
void main() { colour = vec4(blinn_phong(position_world, unit(normal_world)), 1.0); }
)";

inline const char* const kCartoonFragment = R"(
in vec3 position_world;
in vec3 normal_world;
layout(location = 0) out vec4 colour;
void main() { colour = vec4(cartoon(position_world, unit(normal_world)), 1.0); }
)";

inline const char* const kGouraudVertex = R"(
layout(location = 0) in vec3 position_object;
layout(location = 1) in vec3 normal_object;
#ifdef FAULT_GOURAUD_NOPERSPECTIVE
noperspective out vec3 vertex_colour;
#else
out vec3 vertex_colour;
#endif
void main() {
  vec3 p = transform(world_from_object, position_object).xyz;
  vertex_colour = blinn_phong(p, unit(normal_from_object * normal_object));
  gl_Position = clip_position(position_object);
}
)";

inline const char* const kGouraudFragment = R"(
#ifdef FAULT_GOURAUD_NOPERSPECTIVE
noperspective in vec3 vertex_colour;
#else
in vec3 vertex_colour;
#endif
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
  vec4 q = transform(projector_clip_from_object, position_object);
#ifdef FAULT_V_NOT_FLIPPED
  uv = vec2(0.5 + 0.5 * q.x / q.w, 0.5 + 0.5 * q.y / q.w);
#elif defined(VARIANT_FMA)
  uv = vec2(fma(0.5, q.x / q.w, 0.5), fma(-0.5, q.y / q.w, 0.5));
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
#ifdef VARIANT_FILTER8
// GL_CLAMP_TO_BORDER with a transparent border, as the sampler's.
vec4 texel(ivec2 i, ivec2 size) {
  return all(greaterThanEqual(i, ivec2(0))) && all(lessThan(i, size))
             ? texelFetch(highlight_texture, i, 0) : vec4(0.0);
}
vec4 sample_highlight(vec2 at) {
  ivec2 size = textureSize(highlight_texture, 0);
  vec2 x = floor((at * vec2(size) - 0.5) * 256.0 + 0.5) / 256.0;  // 8 fractional bits
  vec2 x0 = floor(x);
  vec2 f = x - x0;
  ivec2 i = ivec2(x0);
  vec4 top = mix(texel(i, size), texel(i + ivec2(1, 0), size), f.x);
  vec4 bottom = mix(texel(i + ivec2(0, 1), size), texel(i + ivec2(1, 1), size), f.x);
  return mix(top, bottom, f.y);
}
#else
vec4 sample_highlight(vec2 at) { return texture(highlight_texture, at); }
#endif
void main() {
#ifdef FAULT_TEXEL_CENTRE
  // A port that takes texel coordinates as u * size, not u * size - 0.5.
  vec2 at = uv + 0.5 / vec2(textureSize(highlight_texture, 0));
#else
  vec2 at = uv;
#endif
  colour = sample_highlight(at) * vec4(tint, 1.0);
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
#ifdef FAULT_RESOLVE_FIRST_SAMPLE
  colour = texelFetch(supersampled, base, 0);  // fault: one sample, not the box filter
#else
  vec4 sum = vec4(0.0);
  for (int y = 0; y < factor; ++y)
    for (int x = 0; x < factor; ++x) sum += texelFetch(supersampled, base + ivec2(x, y), 0);
  colour = sum / float(factor * factor);
#endif
}
)";

}  // namespace glint_gl
