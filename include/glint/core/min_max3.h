// glint/core/min_max3.h -- the smallest and the largest of three values, for the per-triangle
// loops of the raster stage (a triangle's box in setup, its smallest depth in a tile).
//
// Conventions
//  - min3(a, b, c) is std::min({a, b, c}) and max3 std::max({a, b, c}): the same comparisons
//    (operator<) in the same order, so the same value, -0 against +0 and NaN included
//    (std::min_element's first smallest, std::max_element's first largest).
//  - Why not std::min({...}): GCC 12 builds the initializer list's array on the stack and
//    reads it back, and the function around it was then not inlined (setup's bounding_box,
//    58 instructions a triangle before 2aaff44 wrote it pairwise).
#pragma once

namespace glint {

template <typename T>
constexpr T min3(T a, T b, T c) {
  T m = a;
  if (b < m) m = b;
  if (c < m) m = c;
  return m;
}

template <typename T>
constexpr T max3(T a, T b, T c) {
  T m = a;
  if (m < b) m = b;
  if (m < c) m = c;
  return m;
}

}  // namespace glint
