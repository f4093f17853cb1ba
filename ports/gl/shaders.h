// ports/gl/shaders.h -- glint-gl's GLSL (OpenGL 4.5 core): its stages are the kit's,
// include/glint/port/glsl, the GLSL glint-vk compiles too, which states glint's shading in
// float and what each stage does; here only the resolve, a pass of glint-gl's own: the N x N
// box filter of the supersampled target, summed row by row.
//
// glint-gl's builds switch the kit's GLSL by one #define each (ports/gl/CMakeLists.txt; glint-vk
// defines none). Correct-port variants (docs/porting.md, "Margins"): builds of the port that
// stand in for what real GPUs do within their specs (build/variants/glint-gl-NAME, never the
// default):
//  - VARIANT_FILTER8: bilinear weights with 8 fractional bits (D3D10+ samplers): the texel
//    coordinate u size - 0.5 rounded to 1/256 before the weights are taken (highlight.frag);
//  - VARIANT_SPEC_PRECISION: pow as exp2(y log2(x)) with each at the worst error the
//    Vulkan spec allows, always in the direction that raises the result: log2 3 ulp
//    (2^-21 absolute inside [0.5, 2]), exp2 (3 + 2|x|) ulp (lighting.glsl);
//  - VARIANT_FMA: the multiply-adds a GPU compiler contracts (dot products, matrix-vector
//    products, the colour sums, eq. 9's texture coordinates) as fma();
//  - VARIANT_SNAP4: vertex positions snapped to 4 sub-pixel bits (Vulkan's minimum) in the
//    vertex stage (clip.glsl); the rasterizer's own 8-bit snap then keeps them (1/16 is on its
//    grid);
//  - VARIANT_HALF_TARGET, an RGBA16F target, is host code (port_renderer.cpp).
// Fault builds (build/faults/glint-gl-NAME) are FAULT_NAME, in the stage each changes.
#pragma once

namespace glint_gl {

// A full-screen triangle; the resolve reads texels by gl_FragCoord.
inline const char* const kFullScreenVertex = R"(
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

inline const char* const kResolveFragment = R"(
layout(binding = 0) uniform sampler2D supersampled;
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
