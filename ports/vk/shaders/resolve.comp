#version 450
// ports/vk/shaders/resolve.comp -- the frame's read-back: output pixel (x, y) is the N x N box
// of the (supersampled) colour target, its samples summed row by row, left to right, then
// divided by N^2, as raster::resolve_box does (N = 1: a copy). Written as RGBA float rows, row
// 0 the top, straight into the host-visible read-back buffer.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D supersampled;
layout(set = 0, binding = 1, std430) writeonly buffer Pixels { vec4 pixels[]; };
layout(push_constant, std430) uniform Resolve {
  ivec4 size;  // width, height, factor N
};
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= size.x || p.y >= size.y) return;
  int factor = size.z;
  ivec2 base = p * factor;
  vec4 sum = vec4(0.0);
  for (int y = 0; y < factor; ++y)
    for (int x = 0; x < factor; ++x) sum += texelFetch(supersampled, base + ivec2(x, y), 0);
  pixels[p.y * size.x + p.x] = sum / float(factor * factor);
}
