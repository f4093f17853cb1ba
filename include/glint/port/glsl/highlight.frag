#version 450
// ports/vk/shaders/highlight.frag -- the premultiplied RGBA highlight texture (set 1,
// binding 0: bilinear, clamped to a transparent black border) times the tint (alpha 1).
#extension GL_GOOGLE_include_directive : require
#include "projector.glsl"
layout(set = 1, binding = 0) uniform sampler2D highlight_texture;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 colour;
void main() { colour = texture(highlight_texture, uv) * vec4(tint.rgb, 1.0); }
