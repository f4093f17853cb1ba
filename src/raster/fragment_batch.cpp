// The fragment batch: interpolation, depth test, shading and merge (see fragment_batch.h).

// Written to vectorize. GCC's -O2 uses only its "very cheap" vectorizer model, which leaves
// such loops scalar; ask for the normal one here. Safe for determinism: without -ffast-math
// the vectorizer does not reassociate float operations, so each lane computes exactly what the
// scalar code would. Before every include, as in coverage.cpp: a header's function defined
// before the pragma is not inlined into the code after it.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("tree-vectorize")
#endif

#include "raster/fragment_batch.h"

#include <algorithm>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(GLINT_HAVE_AVX2_PATH)
#include <immintrin.h>
#endif

namespace glint::raster::detail {
namespace {

// The per-fragment loops run over whole groups of eight (kLanes), padding included: a
// triangle of a few pixels gives a segment of four or five fragments, which a loop over its
// count would leave entirely to the vectorized loops' scalar remainder (one division at a
// time). Every lane computes what it would alone, so the fragments get the same bits whatever
// group they share; the padding lanes' results are never read, or are overwritten by the next
// segment's (the scratch arrays below have a group of slack for the last one's).
constexpr int kLanes = 8;
constexpr int kScratch = kFragmentBatch + kLanes;
static_assert(kFragmentBatch % kLanes == 0, "a padded count stays within the batch's arrays");
static_assert(kFragmentBatch <= 64, "the depth test's pass mask is one 64-bit word");
inline int padded(int count) { return (count + kLanes - 1) & ~(kLanes - 1); }
// Bits [lo, hi) of a 64-bit mask.
inline uint64_t lanes_between(int lo, int hi) {
  const uint64_t below_hi = hi >= 64 ? ~uint64_t(0) : (uint64_t(1) << hi) - 1;
  return below_hi & ~((uint64_t(1) << lo) - 1);
}
// Population count (SWAR: __builtin_popcountll is a libgcc call without POPCNT).
inline int popcount64(uint64_t v) {
  v = v - ((v >> 1) & 0x5555555555555555ull);
  v = (v & 0x3333333333333333ull) + ((v >> 2) & 0x3333333333333333ull);
  v = (v + (v >> 4)) & 0x0f0f0f0f0f0f0f0full;
  return int((v * 0x0101010101010101ull) >> 56);
}

#if defined(GLINT_HAVE_AVX2_PATH)
// The AVX2 build's first pass over one segment, one loop over its groups of eight lanes where
// the baseline makes three (barycentrics, depth, depth test): each group's b_i stay in
// registers from the divisions to the depth (they are stored only when a no-perspective
// varying reads them later), its stored depths are gathered by offsets made in int32 lanes
// (the baseline computes each fragment's 64-bit index and builds the register a lane at a
// time), and the divisions of one group overlap the gathers and compares of the one before.
// Every lane does the baseline's IEEE operations in its order: the same z, the same pass bits
// (tests/raster/determinism_test.cpp and state_test.cpp compare the two builds).
// Fragments [lo, hi) of triangle t, in groups from lo up to `end` (>= hi). Out: z, b (need_b)
// and offset[i] = px.index(x_i, y_i) - base over those groups; returns the pass bits of [lo, hi).
__attribute__((target("avx2"))) uint64_t interpolate_and_test_avx2(
    const TilePixels& px, DepthTest test, const SetupTriangle& t, const Candidates& c, int lo,
    int hi, int end, size_t base, bool need_b, float (*b)[kScratch], float* z, int32_t* offset) {
  const __m256 area = _mm256_set1_ps(float(t.area2));
  const bool flat_z = t.z[0] == t.z[1] && t.z[0] == t.z[2];
  const __m256 z0 = _mm256_set1_ps(t.z[0]), z1 = _mm256_set1_ps(t.z[1]),
               z2 = _mm256_set1_ps(t.z[2]);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  // The offsets from the pixel of index `base` (the batch's first fragment): a batch lies in
  // one tile, so |dx|, |dy| < kTileSize and dy * stride + dx fits int32 (flush checks stride).
  const int32_t bx = c.x[0], by = c.y[0];
  const __m256i stride = _mm256_set1_epi32(int32_t(px.stride));
  const __m256i bx8 = _mm256_set1_epi32(bx), by8 = _mm256_set1_epi32(by);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const float* depth = px.depth + base;
  uint64_t pass = 0;
  for (int i = lo; i < end; i += 8) {
    const __m256 b0 = _mm256_div_ps(_mm256_loadu_ps(c.e[0] + i), area);
    const __m256 b1 = _mm256_div_ps(_mm256_loadu_ps(c.e[1] + i), area);
    const __m256 b2 = _mm256_div_ps(_mm256_loadu_ps(c.e[2] + i), area);
    if (need_b) {
      _mm256_storeu_ps(b[0] + i, b0), _mm256_storeu_ps(b[1] + i, b1);
      _mm256_storeu_ps(b[2] + i, b2);
    }
    // min(max(zi, 0), 1) as the baseline's _mm_min_ps(1, _mm_max_ps(0, zi)).
    const __m256 zi =
        flat_z ? z0
               : _mm256_min_ps(
                     one, _mm256_max_ps(zero, _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(b0, z0),
                                                                          _mm256_mul_ps(b1, z1)),
                                                            _mm256_mul_ps(b2, z2))));
    _mm256_storeu_ps(z + i, zi);
    const __m256i dx =
        _mm256_sub_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(c.x + i)), bx8);
    const __m256i dy =
        _mm256_sub_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(c.y + i)), by8);
    const __m256i off = _mm256_add_epi32(_mm256_mullo_epi32(dy, stride), dx);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(offset + i), off);
    if (test == DepthTest::kAlways) continue;
    // Only the lanes [i, hi): the padding lanes' positions are stale, maybe outside the tile.
    const __m256i live = _mm256_cmpgt_epi32(_mm256_set1_epi32(hi - i), lane);
    const __m256 d = _mm256_mask_i32gather_ps(zero, depth, off, _mm256_castsi256_ps(live), 4);
    const __m256 ok = test == DepthTest::kLess        ? _mm256_cmp_ps(zi, d, _CMP_LT_OQ)
                      : test == DepthTest::kLessEqual ? _mm256_cmp_ps(zi, d, _CMP_LE_OQ)
                                                      : _mm256_cmp_ps(zi, d, _CMP_EQ_OQ);
    pass |= uint64_t(uint32_t(_mm256_movemask_ps(_mm256_and_ps(ok, _mm256_castsi256_ps(live)))))
            << i;
  }
  return test == DepthTest::kAlways ? lanes_between(lo, hi) : pass;
}
#endif

