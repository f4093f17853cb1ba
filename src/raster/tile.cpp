// Binning and per-tile rasterization, interpolation, depth, shading, merge (see tile.h).
#include "raster/tile.h"

// The batch loops below (barycentrics, depth, varyings) are written to vectorize. GCC's -O2
// uses only its "very cheap" vectorizer model, which leaves them scalar; ask for the normal
// one here. Safe for determinism: without -ffast-math the vectorizer does not reassociate
// float operations, so each lane computes exactly what the scalar code would.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("tree-vectorize")
#endif

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(GLINT_HAVE_AVX2_PATH)
#include <immintrin.h>
#endif

namespace glint::raster::detail {
namespace {

// One edge function E(p) = dX (Y_p - Y_a) - dY (X_p - X_a) of the directed edge a -> b, positive
// inside a triangle of positive area2 (window space, y down, i.e. clockwise on screen).
// Direct3D 11 top-left rule for such a triangle: an edge is "top" when it is horizontal and
// runs right (dY == 0, dX > 0: the interior is below it), "left" when it runs up (dY < 0).
// A pixel centre is inside iff E > 0 on every edge, or E == 0 on a top or left edge; in
// integers, iff E - bias >= 0 with bias = 0 on top-left edges and 1 elsewhere. Since the
// shared edge of two triangles is traversed in opposite directions by them, exactly one of
// the two counts it as top-left: a centre on it belongs to exactly one triangle.
struct Edge {
  int64_t value;   // E(p) - bias at the first pixel centre of the walk
  int64_t step_x;  // E(p + (1 pixel, 0)) - E(p) = -dY * 256
  int64_t step_y;  // E(p + (0, 1 pixel)) - E(p) = dX * 256
  int64_t bias;
};

inline Edge make_edge(int32_t ax, int32_t ay, int32_t bx, int32_t by, int64_t px, int64_t py) {
  const int64_t dx = int64_t(bx) - ax, dy = int64_t(by) - ay;
  const bool top_left = dy < 0 || (dy == 0 && dx > 0);
  Edge e;
  e.bias = top_left ? 0 : 1;
  e.value = dx * (py - ay) - dy * (px - ax) - e.bias;
  e.step_x = -dy * kSubpixelScale;
  e.step_y = dx * kSubpixelScale;
  return e;
}

// Edge i of a triangle is opposite vertex i: from vertex i+1 to vertex i+2. Its E at a point
// is then twice the area of the sub-triangle (p, v[i+1], v[i+2]), i.e. area2 * b_i, b_i
// the screen-space barycentric coordinate of vertex i (E_i(v_i) == area2 exactly).
inline Edge triangle_edge(const SetupTriangle& t, int i, int64_t px, int64_t py) {
  const int a = (i + 1) % 3, b = (i + 2) % 3;
  return make_edge(t.X[a], t.Y[a], t.X[b], t.Y[b], px, py);
}

// Boxes at most this many pixels wide are scanned pixel by pixel; wider ones find each row's
// span from the edges' crossings. Both give the same fragments in the same order.
constexpr int32_t kScanWidth = 12;

inline int64_t pixel_centre(int32_t i) { return int64_t(i) * kSubpixelScale + kSubpixelHalf; }

// Fragments of one triangle gathered for a batch (before the depth test).
struct Candidates {
  int n = 0;
  // Seven entries of slack after the batch: fragments are appended up to eight at a time.
  int32_t x[kFragmentBatch + 7], y[kFragmentBatch + 7];
  float e[3][kFragmentBatch + 7];  // unbiased edge functions, as float
};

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
// test's outcome is the same before or after shading; the batch holds each pixel at most once
// (one triangle) and nothing else writes those pixels until the batch is merged, so the stored
// depth it compares with is the one a late test would see; a fragment the shader then
// discards (keep == 0) writes neither depth nor colour, exactly as after a late test.
[[gnu::always_inline]] inline void flush_body(const TileJob& job, const SetupTriangle& t,
                                              Candidates& c, int64_t& shaded) {
  const int n = c.n;
  c.n = 0;
  const TilePixels& px = job.pixels;
  const PipelineState& st = job.state;
  const float area = float(t.area2);

  alignas(64) float b[3][kFragmentBatch];
  alignas(64) float z[kFragmentBatch];
  for (int i = 0; i < n; ++i) {
    b[0][i] = c.e[0][i] / area;
    b[1][i] = c.e[1][i] / area;
    b[2][i] = c.e[2][i] / area;
  }
  if (t.z[0] == t.z[1] && t.z[0] == t.z[2]) {
    for (int i = 0; i < n; ++i) z[i] = t.z[0];
  } else {
    int i = 0;
#if defined(__SSE2__)
    // min(max(zi, 0), 1) as std::min / std::max define it: max(zi, 0) = (zi < 0 ? 0 : zi) is
    // _mm_max_ps(0, zi) (which returns its second operand for -0 and NaN, as std::max does),
    // and min(x, 1) = (1 < x ? 1 : x) is _mm_min_ps(1, x).
    const __m128 z0 = _mm_set1_ps(t.z[0]), z1 = _mm_set1_ps(t.z[1]), z2 = _mm_set1_ps(t.z[2]);
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
    for (; i + 4 <= n; i += 4) {
      const __m128 zi = _mm_add_ps(
          _mm_add_ps(_mm_mul_ps(_mm_load_ps(b[0] + i), z0), _mm_mul_ps(_mm_load_ps(b[1] + i), z1)),
          _mm_mul_ps(_mm_load_ps(b[2] + i), z2));
      _mm_store_ps(z + i, _mm_min_ps(one, _mm_max_ps(zero, zi)));
    }
#endif
    for (; i < n; ++i) {
      const float zi = (b[0][i] * t.z[0] + b[1][i] * t.z[1]) + b[2][i] * t.z[2];
      z[i] = std::min(std::max(zi, 0.0f), 1.0f);
    }
  }

  // Depth test, then compacting the survivors to the front of the arrays (skipped when all
  // pass; b only when a no-perspective varying reads it after this point).
  // pass: bit i set when fragment i passes (n <= 64 = kFragmentBatch).
  static_assert(kFragmentBatch <= 64, "the depth test's pass mask is one 64-bit word");
  const float* depth = px.depth;
  auto stored = [&](int i) { return depth[px.index(c.x[i], c.y[i])]; };
  const DepthTest test = st.depth_test;
  uint64_t pass = 0;
  int tested = 0;  // fragments [0, tested) have their bit in `pass`
  if (test == DepthTest::kAlways) {
    pass = n == 64 ? ~uint64_t(0) : (uint64_t(1) << n) - 1;
    tested = n;
  }
#if defined(__SSE2__)
  for (; tested + 4 <= n; tested += 4) {
    const int q = tested;
    const __m128 zq = _mm_load_ps(z + q);
    const __m128 d = _mm_setr_ps(stored(q), stored(q + 1), stored(q + 2), stored(q + 3));
    const __m128 ok = test == DepthTest::kLess        ? _mm_cmplt_ps(zq, d)
                      : test == DepthTest::kLessEqual ? _mm_cmple_ps(zq, d)
                                                      : _mm_cmpeq_ps(zq, d);
    pass |= uint64_t(_mm_movemask_ps(ok)) << q;
  }
#endif
  for (; tested < n; ++tested) {
    const int q = tested;
    const float d = stored(q);
    const bool ok = test == DepthTest::kLess        ? z[q] < d
                    : test == DepthTest::kLessEqual ? z[q] <= d
                                                    : z[q] == d;
    pass |= uint64_t(ok) << q;
  }
  // Population count of the mask (SWAR: __builtin_popcountll is a libgcc call without POPCNT).
  uint64_t bits = pass - ((pass >> 1) & 0x5555555555555555ull);
  bits = (bits & 0x3333333333333333ull) + ((bits >> 2) & 0x3333333333333333ull);
  bits = (bits + (bits >> 4)) & 0x0f0f0f0f0f0f0f0full;
  const int m = int((bits * 0x0101010101010101ull) >> 56);
  alignas(64) int32_t xs_kept[kFragmentBatch], ys_kept[kFragmentBatch];
  const int32_t* xs = c.x;  // the survivors' positions: the candidates' own when all pass
  const int32_t* ys = c.y;
  if (m < n && m > 0) {
    xs = xs_kept, ys = ys_kept;
    bool need_b = false;
    for (int k = 0; k < job.layout->count; ++k)
      need_b |= job.layout->modes[k] == Interpolation::kNoPerspective;
    int j = 0;
    for (int i = 0; i < n; ++i) {
      if (!((pass >> i) & 1)) continue;
      xs_kept[j] = c.x[i], ys_kept[j] = c.y[i], z[j] = z[i];
      c.e[0][j] = c.e[0][i], c.e[1][j] = c.e[1][i], c.e[2][j] = c.e[2][i];
      if (need_b) b[0][j] = b[0][i], b[1][j] = b[1][i], b[2][j] = b[2][i];
      ++j;
    }
  }
  if (m == 0) return;

  const VaryingLayout& layout = *job.layout;
  // AoS: var[i * kMaxVaryings + k]; SoA: var[k * kFragmentBatch + i]. The same values.
  alignas(64) float var[kFragmentBatch * kMaxVaryings];
  const bool soa = job.soa;
  if (layout.count > 0) {
    bool any_perspective = false;
    for (int k = 0; k < layout.count; ++k)
      any_perspective |= layout.modes[k] == Interpolation::kPerspective;
    alignas(64) float bp[3][kFragmentBatch];
    if (any_perspective) {
      for (int i = 0; i < m; ++i) {
        const float q0 = c.e[0][i] * t.inv_w[0], q1 = c.e[1][i] * t.inv_w[1],
                    q2 = c.e[2][i] * t.inv_w[2];
        const float s = (q0 + q1) + q2;
        bp[0][i] = q0 / s, bp[1][i] = q1 / s, bp[2][i] = q2 / s;
      }
    }
    for (int k = 0; k < layout.count; ++k) {
      const Interpolation mode = layout.modes[k];
      float* out = soa ? var + k * kFragmentBatch : var + k;
      const int stride = soa ? 1 : kMaxVaryings;
      if (mode == Interpolation::kFlat) {
        const float v = t.flat[k];
        if (soa)
          for (int i = 0; i < m; ++i) out[i] = v;
        else
          for (int i = 0; i < m; ++i) out[i * stride] = v;
        continue;
      }
      const float(*w)[kFragmentBatch] = mode == Interpolation::kPerspective ? bp : b;
      const float v0 = t.var[0][k], v1 = t.var[1][k], v2 = t.var[2][k];
      if (v0 == v1 && v0 == v2) {  // exactly constant (the weights' sum is only nearly 1)
        if (soa)
          for (int i = 0; i < m; ++i) out[i] = v0;
        else
          for (int i = 0; i < m; ++i) out[i * stride] = v0;
        continue;
      }
      if (soa)
        for (int i = 0; i < m; ++i) out[i] = (w[0][i] * v0 + w[1][i] * v1) + w[2][i] * v2;
      else
        for (int i = 0; i < m; ++i) out[i * stride] = (w[0][i] * v0 + w[1][i] * v1) + w[2][i] * v2;
    }
  }

  FragmentBatch batch;
  batch.count = m;
  batch.x = xs;
  batch.y = ys;
  batch.depth = z;
  batch.varyings = soa ? nullptr : var;
  batch.varyings_soa = soa ? var : nullptr;
  batch.primitive = t.primitive;
  batch.front_facing = t.front_facing;
  batch.isa = job.isa;
  glm::vec4 color[kFragmentBatch];
  uint8_t keep[kFragmentBatch];
  job.shader->shade_pixels(batch, color, keep);
  shaded += m;

  // Output merge; the state's switches hoisted out of the per-fragment loop.
  float* depth_out = st.depth_write ? px.depth : nullptr;
  glm::vec4* out = px.color;
  auto merge = [&](auto blend) {
    for (int i = 0; i < m; ++i) {
      if (!keep[i]) continue;
      const size_t p = px.index(xs[i], ys[i]);
      if (depth_out) depth_out[p] = z[i];
      blend(out[p], color[i]);
    }
  };
  switch (st.blend) {
    case BlendMode::kReplace:
      merge([](glm::vec4& dst, const glm::vec4& src) { dst = src; });
      break;
    case BlendMode::kAdd:
      merge([](glm::vec4& dst, const glm::vec4& src) { dst = dst + src; });
      break;
    case BlendMode::kPremultipliedOver:
      merge([](glm::vec4& dst, const glm::vec4& src) {
        const float f = 1.0f - src.a;
        dst = glm::vec4(src.r + f * dst.r, src.g + f * dst.g, src.b + f * dst.b, src.a + f * dst.a);
      });
      break;
  }
}

// flush_body compiled twice: for the baseline x86-64 (SSE2) and, where the CPU has it, for
// AVX2, whose eight lanes run the batch loops above (barycentrics, depth, the perspective
// weights, varyings) in half the instructions. Without FMA contraction or reassociation each
// lane does the IEEE operations the scalar loop does, so both give the same bits
// (tests/raster/determinism_test.cpp renders with both and compares).
void flush_baseline(const TileJob& job, const SetupTriangle& t, Candidates& c, int64_t& shaded) {
  flush_body(job, t, c, shaded);
}
#if defined(GLINT_HAVE_AVX2_PATH)
__attribute__((target("avx2"))) void flush_avx2(const TileJob& job, const SetupTriangle& t,
                                                Candidates& c, int64_t& shaded) {
  flush_body(job, t, c, shaded);
}
#endif

void flush(const TileJob& job, const SetupTriangle& t, Candidates& c, int64_t& shaded) {
#if defined(GLINT_HAVE_AVX2_PATH)
  if (job.isa == VectorIsa::kAvx2) return flush_avx2(job, t, c, shaded);
#endif
  flush_baseline(job, t, c, shaded);
}

// True when every one of the n stored depths is below z (NaN-safe: a NaN compares false and
// keeps the span).
inline bool span_occluded(const float* depth, int32_t n, float z) {
  int32_t i = 0;
#if defined(__SSE2__)
  const __m128 zz = _mm_set1_ps(z);
  for (; i + 4 <= n; i += 4)
    if (_mm_movemask_ps(_mm_cmplt_ps(_mm_loadu_ps(depth + i), zz)) != 0xf) return false;
#endif
  for (; i < n; ++i)
    if (!(depth[i] < z)) return false;
  return true;
}

// Appends fragments x .. x + count - 1 of row y to `c`, whose unbiased edge functions are
// start[j] + k step[j] at x + k, and flushes every full batch. Where the span's values, and
// four steps, fit in 31 bits (they are linear: both ends are checked) they are made four at a
// time in int32 lanes; cvtdq2ps rounds an integer to float exactly as cvtsi2ss does, so the
// floats are those of the scalar int64 path.
void append_span(const TileJob& job, const SetupTriangle& t, Candidates& c, int64_t& shaded,
                 int32_t x, int32_t y, int32_t count, const int64_t start[3],
                 const int64_t step[3]) {
  int64_t v[3] = {start[0], start[1], start[2]};
#if defined(__SSE2__)
  bool fits = true;
  for (int j = 0; j < 3; ++j) {
    const int64_t limit = int64_t(1) << 30, end = v[j] + int64_t(count - 1) * step[j];
    fits = fits && v[j] > -limit && v[j] < limit && end > -limit && end < limit &&
           step[j] > -(limit >> 2) && step[j] < (limit >> 2);
  }
  if (fits) {
    const __m128i lane = _mm_setr_epi32(0, 1, 2, 3), four = _mm_set1_epi32(4);
    const __m128i st0 = _mm_set1_epi32(int32_t(4 * step[0])),
                  st1 = _mm_set1_epi32(int32_t(4 * step[1])),
                  st2 = _mm_set1_epi32(int32_t(4 * step[2]));
    auto lanes = [&](int64_t value, int64_t s) {
      const int32_t s32 = int32_t(s);
      return _mm_add_epi32(_mm_set1_epi32(int32_t(value)),
                           _mm_setr_epi32(0, s32, 2 * s32, 3 * s32));
    };
    const __m128i ys = _mm_set1_epi32(y);
    while (count > 0) {
      const int32_t m = std::min(count, kFragmentBatch - c.n);
      // Named registers, not arrays: an array indexed in a loop lives on the stack.
      __m128i xs = _mm_add_epi32(_mm_set1_epi32(x), lane);
      __m128i ev0 = lanes(v[0], step[0]), ev1 = lanes(v[1], step[1]), ev2 = lanes(v[2], step[2]);
      int32_t *cx = c.x + c.n, *cy = c.y + c.n;
      float *ce0 = c.e[0] + c.n, *ce1 = c.e[1] + c.n, *ce2 = c.e[2] + c.n;
      // Lanes past m (at most 3, inside the arrays' slack) hold garbage, never read.
      for (int32_t q = 0; q < m; q += 4) {
        _mm_storeu_si128(reinterpret_cast<__m128i*>(cx + q), xs);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(cy + q), ys);
        _mm_storeu_ps(ce0 + q, _mm_cvtepi32_ps(ev0));
        _mm_storeu_ps(ce1 + q, _mm_cvtepi32_ps(ev1));
        _mm_storeu_ps(ce2 + q, _mm_cvtepi32_ps(ev2));
        xs = _mm_add_epi32(xs, four);
        ev0 = _mm_add_epi32(ev0, st0), ev1 = _mm_add_epi32(ev1, st1), ev2 = _mm_add_epi32(ev2, st2);
      }
      for (int j = 0; j < 3; ++j) v[j] += int64_t(m) * step[j];
      c.n += m, x += m, count -= m;
      if (c.n == kFragmentBatch) flush(job, t, c, shaded);
    }
    return;
  }
#endif
  while (count > 0) {
    const int32_t m = std::min(count, kFragmentBatch - c.n);
    for (int32_t q = 0; q < m; ++q) {
      const int i = c.n + q;
      c.x[i] = x + q, c.y[i] = y;
      c.e[0][i] = float(v[0]), c.e[1][i] = float(v[1]), c.e[2][i] = float(v[2]);
      v[0] += step[0], v[1] += step[1], v[2] += step[2];
    }
    c.n += m, x += m, count -= m;
    if (c.n == kFragmentBatch) flush(job, t, c, shaded);
  }
}

#if defined(GLINT_HAVE_AVX2_PATH)
// The small-box rasterizer (AVX2): a triangle's box in the tile scanned eight pixels at a
// time in int32 lanes, for boxes whose edge values all fit in 31 bits (small_box_fits). The
// same fragments as the per-pixel and span scans above, in the same row-major order, less
// those a per-pixel occlusion test proves to fail the depth test (below); nothing else
// differs, since a fragment's interpolation, depth, shading and merge do not depend on which
// others share its batch.

// kCompact[m]: the indices of the set bits of the 8-bit mask m, in increasing order, one per
// byte from the lowest (unused bytes 0): the vpermd pattern that moves the kept lanes to the
// front.
struct CompactTable {
  uint64_t index[256];
};
constexpr CompactTable make_compact_table() {
  CompactTable t{};
  for (int m = 0; m < 256; ++m) {
    int k = 0;
    for (int lane = 0; lane < 8; ++lane)
      if (m >> lane & 1) t.index[m] |= uint64_t(lane) << (8 * k++);
  }
  return t;
}
constexpr CompactTable kCompact = make_compact_table();

// True when every edge value the small-box scan computes -- at each pixel of the box
// [x0, x0 + 8 ceil(n / 8)] x [y0, y1 + 1]: the lanes past x1, and one chunk and one row
// beyond the last -- lies in (-2^30, 2^30). Always so for a triangle whose vertices span at
// most kSmallSpan pixels on each axis: an edge's dX, dY are then at most 48 * 256 and those
// pixels lie within 57 * 256 of its vertices, so |E| <= 256^2 (48 * 50 + 48 * 57) < 2^29.
// Otherwise the values are checked at the box's corners (they are linear in the pixel).
constexpr int32_t kSmallSpan = 48;
inline bool small_box_fits(const SetupTriangle& t, const Edge (&e)[3], int32_t n, int32_t rows) {
  const int32_t span_x = std::max({t.X[0], t.X[1], t.X[2]}) - std::min({t.X[0], t.X[1], t.X[2]});
  const int32_t span_y = std::max({t.Y[0], t.Y[1], t.Y[2]}) - std::min({t.Y[0], t.Y[1], t.Y[2]});
  if (span_x <= kSmallSpan * kSubpixelScale && span_y <= kSmallSpan * kSubpixelScale) return true;
  const int64_t limit = int64_t(1) << 30;
  const int64_t columns = (int64_t(n) + 7) / 8 * 8;
  for (const Edge& edge : e) {
    for (int64_t cx : {int64_t(0), columns})
      for (int64_t cy : {int64_t(0), int64_t(rows)}) {
        const int64_t v = edge.value + cx * edge.step_x + cy * edge.step_y;
        if (v <= -limit || v >= limit) return false;
      }
  }
  return true;
}

// The box [x0, x1] x [y0, y1] (inside the tile) of triangle t, whose edges e are at (x0, y0).
// Per row, eight lanes of E - bias; a lane is inside when all three are >= 0 (sign bits of
// their OR clear). With occlusion_test, a covered lane whose stored depth is below z_floor is
// dropped: its fragment would fail the LESS, LESS_EQUAL or EQUAL test (see render_tile). The
// kept lanes are compacted to the end of the candidates, whose slack takes a batch's overflow
// until it is flushed.
__attribute__((target("avx2,popcnt"))) void scan_small_box(
    const TileJob& job, const SetupTriangle& t, const Edge (&e)[3], int32_t x0, int32_t y0,
    int32_t x1, int32_t y1, bool occlusion_test, float z_floor, Candidates& c, int64_t& shaded) {
  const TilePixels& pix = job.pixels;
  // Every value a vector, stepped by adds: no broadcast inside the loops.
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i eight = _mm256_set1_epi32(8), end_x = _mm256_set1_epi32(x1 + 1);
  __m256i row[3], chunk_step[3], row_step[3], bias[3];
  for (int j = 0; j < 3; ++j) {
    const __m256i sx = _mm256_set1_epi32(int32_t(e[j].step_x));
    row[j] = _mm256_add_epi32(_mm256_set1_epi32(int32_t(e[j].value)), _mm256_mullo_epi32(sx, lane));
    chunk_step[j] = _mm256_slli_epi32(sx, 3);
    row_step[j] = _mm256_set1_epi32(int32_t(e[j].step_y));
    bias[j] = _mm256_set1_epi32(int32_t(e[j].bias));
  }
  const __m256 zf = _mm256_set1_ps(z_floor);
  const __m256i first_xs = _mm256_add_epi32(_mm256_set1_epi32(x0), lane);
  __m256i ys = _mm256_set1_epi32(y0);
  int n = c.n;  // in a register: the stores into c's int32 arrays could alias c.n
  for (int32_t y = y0; y <= y1; ++y) {
    __m256i ev0 = row[0], ev1 = row[1], ev2 = row[2], xs = first_xs;
    // Every chunk of the row, without a branch on its coverage: the same trip count row after
    // row, and the stores below made even for no lane (they advance the count by zero). A
    // branch per chunk, to stop at the end of the row's span, was mispredicted often enough
    // to cost more (knot and sphere frames ~4 % slower).
    for (int32_t x = x0; x <= x1; x += 8) {
      const __m256i outside = _mm256_or_si256(_mm256_or_si256(ev0, ev1), ev2);
      const __m256i valid = _mm256_cmpgt_epi32(end_x, xs);
      const __m256i inside = _mm256_andnot_si256(_mm256_srai_epi32(outside, 31), valid);
      uint32_t keep = uint32_t(_mm256_movemask_ps(_mm256_castsi256_ps(inside)));
      if (occlusion_test) {  // the masked load reads only covered pixels
        const __m256 stored = _mm256_maskload_ps(pix.depth + pix.index(x, y), inside);
        keep &= ~uint32_t(_mm256_movemask_ps(_mm256_cmp_ps(stored, zf, _CMP_LT_OQ)));
      }
      const __m256i perm = _mm256_cvtepu8_epi32(
          _mm_loadl_epi64(reinterpret_cast<const __m128i*>(&kCompact.index[keep])));
      const int at = n;
      // The lambda names its target too: clang does not give it the enclosing function's.
      auto put = [&](void* dst, __m256i v) __attribute__((target("avx2"))) {
        _mm256_storeu_si256(static_cast<__m256i*>(dst), _mm256_permutevar8x32_epi32(v, perm));
      };
      put(c.x + at, xs);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(c.y + at), ys);
      put(c.e[0] + at, _mm256_castps_si256(_mm256_cvtepi32_ps(_mm256_add_epi32(ev0, bias[0]))));
      put(c.e[1] + at, _mm256_castps_si256(_mm256_cvtepi32_ps(_mm256_add_epi32(ev1, bias[1]))));
      put(c.e[2] + at, _mm256_castps_si256(_mm256_cvtepi32_ps(_mm256_add_epi32(ev2, bias[2]))));
      const int total = at + __builtin_popcount(keep);
      n = total;
      if (total >= kFragmentBatch) {  // a full batch; then the overflow, in the slack, to the front
        c.n = kFragmentBatch;
        flush(job, t, c, shaded);  // reads and reorders only [0, kFragmentBatch)
        for (int i = kFragmentBatch; i < total; ++i) {
          const int k = i - kFragmentBatch;
          c.x[k] = c.x[i], c.y[k] = c.y[i];
          c.e[0][k] = c.e[0][i], c.e[1][k] = c.e[1][i], c.e[2][k] = c.e[2][i];
        }
        n = total - kFragmentBatch;
      }
      ev0 = _mm256_add_epi32(ev0, chunk_step[0]);
      ev1 = _mm256_add_epi32(ev1, chunk_step[1]);
      ev2 = _mm256_add_epi32(ev2, chunk_step[2]);
      xs = _mm256_add_epi32(xs, eight);
    }
    for (int j = 0; j < 3; ++j) row[j] = _mm256_add_epi32(row[j], row_step[j]);
    ys = _mm256_add_epi32(ys, _mm256_set1_epi32(1));
  }
  c.n = n;
  if (c.n > 0) flush(job, t, c, shaded);
}
#endif

}  // namespace

