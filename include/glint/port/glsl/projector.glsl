// ports/vk/shaders/projector.glsl -- one highlight draw's push constants (std430; the C++
// side is ports/vk/push_constants.h's ProjectorPush): the projector's clip_from_object
// (eq. 9, ports' own matrices) and the tint, colour times light colour times intensity (rgb,
// alpha 1). 80 bytes: within the 128 every Vulkan device must offer.
layout(push_constant, std430) uniform Projector {
  mat4 projector_clip_from_object;
  vec4 tint;
};