// The baseline's first pass over one segment, as interpolate_and_test_avx2 (without offsets).
uint64_t interpolate_and_test_baseline(const TilePixels& px, DepthTest test, const SetupTriangle& t,
                                       const Candidates& c, int lo, int hi, int end,
                                       float (*b)[kScratch], float* z) {
  const float area = float(t.area2);
  for (int i = lo; i < end; ++i) {
    b[0][i] = c.e[0][i] / area;
    b[1][i] = c.e[1][i] / area;
    b[2][i] = c.e[2][i] / area;
  }
  if (t.z[0] == t.z[1] && t.z[0] == t.z[2]) {
    for (int i = lo; i < end; ++i) z[i] = t.z[0];
  } else {
    int i = lo;
#if defined(__SSE2__)
    // min(max(zi, 0), 1) as std::min / std::max define it: max(zi, 0) = (zi < 0 ? 0 : zi) is
    // _mm_max_ps(0, zi) (which returns its second operand for -0 and NaN, as std::max does),
    // and min(x, 1) = (1 < x ? 1 : x) is _mm_min_ps(1, x).
    const __m128 z0 = _mm_set1_ps(t.z[0]), z1 = _mm_set1_ps(t.z[1]), z2 = _mm_set1_ps(t.z[2]);
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
    for (; i + 4 <= end; i += 4) {
      const __m128 zi = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_loadu_ps(b[0] + i), z0),
                                              _mm_mul_ps(_mm_loadu_ps(b[1] + i), z1)),
                                   _mm_mul_ps(_mm_loadu_ps(b[2] + i), z2));
      _mm_storeu_ps(z + i, _mm_min_ps(one, _mm_max_ps(zero, zi)));
    }
