// ports/vk/shaders/clip.glsl -- the clip-space position of every stage that draws the surface.
//
// Clip space is glint's (D3D's): z/w in [0, 1], NDC y = +1 at the top row. Vulkan puts NDC
// y = -1 at the top; the port flips y once, by a viewport of negative height
// (vk_renderer.cpp), never here, so that clip_from_object is glint's matrix unchanged.
// The highlight pass's depth must equal the base pass's bit for bit, so that its
// LESS_OR_EQUAL test keeps exactly the visible surface (as glint's HighlightVertexShader
// does). `precise` (SPIR-V NoContraction) fixes the operations to the source's, no fused
// multiply-add and no reordering, so every pipeline computes the same bits from the same
// inputs. (GLSL's `invariant gl_Position` says the same more weakly; glslang puts it on
// gl_PerVertex's member, which Mesa 22.3 reports as a warning, and the port fails on every
// warning.)
vec4 clip_position(vec3 x) {
  precise vec4 c = clip_from_object * vec4(x, 1.0);
  return c;
}
