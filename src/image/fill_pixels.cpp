#include "glint/image/fill_pixels.h"

#include <cstring>

#include "image/wide_stores.h"

namespace glint::image {
namespace {

#if defined(GLINT_IMAGE_AVX2)
__attribute__((target("avx2"))) void fill_pixels_avx2(float* dst, size_t pixel_count,
                                                      const float (&rgba)[4]) {
  const __m256 two =
      _mm256_setr_ps(rgba[0], rgba[1], rgba[2], rgba[3], rgba[0], rgba[1], rgba[2], rgba[3]);
  size_t i = 0;
  for (; i + 2 <= pixel_count; i += 2) _mm256_storeu_ps(dst + 4 * i, two);
  if (i < pixel_count) std::memcpy(dst + 4 * i, rgba, sizeof rgba);
}
#endif

}  // namespace

void fill_pixels(float* dst, size_t pixel_count, const float (&rgba)[4], VectorIsa isa) {
#if defined(GLINT_IMAGE_AVX2)
  if (isa == VectorIsa::kAvx2) return fill_pixels_avx2(dst, pixel_count, rgba);
#endif
  (void)isa;
  for (size_t i = 0; i < pixel_count; ++i) std::memcpy(dst + 4 * i, rgba, sizeof rgba);
}

}  // namespace glint::image