#endif
    for (; i < end; ++i) {
      const float zi = (b[0][i] * t.z[0] + b[1][i] * t.z[1]) + b[2][i] * t.z[2];
      z[i] = std::min(std::max(zi, 0.0f), 1.0f);
    }
  }
  if (test == DepthTest::kAlways) return lanes_between(lo, hi);
  const float* depth = px.depth;
  auto stored = [&](int i) { return depth[px.index(c.x[i], c.y[i])]; };
  uint64_t pass = 0;
  int q = lo;
#if defined(__SSE2__)
  for (; q + 4 <= hi; q += 4) {
    const __m128 zq = _mm_loadu_ps(z + q);
    const __m128 d = _mm_setr_ps(stored(q), stored(q + 1), stored(q + 2), stored(q + 3));
    const __m128 ok = test == DepthTest::kLess        ? _mm_cmplt_ps(zq, d)
                      : test == DepthTest::kLessEqual ? _mm_cmple_ps(zq, d)
                                                      : _mm_cmpeq_ps(zq, d);
    pass |= uint64_t(_mm_movemask_ps(ok)) << q;
  }
#endif
  for (; q < hi; ++q) {
    const float d = stored(q);
    const bool ok = test == DepthTest::kLess        ? z[q] < d
                    : test == DepthTest::kLessEqual ? z[q] <= d
                                                    : z[q] == d;
    pass |= uint64_t(ok) << q;
  }
  return pass;
}

#if defined(GLINT_HAVE_AVX2_PATH)
// fill_primitive below, eight at a time.
__attribute__((target("avx2"))) inline void fill_primitive_avx2(int lo, int hi,
                                                                const SetupTriangle& t,
                                                                int32_t* primitive,
                                                                uint8_t* front_facing) {
  const uint64_t facing8 = t.front_facing ? 0x0101010101010101ull : 0u;
  const __m256i p8 = _mm256_set1_epi32(t.primitive);
  for (int i = lo; i < hi; i += 8) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(primitive + i), p8);
    std::memcpy(front_facing + i, &facing8, 8);
  }
}
#endif

// The primitive and facing of fragments [lo, hi), four at a time in order: the last group's
// lanes past hi (in the arrays' slack) are the next segment's, written again by it.
inline void fill_primitive(int lo, int hi, const SetupTriangle& t, int32_t* primitive,
                           uint8_t* front_facing) {
  const uint32_t facing4 = t.front_facing ? 0x01010101u : 0u;
#if defined(__SSE2__)
  const __m128i p4 = _mm_set1_epi32(t.primitive);
  for (int i = lo; i < hi; i += 4) {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(primitive + i), p4);
    std::memcpy(front_facing + i, &facing4, 4);
  }
#else
  for (int i = lo; i < hi; i += 4) {
    for (int k = 0; k < 4; ++k) primitive[i + k] = t.primitive;
    std::memcpy(front_facing + i, &facing4, 4);
  }
#endif
}

// A varying's interpolation from triangle t: 0 a value (flat, or equal at the three
// vertices: exactly that value, since the weights' float sum is only nearly 1), 1 perspective,
// 2 not.
inline int varying_kind(const SetupTriangle& t, Interpolation mode, int k) {
  if (mode == Interpolation::kFlat) return 0;
  const float a = t.var[0][k], e = t.var[1][k], f = t.var[2][k];
  if (a == e && a == f) return 0;
  return mode == Interpolation::kPerspective ? 1 : 2;
}
inline float varying_value(const SetupTriangle& t, Interpolation mode, int k) {
  return mode == Interpolation::kFlat ? t.flat[k] : t.var[0][k];
}

