#include "glint/image/nonfinite.h"

#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace glint {

bool copy_and_find_nonfinite(const float* src, float* dst, size_t n) {
  size_t q = 0;
  uint32_t any = 0;
#if defined(__SSE2__)
  const __m128i exponent = _mm_set1_epi32(0x7f800000);
  __m128i bad = _mm_setzero_si128();
  for (; q + 4 <= n; q += 4) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + q));
    if (dst) _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + q), v);
    bad = _mm_or_si128(bad, _mm_cmpeq_epi32(_mm_and_si128(v, exponent), exponent));
  }
  any = uint32_t(_mm_movemask_epi8(bad));
#endif
  for (; q < n; ++q) {
    uint32_t bits;
    std::memcpy(&bits, &src[q], sizeof bits);
    if (dst) std::memcpy(&dst[q], &bits, sizeof bits);
    any |= uint32_t((bits & 0x7f800000u) == 0x7f800000u);
  }
  return any != 0;
}

}  // namespace glint