void bin_triangles(const std::vector<SetupChunk>& chunks, int chunk_count, int tiles_x, int tiles_y,
                   std::vector<Bin>& bins) {
  bins.resize(size_t(tiles_x) * tiles_y);
  for (Bin& bin : bins) bin.clear();
  for (int c = 0; c < chunk_count; ++c) {
    for (const SetupTriangle& t : chunks[c].triangles) {
      const int tx0 = t.bbox[0] >> kTileOrder, tx1 = t.bbox[2] >> kTileOrder;
      const int ty0 = t.bbox[1] >> kTileOrder, ty1 = t.bbox[3] >> kTileOrder;
      if (tx0 == tx1 && ty0 == ty1) {
        bins[size_t(ty0) * tiles_x + tx0].push_back(&t);
        continue;
      }
      // Several tiles: skip those that some edge excludes entirely. The largest value of an
      // edge function over a tile's pixel centres is at the corner its steps point to.
      Edge e[3];
      for (int i = 0; i < 3; ++i) e[i] = triangle_edge(t, i, 0, 0);  // at the origin
      for (int ty = ty0; ty <= ty1; ++ty) {
        for (int tx = tx0; tx <= tx1; ++tx) {
          bool outside = false;
          for (int i = 0; i < 3 && !outside; ++i) {
            const int32_t cx = tx * kTileSize + (e[i].step_x > 0 ? kTileSize - 1 : 0);
            const int32_t cy = ty * kTileSize + (e[i].step_y > 0 ? kTileSize - 1 : 0);
            const int64_t px = pixel_centre(cx), py = pixel_centre(cy);
            // E at (px, py) from its value at the origin: linear in the position.
            const int64_t v =
                e[i].value + e[i].step_x / kSubpixelScale * px + e[i].step_y / kSubpixelScale * py;
            outside = v < 0;
          }
          if (!outside) bins[size_t(ty) * tiles_x + tx].push_back(&t);
        }
      }
    }
  }
}