#if defined(GLINT_HAVE_AVX2_PATH)
// The AVX2 build's SoA varyings of the survivors [lo, end) of triangle t: the perspective
// weights b'_i of a group of eight made and used in registers, every varying of the group
// written before the next group (the baseline stores b' for the segment, then makes each
// varying in a pass of its own). Groups lie on the batch's grid of eight (var's rows are
// kFragmentBatch long, with no slack for a padded group); a group the segment shares keeps
// the other lanes' values. The same operations per lane as the baseline's loops.
__attribute__((target("avx2"))) void varyings_soa_avx2(const SetupTriangle& t,
                                                       const VaryingLayout& layout,
                                                       const Candidates& c, int lo, int end,
                                                       const float (*b)[kScratch], float* var) {
  int kind[kMaxVaryings];
  __m256 v0[kMaxVaryings], v1[kMaxVaryings], v2[kMaxVaryings];
  bool any_perspective = false;
  for (int k = 0; k < layout.count; ++k) {
    kind[k] = varying_kind(t, layout.modes[k], k);
    any_perspective |= kind[k] == 1;
    v0[k] = _mm256_set1_ps(kind[k] == 0 ? varying_value(t, layout.modes[k], k) : t.var[0][k]);
    if (kind[k] != 0) v1[k] = _mm256_set1_ps(t.var[1][k]), v2[k] = _mm256_set1_ps(t.var[2][k]);
  }
  const __m256 iw0 = _mm256_set1_ps(t.inv_w[0]), iw1 = _mm256_set1_ps(t.inv_w[1]),
               iw2 = _mm256_set1_ps(t.inv_w[2]);
  const int first = lo & ~(kLanes - 1);
  const __m256i lo8 = _mm256_set1_epi32(lo), end8 = _mm256_set1_epi32(end);
  __m256i at =
      _mm256_add_epi32(_mm256_set1_epi32(first), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  for (int i = first; i < end; i += kLanes, at = _mm256_add_epi32(at, _mm256_set1_epi32(kLanes))) {
    const bool whole = i >= lo && i + kLanes <= end;
    __m256 p0 = _mm256_setzero_ps(), p1 = p0, p2 = p0;
    if (any_perspective) {
      const __m256 q0 = _mm256_mul_ps(_mm256_loadu_ps(c.e[0] + i), iw0);
      const __m256 q1 = _mm256_mul_ps(_mm256_loadu_ps(c.e[1] + i), iw1);
      const __m256 q2 = _mm256_mul_ps(_mm256_loadu_ps(c.e[2] + i), iw2);
      const __m256 sum = _mm256_add_ps(_mm256_add_ps(q0, q1), q2);
      p0 = _mm256_div_ps(q0, sum), p1 = _mm256_div_ps(q1, sum), p2 = _mm256_div_ps(q2, sum);
    }
    for (int k = 0; k < layout.count; ++k) {
      float* out = var + k * kFragmentBatch + i;
      __m256 v = v0[k];
      if (kind[k] != 0) {
        const __m256 w0 = kind[k] == 1 ? p0 : _mm256_load_ps(b[0] + i);
        const __m256 w1 = kind[k] == 1 ? p1 : _mm256_load_ps(b[1] + i);
        const __m256 w2 = kind[k] == 1 ? p2 : _mm256_load_ps(b[2] + i);
        v = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(w0, v0[k]), _mm256_mul_ps(w1, v1[k])),
                          _mm256_mul_ps(w2, v2[k]));
      }
      if (whole) {
        _mm256_store_ps(out, v);
      } else {  // the lanes of [lo, end) only
        const __m256 mine = _mm256_castsi256_ps(
            _mm256_andnot_si256(_mm256_cmpgt_epi32(lo8, at), _mm256_cmpgt_epi32(end8, at)));
        _mm256_store_ps(out, _mm256_blendv_ps(_mm256_load_ps(out), v, mine));
      }
    }
  }
}
#endif

