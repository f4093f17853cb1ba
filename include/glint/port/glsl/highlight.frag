#version 450
// include/glint/port/glsl/highlight.frag -- the premultiplied RGBA highlight texture (bilinear,
// clamped to a transparent black border; glint-vk's set 1, binding 0, glint-gl's texture unit
// 0) times the tint (alpha 1).
// glint-gl's builds: VARIANT_FILTER8 (the bilinear weights with 8 fractional bits, as D3D10+
// samplers take them), FAULT_TEXEL_CENTRE (texel coordinates u size, not u size - 0.5).
#extension GL_GOOGLE_include_directive : require
#include "projector.glsl"
#ifdef VULKAN
layout(set = 1, binding = 0) uniform sampler2D highlight_texture;
#else
layout(binding = 0) uniform sampler2D highlight_texture;
#endif
#ifdef FAULT_NOPERSPECTIVE
layout(location = 0) noperspective in vec2 uv;
#else
layout(location = 0) in vec2 uv;
#endif
layout(location = 0) out vec4 colour;
#ifdef VARIANT_FILTER8
// Clamped to a transparent border, as the sampler is.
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
  vec2 at = uv + 0.5 / vec2(textureSize(highlight_texture, 0));
#else
  vec2 at = uv;
#endif
  colour = sample_highlight(at) * vec4(tint.rgb, 1.0);
}