int64_t render_tile(const TileJob& job, int tile_x, int tile_y, const Bin& bin) {
  const TilePixels& pix = job.pixels;
  const int32_t tx0 = tile_x * kTileSize, ty0 = tile_y * kTileSize;
  const int32_t tx1 = std::min(tx0 + kTileSize, job.width) - 1;
  const int32_t ty1 = std::min(ty0 + kTileSize, job.height) - 1;
  if (job.clear_first) {
    for (int32_t y = ty0; y <= ty1; ++y) {
      const size_t row = pix.index(tx0, y);
      std::fill(pix.color + row, pix.color + row + (tx1 - tx0 + 1), job.clear_first->color);
      std::fill(pix.depth + row, pix.depth + row + (tx1 - tx0 + 1), job.clear_first->depth);
    }
  }
  int64_t shaded = 0;
  Candidates c;
  for (const SetupTriangle* tp : bin) {
    const SetupTriangle& t = *tp;
    const int32_t x0 = std::max(t.bbox[0], tx0), x1 = std::min(t.bbox[2], tx1);
    const int32_t y0 = std::max(t.bbox[1], ty0), y1 = std::min(t.bbox[3], ty1);
    if (x0 > x1 || y0 > y1) continue;
    const int64_t px = pixel_centre(x0), py = pixel_centre(y0);
    const Edge e0 = triangle_edge(t, 0, px, py), e1 = triangle_edge(t, 1, px, py),
               e2 = triangle_edge(t, 2, px, py);
    const Edge* edges[3] = {&e0, &e1, &e2};
    const int32_t n = x1 - x0 + 1;  // pixels of the box in a row
    // A pixel whose stored depth is below the triangle's smallest vertex depth (less a margin
    // of 1e-6 for the rounding of the interpolation, z in [0, 1]) fails the depth test under
    // LESS, LESS_EQUAL and EQUAL: the span scan below skips a row span of such pixels, and the
    // small-box scan drops each one, before any fragment is made. Exact: those fragments would
    // have been rejected before shading.
    const bool occlusion_test = job.state.depth_test != DepthTest::kAlways;
    const float z_floor = std::min({t.z[0], t.z[1], t.z[2]}) - 1e-6f;
#if defined(GLINT_HAVE_AVX2_PATH)
    if (job.isa == VectorIsa::kAvx2 && small_box_fits(t, {e0, e1, e2}, n, y1 - y0 + 1)) {
      scan_small_box(job, t, {e0, e1, e2}, x0, y0, x1, y1, occlusion_test, z_floor, c, shaded);
      continue;
    }
#endif
    int64_t r[3] = {e0.value, e1.value, e2.value};
    if (n <= kScanWidth) {
      // A narrow box: test every pixel (cheaper than finding the crossings).
      for (int32_t y = y0; y <= y1; ++y) {
        int64_t v0 = r[0], v1 = r[1], v2 = r[2];
        bool entered = false;
        for (int32_t x = x0; x <= x1; ++x) {
          if ((v0 | v1 | v2) >= 0) {
            entered = true;
            const int i = c.n++;
            c.x[i] = x, c.y[i] = y;
            c.e[0][i] = float(v0 + e0.bias);
            c.e[1][i] = float(v1 + e1.bias);
            c.e[2][i] = float(v2 + e2.bias);
            if (c.n == kFragmentBatch) flush(job, t, c, shaded);
          } else if (entered) {
            break;  // a triangle is convex: its pixels in a row are one span
          }
          v0 += e0.step_x, v1 += e1.step_x, v2 += e2.step_x;
        }
        r[0] += e0.step_y, r[1] += e1.step_y, r[2] += e2.step_y;
      }
      if (c.n > 0) flush(job, t, c, shaded);
      continue;
    }
    const int64_t steps[3] = {e0.step_x, e1.step_x, e2.step_x};
    // 1 / step_x, for a first guess of where each row's span starts and ends (then made exact).
    double inv_step[3];
    for (int j = 0; j < 3; ++j)
      inv_step[j] = edges[j]->step_x != 0 ? 1.0 / double(edges[j]->step_x) : 0.0;
    for (int32_t y = y0; y <= y1; ++y) {
      // The row's span [lo, hi] (offsets from x0): the pixels with E_j(x0 + k) =
      // r_j + k step_j >= 0 for all three edges -- exactly those the per-pixel test takes,
      // found from each edge's crossing instead of by testing every pixel of the box.
      int32_t lo = 0, hi = n - 1;
      for (int j = 0; j < 3 && lo <= hi; ++j) {
        const int64_t v = r[j], s = edges[j]->step_x;
        if (s == 0) {
          if (v < 0) hi = -1;
        } else if (s > 0) {  // E grows to the right: the first k with v + k s >= 0
          if (v >= 0) continue;
          // Truncation (a floor here: the product is >= 0) may be one short, or off by the
          // product's rounding; the loops below make k exact.
          const double guess = double(-v) * inv_step[j];
          int64_t k = int64_t(std::min(std::max(guess, 0.0), double(n)));
          while (k > 0 && v + (k - 1) * s >= 0) --k;
          while (k < n && v + k * s < 0) ++k;
          lo = std::max(lo, int32_t(k));
        } else {  // E falls to the right: the last k with v + k s >= 0
          if (v < 0) {
            hi = -1;
            continue;
          }
          const double guess = double(v) * -inv_step[j];
          int64_t k = int64_t(std::min(std::max(guess, 0.0), double(n - 1)));
          while (k + 1 < n && v + (k + 1) * s >= 0) ++k;
          while (k > 0 && v + k * s < 0) --k;
          hi = std::min(hi, int32_t(k));
        }
      }
      if (lo <= hi && occlusion_test &&
          span_occluded(pix.depth + pix.index(x0 + lo, y), hi - lo + 1, z_floor))
        lo = hi + 1;
      if (lo <= hi) {
        const int64_t unbiased[3] = {r[0] + lo * e0.step_x + e0.bias,
                                     r[1] + lo * e1.step_x + e1.bias,
                                     r[2] + lo * e2.step_x + e2.bias};
        append_span(job, t, c, shaded, x0 + lo, y, hi - lo + 1, unbiased, steps);
      }
      r[0] += e0.step_y, r[1] += e1.step_y, r[2] += e2.step_y;
    }
    if (c.n > 0) flush(job, t, c, shaded);
  }
  return shaded;
}

}  // namespace glint::raster::detail