// The baseline's varyings of the survivors [lo, end) of triangle t, AoS or SoA.
void varyings_baseline(const SetupTriangle& t, const VaryingLayout& layout, const Candidates& c,
                       int lo, int end, const float (*b)[kScratch], bool soa, float* var) {
  bool any_perspective = false;
  for (int k = 0; k < layout.count; ++k)
    any_perspective |= layout.modes[k] == Interpolation::kPerspective;
  alignas(64) float bp[3][kFragmentBatch];
  if (any_perspective) {
    for (int i = lo; i < end; ++i) {
      const float q0 = c.e[0][i] * t.inv_w[0], q1 = c.e[1][i] * t.inv_w[1],
                  q2 = c.e[2][i] * t.inv_w[2];
      const float s = (q0 + q1) + q2;
      bp[0][i] = q0 / s, bp[1][i] = q1 / s, bp[2][i] = q2 / s;
    }
  }
  const int stride = soa ? 1 : kMaxVaryings;
  for (int k = 0; k < layout.count; ++k) {
    float* out = soa ? var + k * kFragmentBatch : var + k;
    const int kind = varying_kind(t, layout.modes[k], k);
    if (kind == 0) {
      const float v = varying_value(t, layout.modes[k], k);
      for (int i = lo; i < end; ++i) out[i * stride] = v;
      continue;
    }
    const float v0 = t.var[0][k], v1 = t.var[1][k], v2 = t.var[2][k];
    if (kind == 1) {
      for (int i = lo; i < end; ++i)
        out[i * stride] = (bp[0][i] * v0 + bp[1][i] * v1) + bp[2][i] * v2;
    } else {
      for (int i = lo; i < end; ++i) out[i * stride] = (b[0][i] * v0 + b[1][i] * v1) + b[2][i] * v2;
    }
  }
}

// Output merge of the m shaded fragments; the state's switches hoisted out of the
// per-fragment loop. Fragment i's pixel is base + offset[i] where offset is given (the AVX2
// build), else px.index(xs[i], ys[i]). (Not part of the flush_body template, so that
// tools/check_exhaustive.py names the function of the blend switch.)
[[gnu::always_inline]] inline void merge(const TilePixels& px, const PipelineState& st, int m,
                                         const uint8_t* keep, const glm::vec4* color,
                                         const float* z, const int32_t* xs, const int32_t* ys,
                                         const int32_t* offset, size_t base) {
  float* depth_out = st.depth_write ? px.depth : nullptr;
  glm::vec4* out = px.color;
  auto each = [&](auto blend) {
    for (int i = 0; i < m; ++i) {
      if (!keep[i]) continue;
      const size_t p = offset ? base + size_t(ptrdiff_t(offset[i])) : px.index(xs[i], ys[i]);
      if (depth_out) depth_out[p] = z[i];
      blend(out[p], color[i]);
    }
  };
  switch (st.blend) {
    case BlendMode::kReplace:
      each([](glm::vec4& dst, const glm::vec4& src) { dst = src; });
      break;
    case BlendMode::kAdd:
      each([](glm::vec4& dst, const glm::vec4& src) { dst = dst + src; });
      break;
    case BlendMode::kPremultipliedOver:
      each([](glm::vec4& dst, const glm::vec4& src) {
        const float f = 1.0f - src.a;
        dst = glm::vec4(src.r + f * dst.r, src.g + f * dst.g, src.b + f * dst.b, src.a + f * dst.a);
      });
      break;
  }
}

