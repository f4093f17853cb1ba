// The texture sampler (see sampler.h for the conventions and the order of operations).
#include "glint/raster/sampler.h"

#include <cmath>

#include "glint/core/error.h"

namespace glint::raster {
namespace {

// |texel coordinate| is clamped to 2^30 before conversion to an integer (beyond it a float
// has no fractional bits left, and the conversion would overflow). NaN becomes 0.
inline float sanitize(float t) {
  if (!(t == t)) return 0.0f;
  return std::fmin(std::fmax(t, -1073741824.0f), 1073741824.0f);
}

// Texel index i on an axis of `size` texels under `mode`; -1 means "the border colour".
inline int64_t address(int64_t i, int size, AddressMode mode) {
  switch (mode) {
    case AddressMode::kClamp:
      return i < 0 ? 0 : (i >= size ? size - 1 : i);
    case AddressMode::kWrap: {
      const int64_t r = i % size;  // C++ remainder keeps the sign of i: fold negatives
      return r < 0 ? r + size : r;
    }
    default:
      return (i < 0 || i >= size) ? -1 : i;  // kBorder
  }
}

inline glm::vec4 fetch(const Texture& tex, const SamplerState& st, int64_t i, int64_t j) {
  if (i < 0 || j < 0) return st.border;
  return tex.texels[size_t(j) * tex.width + size_t(i)];
}

}  // namespace

glm::vec4 sample(const Texture& texture, const SamplerState& state, glm::vec2 uv) {
  GLINT_CHECK(texture.width > 0 && texture.height > 0 &&
              texture.texels.size() == size_t(texture.width) * texture.height);
  const float w = float(texture.width), h = float(texture.height);
  if (state.filter == Filter::kNearest) {
    // The texel whose square contains (u w, v h): floor(u w). A coordinate exactly between
    // two texel centres' midpoint, i.e. on a texel boundary, picks the higher texel.
    const int64_t i = int64_t(std::floor(sanitize(uv.x * w)));
    const int64_t j = int64_t(std::floor(sanitize(uv.y * h)));
    return fetch(texture, state, address(i, texture.width, state.address_u),
                 address(j, texture.height, state.address_v));
  }
  // Bilinear, in this order: x = u w - 0.5; x0 = floor(x); fx = x - x0 (same for y);
  // top = t00 (1 - fx) + t10 fx; bottom = t01 (1 - fx) + t11 fx; result = top (1 - fy) +
  // bottom fy, per component, each product and sum rounded to float (no FMA).
  const float x = sanitize(uv.x * w - 0.5f), y = sanitize(uv.y * h - 0.5f);
  const float x0 = std::floor(x), y0 = std::floor(y);
  const float fx = x - x0, fy = y - y0;
  const int64_t i0 = int64_t(x0), j0 = int64_t(y0);
  const int64_t ia = address(i0, texture.width, state.address_u);
  const int64_t ib = address(i0 + 1, texture.width, state.address_u);
  const int64_t ja = address(j0, texture.height, state.address_v);
  const int64_t jb = address(j0 + 1, texture.height, state.address_v);
  const glm::vec4 t00 = fetch(texture, state, ia, ja), t10 = fetch(texture, state, ib, ja);
  const glm::vec4 t01 = fetch(texture, state, ia, jb), t11 = fetch(texture, state, ib, jb);
  const glm::vec4 top = t00 * (1.0f - fx) + t10 * fx;
  const glm::vec4 bottom = t01 * (1.0f - fx) + t11 * fx;
  return top * (1.0f - fy) + bottom * fy;
}

}  // namespace glint::raster
