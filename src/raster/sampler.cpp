// The texture sampler (see sampler.h for the conventions and the order of operations).
#include "glint/raster/sampler.h"

#include <bit>
#include <cmath>
#include <cstdint>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "glint/core/error.h"

namespace glint::raster {
namespace {

// |texel coordinate| is clamped to 2^30 before conversion to an integer (beyond it a float
// has no fractional bits left, and the conversion would overflow). NaN becomes 0.
inline float sanitize(float t) {
  if (!(t == t)) return 0.0f;
  constexpr float kLimit = 1073741824.0f;  // 2^30
  return t < -kLimit ? -kLimit : (t > kLimit ? kLimit : t);
}

// std::floor of a sanitized coordinate (|t| <= 2^30), without the libm call the baseline
// x86-64 target makes for it (roundss is SSE4.1): truncate, step down when that went up, and
// keep floor's signed zero (floor(-0) = -0).
inline float floor_sanitized(float t) {
  float f = float(int32_t(t));
  if (f > t) f -= 1.0f;
  if (f == 0.0f) f = std::copysign(0.0f, t);
  return f;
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
  const size_t k = size_t(j) * tex.width + size_t(i);
  return tex.gray.empty() ? tex.texels[k] : glm::vec4(tex.gray[k]);
}

// One sample, after the texture's validity has been checked (sample, sample_batch).
[[gnu::always_inline]] inline glm::vec4 sample_checked(const Texture& texture,
                                                       const SamplerState& state, float u,
                                                       float v) {
  const float w = float(texture.width), h = float(texture.height);
  if (state.filter == Filter::kNearest) {
    // The texel whose square contains (u w, v h): floor(u w). A coordinate exactly between
    // two texel centres' midpoint, i.e. on a texel boundary, picks the higher texel.
    const int64_t i = int64_t(floor_sanitized(sanitize(u * w)));
    const int64_t j = int64_t(floor_sanitized(sanitize(v * h)));
    return fetch(texture, state, address(i, texture.width, state.address_u),
                 address(j, texture.height, state.address_v));
  }
  // Bilinear, in this order: x = u w - 0.5; x0 = floor(x); fx = x - x0 (same for y);
  // top = t00 (1 - fx) + t10 fx; bottom = t01 (1 - fx) + t11 fx; result = top (1 - fy) +
  // bottom fy, per component, each product and sum rounded to float (no FMA).
  const float x = sanitize(u * w - 0.5f), y = sanitize(v * h - 0.5f);
  const float x0 = floor_sanitized(x), y0 = floor_sanitized(y);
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

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define GLINT_SAMPLER_AVX2 1
// sample_batch's gray-border-bilinear loop, eight samples at a time, samples [0, count - count
// % 8); the caller does the rest. Each lane does the scalar loop's operations: the same
// products and sums in the same order; sanitize as compare-and-blend (NaN to 0, then the
// clamp, as min and max on a non-NaN value); floor_sanitized as roundps toward -inf (the same
// for |t| <= 2^30, signed zero included); the taps as gathers of the in-range texels over a
// vector of the border value.
#define GLINT_AVX2 __attribute__((target("avx2"), always_inline)) inline
GLINT_AVX2 __m256 sanitize8(__m256 t) {
  t = _mm256_andnot_ps(_mm256_cmp_ps(t, t, _CMP_UNORD_Q), t);  // NaN -> +0
  return _mm256_max_ps(_mm256_set1_ps(-1073741824.0f),
                       _mm256_min_ps(_mm256_set1_ps(1073741824.0f), t));
}
// Lanes with 0 <= i < size (signed compares; i is at most 2^30 + 1).
GLINT_AVX2 __m256i inside8(__m256i i, __m256i size) {
  return _mm256_andnot_si256(_mm256_cmpgt_epi32(_mm256_setzero_si256(), i),
                             _mm256_cmpgt_epi32(size, i));
}
// Texel row + i where both indices are in range, else the border.
GLINT_AVX2 __m256 tap8(const float* gray, __m256 border, __m256i row, __m256i i, __m256i in_row,
                       __m256i in_i) {
  return _mm256_mask_i32gather_ps(border, gray, _mm256_add_epi32(row, i),
                                  _mm256_castsi256_ps(_mm256_and_si256(in_row, in_i)), 4);
}
// The texel pairs (index, index + 1) of the lanes whose row is in range (in_row), the
// border's pair elsewhere: p the first texel of each lane's pair, q the second. Eight 64-bit
// loads, not gathers: on this EPYC a gather of four 64-bit pairs cost as much as one of eight
// floats (the sampler's share of the 512 x 512 sphere's samples stayed 11 %; with the loads,
// 8.7 %). Packed as lanes (0, 1, 4, 5) and (2, 3, 6, 7), so that the two unpacking shuffles
// give the lanes back in order.
GLINT_AVX2 void pairs8(const float* gray, __m256 border, __m256i index, __m256i in_row, __m256& p,
                       __m256& q) {
  alignas(32) int32_t at[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(at), index);
  const unsigned live = unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(in_row)));
  alignas(8) float border_pair[2];
  _mm_storel_pi(reinterpret_cast<__m64*>(border_pair), _mm256_castps256_ps128(border));
  auto pair = [&](int k) __attribute__((target("avx2"))) {
    const float* src = (live >> k & 1) ? gray + at[k] : border_pair;
    return _mm_loadl_epi64(reinterpret_cast<const __m128i*>(src));
  };
  auto two = [&](int k) __attribute__((target("avx2"))) {
    return _mm_unpacklo_epi64(pair(k), pair(k + 1));
  };
  const __m256 a = _mm256_castsi256_ps(_mm256_setr_m128i(two(0), two(4)));
  const __m256 c = _mm256_castsi256_ps(_mm256_setr_m128i(two(2), two(6)));
  p = _mm256_shuffle_ps(a, c, 0x88);
  q = _mm256_shuffle_ps(a, c, 0xdd);
}
#undef GLINT_AVX2

__attribute__((target("avx2"))) int sample_gray_border_avx2(const float* gray, int tw, int th,
                                                            float border, int count, const float* u,
                                                            const float* v, float* out) {
  const __m256 w = _mm256_set1_ps(float(tw)), h = _mm256_set1_ps(float(th));
  const __m256 half = _mm256_set1_ps(0.5f), one = _mm256_set1_ps(1.0f);
  const __m256 b = _mm256_set1_ps(border);
  const __m256i width = _mm256_set1_epi32(tw), height = _mm256_set1_epi32(th);
  const __m256i one_i = _mm256_set1_epi32(1), last_pair = _mm256_set1_epi32(tw - 2);
  int k = 0;
  for (; k + 8 <= count; k += 8) {
    const __m256 x = sanitize8(_mm256_sub_ps(_mm256_mul_ps(_mm256_loadu_ps(u + k), w), half));
    const __m256 y = sanitize8(_mm256_sub_ps(_mm256_mul_ps(_mm256_loadu_ps(v + k), h), half));
    const __m256 x0 = _mm256_floor_ps(x), y0 = _mm256_floor_ps(y);
    const __m256 fx = _mm256_sub_ps(x, x0), fy = _mm256_sub_ps(y, y0);
    const __m256i i0 = _mm256_cvttps_epi32(x0), j0 = _mm256_cvttps_epi32(y0);
    const __m256i i1 = _mm256_add_epi32(i0, one_i), j1 = _mm256_add_epi32(j0, one_i);
    const __m256i in_i0 = inside8(i0, width), in_i1 = inside8(i1, width);
    const __m256i in_j0 = inside8(j0, height), in_j1 = inside8(j1, height);
    const __m256i row0 = _mm256_mullo_epi32(j0, width), row1 = _mm256_mullo_epi32(j1, width);
    __m256 t00, t10, t01, t11;
    if (tw >= 2) {
      // Each row's two taps as one 64-bit load: the pair at column c = clamp(i0, 0, tw - 2),
      // always inside the row, then each tap picked from it (i0 == c: the pair is (t0, t1);
      // i0 == -1: t1 is the pair's first; i0 == tw - 1: t0 is its second) or the border where
      // its column is outside. The same texels as four gathers of single taps, in half the
      // loads.
      const __m256i c = _mm256_min_epi32(_mm256_max_epi32(i0, _mm256_setzero_si256()), last_pair);
      const __m256 at_c = _mm256_castsi256_ps(_mm256_cmpeq_epi32(i0, c));
      __m256 p0, q0, p1, q1;
      pairs8(gray, b, _mm256_add_epi32(row0, c), in_j0, p0, q0);
      pairs8(gray, b, _mm256_add_epi32(row1, c), in_j1, p1, q1);
      const __m256 ok0 = _mm256_castsi256_ps(in_i0), ok1 = _mm256_castsi256_ps(in_i1);
      t00 = _mm256_blendv_ps(b, _mm256_blendv_ps(q0, p0, at_c), ok0);
      t10 = _mm256_blendv_ps(b, _mm256_blendv_ps(p0, q0, at_c), ok1);
      t01 = _mm256_blendv_ps(b, _mm256_blendv_ps(q1, p1, at_c), ok0);
      t11 = _mm256_blendv_ps(b, _mm256_blendv_ps(p1, q1, at_c), ok1);
    } else {
      t00 = tap8(gray, b, row0, i0, in_j0, in_i0);
      t10 = tap8(gray, b, row0, i1, in_j0, in_i1);
      t01 = tap8(gray, b, row1, i0, in_j1, in_i0);
      t11 = tap8(gray, b, row1, i1, in_j1, in_i1);
    }
    const __m256 gx = _mm256_sub_ps(one, fx), gy = _mm256_sub_ps(one, fy);
    const __m256 top = _mm256_add_ps(_mm256_mul_ps(t00, gx), _mm256_mul_ps(t10, fx));
    const __m256 bottom = _mm256_add_ps(_mm256_mul_ps(t01, gx), _mm256_mul_ps(t11, fx));
    _mm256_storeu_ps(out + k, _mm256_add_ps(_mm256_mul_ps(top, gy), _mm256_mul_ps(bottom, fy)));
  }
  return k;
}
#endif

void check_texture(const Texture& texture) {
  const size_t n = size_t(texture.width) * size_t(texture.height);
  GLINT_CHECK(texture.width > 0 && texture.height > 0 &&
              (texture.gray.empty() ? texture.texels.size() == n
                                    : texture.gray.size() == n && texture.texels.empty()));
}

}  // namespace