// Interpolation, depth test, shading and merge of one batch of candidates.
//
// Barycentrics. Screen-space b_i = E_i / area2, a division, so that b_i is exactly 1 at
// vertex i and exactly 0 on the edge opposite it (E_i == 0 there, an integer). Depth is
// z = (b0 z0 + b1 z1) + b2 z2 (screen-linear, as z/w must be), clamped to [0, 1].
// Perspective-correct b'_i = q_i / (q0 + q1 + q2) with q_i = E_i / w_i (the 1/area2 cancels);
// also exact at vertices and zero on the opposite edge. A varying is then
// (b0 v0 + b1 v1) + b2 v2 with b' (perspective), b (no-perspective), or the provoking vertex's
// value (flat). On an edge shared by two triangles only the edge's two vertices contribute.
// A quantity equal at the three vertices is that value exactly (the weights' float sum is
// only nearly 1), so a constant depth or varying stays bit-exact.
//
// Early depth test. The test runs before the pixel shader and only the fragments that pass
// are shaded. That is exact, not an approximation: the pixel shader cannot write depth, so the
// test's outcome is the same before or after shading; where the draw writes and tests depth
// the batch holds each pixel at most once (TileJob::one_per_pixel) and nothing else writes
// those pixels until the batch is merged, so the stored depth it compares with is the one a
// late test would see; a fragment the shader then discards (keep == 0) writes neither depth
// nor colour, exactly as after a late test. Without a depth write, or without a test, no
// fragment's test depends on another's, and the merge applies the colours in order.
//
// kWide: the AVX2 build, whose first pass and SoA varyings are the fused loops above and whose
// merge addresses the pixels by the first pass's offsets; the baseline keeps the loops above.
template <bool kWide>
[[gnu::always_inline]] inline void flush_body(const TileJob& job, Candidates& c, int64_t& shaded) {
  const int n = c.n, segments = c.segments;
  c.n = 0, c.segments = 0;
  c.begin[segments] = n;
  const TilePixels& px = job.pixels;
  const DepthTest test = job.state.depth_test;
  const VaryingLayout& layout = *job.layout;

  // b only when a no-perspective varying reads it after the depth test.
  bool need_b = false;  // (the baseline's first pass stores b always: its depth reads it)
  for (int k = 0; k < layout.count; ++k) need_b |= layout.modes[k] == Interpolation::kNoPerspective;
  alignas(64) float b[3][kScratch];
  alignas(64) float z[kScratch];
  // kWide: the pixel of fragment i is base + offset[i] (the batch's first fragment's pixel).
  const size_t base = kWide ? px.index(c.x[0], c.y[0]) : 0;
  alignas(64) int32_t offset[kScratch];
  uint64_t pass = 0;  // bit i set when fragment i passes
  for (int s = 0; s < segments; ++s) {
    const int lo = c.begin[s], hi = c.begin[s + 1];
    if (lo == hi) continue;
    // The last non-empty segment's groups run to the batch's padded end, for the survivors'
    // loops below (an empty segment may follow it: the one open when the batch filled).
    const int end = hi == n ? padded(n) : hi;
    const SetupTriangle& t = *c.tri[s];
    uint64_t mine;
#if defined(GLINT_HAVE_AVX2_PATH)
    if constexpr (kWide)
      mine = interpolate_and_test_avx2(px, test, t, c, lo, hi, end, base, need_b, b, z, offset);
    else
#endif
      mine = interpolate_and_test_baseline(px, test, t, c, lo, hi, end, b, z);
    pass |= mine;
  }
  const int m = popcount64(pass);
  if (m == 0) return;
  // The survivors' segments: segment s's are [kept[s], kept[s + 1]).
  int kept[kFragmentBatch + 2];
  kept[0] = 0, kept[segments] = m;
  for (int s = 1; s < segments; ++s) kept[s] = popcount64(pass & lanes_between(0, c.begin[s]));
  // Compacting the survivors to the front of the arrays (skipped when all pass).
  alignas(64) int32_t xs_kept[kFragmentBatch], ys_kept[kFragmentBatch];
  const int32_t* xs = c.x;  // the survivors' positions: the candidates' own when all pass
  const int32_t* ys = c.y;
  if (m < n) {
    xs = xs_kept, ys = ys_kept;
    int j = 0;
    for (int i = 0; i < n; ++i) {
      if (!((pass >> i) & 1)) continue;
      xs_kept[j] = c.x[i], ys_kept[j] = c.y[i], z[j] = z[i];
      if constexpr (kWide) offset[j] = offset[i];
      c.e[0][j] = c.e[0][i], c.e[1][j] = c.e[1][i], c.e[2][j] = c.e[2][i];
      if (need_b) b[0][j] = b[0][i], b[1][j] = b[1][i], b[2][j] = b[2][i];
      ++j;
    }
  }

  // Varyings and the primitive's values, segment by segment; the last segment's loops run to
  // m_pad: [m, m_pad) hold finite stale values.
  const int m_pad = padded(m);
  // AoS: var[i * kMaxVaryings + k]; SoA: var[k * kFragmentBatch + i]. The same values.
  alignas(64) float var[kFragmentBatch * kMaxVaryings];
  alignas(64) int32_t primitive[kScratch];
  alignas(64) uint8_t front_facing[kScratch];
  const bool soa = job.soa;
  for (int s = 0; s < segments; ++s) {
    const int lo = kept[s], hi = kept[s + 1];
    const int end = s + 1 == segments ? m_pad : hi;
    if (lo == end) continue;
    const SetupTriangle& t = *c.tri[s];
#if defined(GLINT_HAVE_AVX2_PATH)
    if constexpr (kWide)
      fill_primitive_avx2(lo, hi, t, primitive, front_facing);
    else
#endif
      fill_primitive(lo, hi, t, primitive, front_facing);
    if (layout.count == 0) continue;
#if defined(GLINT_HAVE_AVX2_PATH)
    if constexpr (kWide) {
      if (soa) {
        varyings_soa_avx2(t, layout, c, lo, end, b, var);
        continue;
      }
    }
#endif
    varyings_baseline(t, layout, c, lo, end, b, soa, var);
  }

  FragmentBatch batch;
  batch.count = m;
  batch.x = xs;
  batch.y = ys;
  batch.depth = z;
  batch.varyings = soa ? nullptr : var;
  batch.varyings_soa = soa ? var : nullptr;
  batch.primitive = primitive;
  batch.front_facing = front_facing;
  batch.isa = job.isa;
  glm::vec4 color[kFragmentBatch];
  uint8_t keep[kFragmentBatch];
  job.shader->shade_pixels(batch, color, keep);
  shaded += m;

  merge(px, job.state, m, keep, color, z, xs, ys, kWide ? offset : nullptr, base);
}

