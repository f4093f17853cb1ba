#include "glint/image/nonfinite.h"

#include <cstdint>
#include <cstring>

#include "image/wide_stores.h"

namespace glint::image {
namespace {

// The scalar tail (and the whole of it without SSE2).
uint32_t copy_and_find_scalar(const float* src, float* dst, size_t q, size_t n) {
  uint32_t any = 0;
  for (; q < n; ++q) {
    uint32_t bits;
    std::memcpy(&bits, &src[q], sizeof bits);
    if (dst) std::memcpy(&dst[q], &bits, sizeof bits);
    any |= uint32_t((bits & 0x7f800000u) == 0x7f800000u);
  }
  return any;
}

// With streaming stores, the floats [0, head) before dst's first `bytes`-byte boundary go
// through the scalar loop (all of them when dst is not even float-aligned, or the row short).
size_t stream_head(const float* dst, size_t n, uintptr_t bytes) {
  const uintptr_t a = reinterpret_cast<uintptr_t>(dst);
  if (a % sizeof(float) != 0) return n;
  const size_t head = size_t((bytes - a % bytes) % bytes) / sizeof(float);
  return head < n ? head : n;
}

#if defined(GLINT_IMAGE_AVX2)
// 32-byte loads and stores: on the Zen 5 VM glint is measured on, rows of the 4 MiB RGBA
// image copy about twice as fast as with 16-byte ones.
__attribute__((target("avx2"))) bool copy_and_find_avx2(const float* src, float* dst, size_t n,
                                                        bool stream) {
  size_t q = 0;
  const __m256i exponent = _mm256_set1_epi32(0x7f800000);
  __m256i bad = _mm256_setzero_si256();
  uint32_t head_bad = 0;
  if (stream && dst) {
    q = stream_head(dst, n, 32);
    head_bad = copy_and_find_scalar(src, dst, 0, q);
    for (; q + 8 <= n; q += 8) {
      const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(src + q));
      _mm256_stream_si256(reinterpret_cast<__m256i*>(dst + q), v);
      bad = _mm256_or_si256(bad, _mm256_cmpeq_epi32(_mm256_and_si256(v, exponent), exponent));
    }
  }
  for (; q + 8 <= n; q += 8) {
    const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(src + q));
    if (dst) _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + q), v);
    bad = _mm256_or_si256(bad, _mm256_cmpeq_epi32(_mm256_and_si256(v, exponent), exponent));
  }
  return (head_bad | uint32_t(_mm256_movemask_epi8(bad)) | copy_and_find_scalar(src, dst, q, n)) !=
         0;
}
#endif

}  // namespace

bool copy_and_find_nonfinite(const float* src, float* dst, size_t n, VectorIsa isa,
                             RowStores stores) {
  const bool stream = stores == RowStores::kStreaming && dst != nullptr;
#if defined(GLINT_IMAGE_AVX2)
  if (isa == VectorIsa::kAvx2) return copy_and_find_avx2(src, dst, n, stream);
#endif
  (void)isa;
  size_t q = 0;
  uint32_t any = 0;
#if defined(__SSE2__)
  const __m128i exponent = _mm_set1_epi32(0x7f800000);
  __m128i bad = _mm_setzero_si128();
  if (stream) {
    q = stream_head(dst, n, 16);
    any = copy_and_find_scalar(src, dst, 0, q);
    for (; q + 4 <= n; q += 4) {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + q));
      _mm_stream_si128(reinterpret_cast<__m128i*>(dst + q), v);
      bad = _mm_or_si128(bad, _mm_cmpeq_epi32(_mm_and_si128(v, exponent), exponent));
    }
  }
  for (; q + 4 <= n; q += 4) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + q));
    if (dst) _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + q), v);
    bad = _mm_or_si128(bad, _mm_cmpeq_epi32(_mm_and_si128(v, exponent), exponent));
  }
  any |= uint32_t(_mm_movemask_epi8(bad));
#else
  (void)stream;
#endif
  return (any | copy_and_find_scalar(src, dst, q, n)) != 0;
}

}  // namespace glint::image
