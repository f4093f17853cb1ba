#include "glint/image/fill_pixels.h"

#include <cstdint>
#include <cstring>

#include "image/wide_stores.h"

namespace glint::image {
namespace {

// Whether p is a multiple of `bytes` (a power of two).
bool aligned(const void* p, uintptr_t bytes) {
  return (reinterpret_cast<uintptr_t>(p) & (bytes - 1)) == 0;
}

#if defined(GLINT_IMAGE_AVX2)
__attribute__((target("avx2"))) void fill_pixels_avx2(float* dst, size_t pixel_count,
                                                      const float (&rgba)[4], bool stream) {
  const __m256 two =
      _mm256_setr_ps(rgba[0], rgba[1], rgba[2], rgba[3], rgba[0], rgba[1], rgba[2], rgba[3]);
  size_t i = 0;
  if (stream && aligned(dst, 16)) {  // a pixel of ordinary stores to the first 32-byte boundary
    if (!aligned(dst, 32) && pixel_count > 0) std::memcpy(dst + 4 * i++, rgba, sizeof rgba);
    for (; i + 2 <= pixel_count; i += 2) _mm256_stream_ps(dst + 4 * i, two);
  }
  for (; i + 2 <= pixel_count; i += 2) _mm256_storeu_ps(dst + 4 * i, two);
  if (i < pixel_count) std::memcpy(dst + 4 * i, rgba, sizeof rgba);
}
#endif

}  // namespace

void fill_pixels(float* dst, size_t pixel_count, const float (&rgba)[4], VectorIsa isa,
                 RowStores stores) {
  const bool stream = stores == RowStores::kStreaming;
#if defined(GLINT_IMAGE_AVX2)
  if (isa == VectorIsa::kAvx2) return fill_pixels_avx2(dst, pixel_count, rgba, stream);
#endif
  (void)isa;
  size_t i = 0;
#if defined(__SSE2__)
  if (stream && aligned(dst, 16)) {
    const __m128 one = _mm_loadu_ps(rgba);
    for (; i < pixel_count; ++i) _mm_stream_ps(dst + 4 * i, one);
  }
#endif
  (void)stream;
  for (; i < pixel_count; ++i) std::memcpy(dst + 4 * i, rgba, sizeof rgba);
}

}  // namespace glint::image