// flush_body compiled twice: for the baseline x86-64 (SSE2) and, where the CPU has it, for
// AVX2, whose eight lanes run the batch loops above (barycentrics, depth, the perspective
// weights, varyings) in half the instructions. Without FMA contraction or reassociation each
// lane does the IEEE operations the scalar loop does, so both give the same bits
// (tests/raster/determinism_test.cpp renders with both and compares).
void flush_baseline(const TileJob& job, Candidates& c, int64_t& shaded) {
  flush_body<false>(job, c, shaded);
}
#if defined(GLINT_HAVE_AVX2_PATH)
__attribute__((target("avx2"))) void flush_avx2(const TileJob& job, Candidates& c,
                                                int64_t& shaded) {
  flush_body<true>(job, c, shaded);
}
#endif

}  // namespace

void flush(const TileJob& job, Candidates& c, int64_t& shaded) {
#if defined(GLINT_HAVE_AVX2_PATH)
  // The AVX2 build's int32 pixel offsets need a row stride below 2^24 (a batch's rows are
  // within kTileSize of its first, so every offset is then below 2^31 in magnitude).
  if (job.isa == VectorIsa::kAvx2 && job.pixels.stride < (size_t(1) << 24))
    return flush_avx2(job, c, shaded);
#endif
  flush_baseline(job, c, shaded);
}

}  // namespace glint::raster::detail
