// include/glint/port/glsl/projector.glsl -- one highlight draw's projector: its
// clip_from_object (eq. 9, the port's own matrices, port/projector.h) and the tint, colour
// times light colour times intensity (rgb, alpha 1). glint-vk: push constants (std430; the
// C++ side is ports/vk/push_constants.h's ProjectorPush), 80 bytes, within the 128 every
// Vulkan device must offer; glint-gl: uniforms of the highlight program.
#ifdef VULKAN
layout(push_constant, std430) uniform Projector {
  mat4 projector_clip_from_object;
  vec4 tint;
};
#else
uniform mat4 projector_clip_from_object;
uniform vec4 tint;
#endif