glm::vec4 sample(const Texture& texture, const SamplerState& state, glm::vec2 uv) {
  check_texture(texture);
  return sample_checked(texture, state, uv.x, uv.y);
}

bool is_gray_case(const Texture& texture, const SamplerState& state) {
  const glm::vec4 b = state.border;
  auto bits = [](float x) { return std::bit_cast<uint32_t>(x); };  // -0 and +0 differ here
  return state.filter == Filter::kBilinear && state.address_u == AddressMode::kBorder &&
         state.address_v == AddressMode::kBorder && !texture.gray.empty() &&
         bits(b.r) == bits(b.g) && bits(b.r) == bits(b.b) && bits(b.r) == bits(b.a);
}

void sample_batch_gray(const Texture& texture, const SamplerState& state, int count, const float* u,
                       const float* v, float* out, VectorIsa isa) {
  check_texture(texture);
  GLINT_CHECK(is_gray_case(texture, state));
  // sample_checked with the switches resolved. Every tap is (g, g, g, g) (a gray texel or an
  // equal-channel border), so the four channels are the same computation on the same
  // operands; it is done once, on the red channel's operands.
  const float* gray = texture.gray.data();
  const float border = state.border.r;
  const int64_t tw = texture.width, th = texture.height;
  const float w = float(texture.width), h = float(texture.height);
  auto tap = [&](int64_t i, int64_t j) {
    return i < 0 || i >= tw || j < 0 || j >= th ? border : gray[j * tw + i];
  };
  int k = 0;
#if GLINT_SAMPLER_AVX2
  if (isa == VectorIsa::kAvx2)
    k = sample_gray_border_avx2(gray, texture.width, texture.height, border, count, u, v, out);
#endif
  (void)isa;
  for (; k < count; ++k) {
    const float x = sanitize(u[k] * w - 0.5f), y = sanitize(v[k] * h - 0.5f);
    const float x0 = floor_sanitized(x), y0 = floor_sanitized(y);
    const float fx = x - x0, fy = y - y0;
    const int64_t i0 = int64_t(x0), j0 = int64_t(y0);
    const float t00 = tap(i0, j0), t10 = tap(i0 + 1, j0);
    const float t01 = tap(i0, j0 + 1), t11 = tap(i0 + 1, j0 + 1);
    const float top = t00 * (1.0f - fx) + t10 * fx;
    const float bottom = t01 * (1.0f - fx) + t11 * fx;
    out[k] = top * (1.0f - fy) + bottom * fy;
  }
}

void sample_batch(const Texture& texture, const SamplerState& state, int count, const float* u,
                  const float* v, glm::vec4* out, VectorIsa isa) {
  check_texture(texture);
  if (is_gray_case(texture, state)) {
    // The highlight shader's case: one channel sampled, then copied to the four.
    constexpr int kChunk = 64;
    for (int k = 0; k < count; k += kChunk) {
      const int n = count - k < kChunk ? count - k : kChunk;
      float g[kChunk];
      sample_batch_gray(texture, state, n, u + k, v + k, g, isa);
      for (int q = 0; q < n; ++q) out[k + q] = glm::vec4(g[q]);
    }
    return;
  }
  for (int i = 0; i < count; ++i) out[i] = sample_checked(texture, state, u[i], v[i]);
}

}  // namespace glint::raster
