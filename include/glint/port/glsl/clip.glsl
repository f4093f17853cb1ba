// include/glint/port/glsl/clip.glsl -- the clip-space position of every stage that draws the
// surface, and the affine transform the stages share.
//
// Clip space is glint's (D3D's): z/w in [0, 1], NDC y = +1 at the top row. glint-vk flips y
// once, by a viewport of negative height (vk_renderer.cpp), glint-gl by glClipControl
// (GL_UPPER_LEFT, GL_ZERO_TO_ONE), never here, so that clip_from_object is glint's matrix
// unchanged.
// The highlight pass's depth must equal the base pass's bit for bit, so that its
// LESS_OR_EQUAL test keeps exactly the visible surface (as glint's HighlightVertexShader
// does). `precise` (SPIR-V NoContraction) fixes the operations to the source's, no fused
// multiply-add and no reordering, so every pipeline computes the same bits from the same
// inputs. glint-gl also declares gl_Position invariant, which says the same more weakly;
// glint-vk cannot (glslang puts it on gl_PerVertex's member, which Mesa 22.3 reports as a
// warning, and the port fails on every warning).
//
// glint-gl's builds (ports/gl/shaders.h) switch here: VARIANT_FMA (the transform as fma()),
// VARIANT_SNAP4 (x and y snapped to 1/16 pixel of the target where the vertex lies in front
// of the eye, w > 0; a vertex the near plane clips is not: the rasterizer snaps the clipped
// vertices, which a vertex stage cannot see) and FAULT_HALF_PIXEL (the projection shifted by
// half a pixel of the target).
#ifndef VULKAN
invariant gl_Position;
#endif
#if defined(VARIANT_SNAP4) || defined(FAULT_HALF_PIXEL)
uniform vec2 target_size;  // pixels of the (supersampled) target
#endif
vec4 transform(mat4 m, vec3 x) {
#ifdef VARIANT_FMA
  return fma(m[2], vec4(x.z), fma(m[1], vec4(x.y), fma(m[0], vec4(x.x), m[3])));
#else
  return m * vec4(x, 1.0);
#endif
}
vec4 clip_position(vec3 x) {
#ifdef VARIANT_FMA
  vec4 c = transform(clip_from_object, x);
#else
  precise vec4 c = clip_from_object * vec4(x, 1.0);
#endif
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
