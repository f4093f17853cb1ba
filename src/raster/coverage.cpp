// Per-tile rasterization: the tile's clear, then each triangle's coverage scan -- per pixel
// (narrow boxes), per row span (wide boxes) or, with AVX2, eight pixels at a time (small
// boxes) -- feeding the fragment batch (see tile.h, fragment_batch.h).

// Written to vectorize. GCC's -O2 uses only its "very cheap" vectorizer model, which leaves
// such loops scalar; ask for the normal one here. Safe for determinism: without -ffast-math
// the vectorizer does not reassociate float operations, so each lane computes exactly what the
// scalar code would. Before every include: GCC does not inline a function defined before the
// pragma (other optimization options) into one after it, and with the pragma below tile.h
// render_tile called std::min and std::max out of line (14 call sites, four a triangle) and
// the tile clear's std::fill (ctest "raster: the hot files call no min, max, fill, memset,
// nearbyint, outcode or to_window out of line" holds it).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("tree-vectorize")
#endif

#include "raster/tile.h"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(GLINT_HAVE_AVX2_PATH)
#include <immintrin.h>
#endif

#include "glint/core/min_max3.h"
#include "raster/edge.h"
#include "raster/fragment_batch.h"

namespace glint::raster::detail {
namespace {

// Boxes at most this many pixels wide are scanned pixel by pixel; wider ones find each row's
// span from the edges' crossings. Both give the same fragments in the same order.
constexpr int32_t kScanWidth = 12;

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

// A tile's fragment batches, each flushed one batch late: a full batch waits while the next
// one is scanned (into the other buffer), and is flushed when that one fills in turn or the
// tile ends, so that flush's loads of the candidates do not meet the scan's stores still in
// flight. Straight after the scan they did: a batch's 32-byte loads overlap several of the
// scan's stores, which cannot be forwarded, and flush waited for them to drain (about 15 % of
// flush's samples on the 128 x 128 sphere, on the first load). Exact: batches are still flushed
// in submission order, and the occlusion tests of the scan in between read a stored depth that
// the pending batch has not yet lowered: they drop fewer fragments, never one that would pass
// (a stored depth only falls under the tests they are made for), and flush's depth test
// rejects the rest.
//
// Small triangles share batches: consecutive triangles whose boxes in the tile are at most
// kJoinSize pixels on a side (the small-box scan's, AVX2) go into one batch, so that flush and
// the pixel shader work on whole groups of lanes (on the 128 x 128 sphere a triangle has four
// fragments, and a batch each was half its lanes empty and a shader call each). A larger
// triangle starts a batch and keeps it: joining saves little where a triangle fills groups of
// its own, and costs the segments' partial groups. Where a batch must hold each pixel at most
// once (TileJob::one_per_pixel), the small-box scan marks each joining triangle's pixels in the
// batch's rows (Candidates::taken), and a triangle that meets a pixel the batch already holds
// -- one covered by an earlier triangle in the same tile, as where a surface folds over itself
// -- moves to a batch of its own with its fragments (separate).
class BatchQueue {
 public:
  static constexpr int32_t kJoinSize = 8;

  BatchQueue(const TileJob& job, int32_t tile_x0, int32_t tile_y0, int64_t& shaded)
      : job_(job), shaded_(shaded) {
    for (Candidates& c : c_)
      c.tile_x0 = tile_x0, c.tile_y0 = tile_y0, c.taken_lo = kTileSize, c.taken_hi = 0;
  }
  // The buffer that the triangle being scanned appends to.
  Candidates& current() { return c_[cur_]; }
  // Triangle t's fragments follow; `joins`: t may share its batch (a small box).
  void open(const SetupTriangle& t, bool joins) {
    if (c_[cur_].n > 0 && !(joins && joinable_)) hand_on();
    c_[cur_].open(t);
    joins_ = joins;
    joinable_ = joins;
  }
  // Whether the scan of the triangle opened last marks its pixels (Candidates::taken).
  bool marks() const { return joins_ && job_.one_per_pixel; }
  // Before the first mark of t: the rows t may mark count as taken rows (cleared after the
  // flush).
  void begin_marks(const SetupTriangle& t) { mark_range(c_[cur_], t); }
  // t's scan met a pixel that the batch held before it: t's fragments move to a batch of
  // their own.
  void separate(const SetupTriangle& t) {
    Candidates& c = c_[cur_];
    move_on(t, c.begin[c.segments - 1], c.n);
  }
  // The current buffer holds `total` >= kFragmentBatch fragments, the last of them t's (those
  // past kFragmentBatch in its slack): the first kFragmentBatch become the pending batch, the
  // rest move to the front of the other buffer, which becomes current with t's segment open.
  // `meet`: t meets a pixel that the batch held before it; t's fragments so far move on
  // instead (separate), in batches of their own.
  Candidates& full(const SetupTriangle& t, int total, bool meet = false) {
    if (!meet) return move_on(t, kFragmentBatch, total);
    Candidates& c = c_[cur_];
    c.n = total;
    Candidates* to = &move_on(t, c.begin[c.segments - 1], total);
    if (to->n >= kFragmentBatch) to = &move_on(t, kFragmentBatch, to->n);
    return *to;
  }
  // The tile's end: the pending batch, then the current one.
  void finish() {
    flush_pending();
    if (c_[cur_].n > 0) flush(job_, c_[cur_], shaded_);
  }

 private:
  // The current batch becomes the pending one (the one pending before is flushed first).
  void hand_on() {
    flush_pending();
    pending_ = true;
    cur_ = 1 - cur_;
  }
  // Fragments [0, cut) of the current buffer become the pending batch; [cut, total), all
  // t's, move to the front of the other buffer, which becomes current with t's segment open
  // and, where t marks, their pixels marked.
  Candidates& move_on(const SetupTriangle& t, int cut, int total) {
    c_[cur_].n = cut;
    hand_on();
    Candidates &from = c_[1 - cur_], &to = c_[cur_];
    to.open(t);
    if (marks()) mark_range(to, t);
    for (int i = cut; i < total; ++i) {
      const int k = i - cut;
      to.x[k] = from.x[i], to.y[k] = from.y[i];
      to.e[0][k] = from.e[0][i], to.e[1][k] = from.e[1][i], to.e[2][k] = from.e[2][i];
      if (marks()) to.taken[to.y[k] - to.tile_y0] |= uint64_t(1) << (to.x[k] - to.tile_x0);
    }
    to.n = total - cut;
    return to;
  }
  void flush_pending() {
    if (!pending_) return;
    Candidates& c = c_[1 - cur_];
    flush(job_, c, shaded_);
    for (int32_t r = c.taken_lo; r < c.taken_hi; ++r) c.taken[r] = 0;
    c.taken_lo = kTileSize, c.taken_hi = 0;
    pending_ = false;
  }
  // The rows of c's tile that t covers count as taken rows.
  static void mark_range(Candidates& c, const SetupTriangle& t) {
    c.taken_lo = std::min(c.taken_lo, std::max(t.bbox[1] - c.tile_y0, 0));
    c.taken_hi = std::max(c.taken_hi, std::min(t.bbox[3] - c.tile_y0 + 1, kTileSize));
  }

  const TileJob& job_;
  int64_t& shaded_;
  Candidates c_[2]{};  // zeroed: flush reads the padding lanes (fragment_batch.h)
  int cur_ = 0;
  bool pending_ = false;   // c_[1 - cur_] holds a batch not yet flushed
  bool joins_ = false;     // the triangle opened last may share its batch
  bool joinable_ = false;  // the current batch holds joining triangles only
};

// Appends fragments x .. x + count - 1 of row y to `c`, whose unbiased edge functions are
// start[j] + k step[j] at x + k, and flushes every full batch. Where the span's values, and
// four steps, fit in int32 lanes (kLaneEdgeLimit; they are linear: both ends are checked) they are
// made four at a time in int32 lanes; cvtdq2ps rounds an integer to float exactly as cvtsi2ss does,
// so the floats are those of the scalar int64 path.
void append_span(const SetupTriangle& t, BatchQueue& queue, int32_t x, int32_t y, int32_t count,
                 const int64_t start[3], const int64_t step[3]) {
  Candidates* c = &queue.current();
  int64_t v[3] = {start[0], start[1], start[2]};
#if defined(__SSE2__)
  bool fits = true;
  for (int j = 0; j < 3; ++j) {
    const int64_t limit = kLaneEdgeLimit, end = v[j] + int64_t(count - 1) * step[j];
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
      const int32_t m = std::min(count, kFragmentBatch - c->n);
      // Named registers, not arrays: an array indexed in a loop lives on the stack.
      __m128i xs = _mm_add_epi32(_mm_set1_epi32(x), lane);
      __m128i ev0 = lanes(v[0], step[0]), ev1 = lanes(v[1], step[1]), ev2 = lanes(v[2], step[2]);
      int32_t *cx = c->x + c->n, *cy = c->y + c->n;
      float *ce0 = c->e[0] + c->n, *ce1 = c->e[1] + c->n, *ce2 = c->e[2] + c->n;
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
      c->n += m, x += m, count -= m;
      if (c->n == kFragmentBatch) c = &queue.full(t, kFragmentBatch);
    }
    return;
  }
#endif
  while (count > 0) {
    const int32_t m = std::min(count, kFragmentBatch - c->n);
    for (int32_t q = 0; q < m; ++q) {
      const int i = c->n + q;
      c->x[i] = x + q, c->y[i] = y;
      c->e[0][i] = float(v[0]), c->e[1][i] = float(v[1]), c->e[2][i] = float(v[2]);
      v[0] += step[0], v[1] += step[1], v[2] += step[2];
    }
    c->n += m, x += m, count -= m;
    if (c->n == kFragmentBatch) c = &queue.full(t, kFragmentBatch);
  }
}

#if defined(GLINT_HAVE_AVX2_PATH)
// The small-box rasterizer (AVX2): a triangle's box in the tile scanned eight pixels at a
// time in int32 lanes, for boxes whose edge values all fit in them (small_box_fits). The
// same fragments as the per-pixel scan above, in the same row-major order (the span scan
// drops whole spans that its occlusion test proves hidden; nothing else differs, since a
// fragment's interpolation, depth, shading and merge do not depend on which others share its
// batch). It has no occlusion test of its own: a per-pixel one (a masked load of the stored
// depths, a compare, before the compaction) cost more than the fragments it dropped saved
// flush, whose AVX2 depth test is one gather a group of eight (fragment_batch.cpp): without
// it the 512 x 512 sphere's frame was 0.969 of its time, table_knot's 0.999, table_head2's
// 0.976, table_mannequin's 0.990 (docs/performance.md, "what each step bought").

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
// beyond the last -- lies in (-kLaneEdgeLimit, kLaneEdgeLimit) (raster/fixed_point.h). Always so
// for a small triangle (setup.h: its vertices span at most kSmallSpan pixels on each axis): an
// edge's dX, dY are then at most 48 * 256 and those pixels lie within 57 * 256 of its vertices,
// so |E| <= 256^2 (48 * 50 + 48 * 57) < 2^29. Otherwise the values are checked at the box's
// corners (they are linear in the pixel).
static_assert(kSmallSpan == 48, "the bound above is worked out for 48 pixels");
inline bool small_box_fits(const SetupTriangle& t, const Edge (&e)[3], int32_t n, int32_t rows) {
  if (t.small) return true;
  const int64_t limit = kLaneEdgeLimit;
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

#if defined(GLINT_HAVE_AVX2_PATH)
// A chunk's kept lanes (bit l of keep for lane l) appended at candidates [at, at + popcount):
// in lane order, each lane's x, y and its three edge values E_j (e0..e2) as floats.
// Whole vectors are stored: the lanes past the kept ones land in the candidates' slack, and
// the next chunk's overwrite them. ys_uniform: every lane's y is ys's (one row a chunk).
[[gnu::always_inline]] inline __attribute__((target("avx2"))) void put_kept(
    Candidates* c, int at, uint32_t keep, __m256i xs, __m256i ys, bool ys_uniform, __m256i e0,
    __m256i e1, __m256i e2) {
  const __m256i perm = _mm256_cvtepu8_epi32(
      _mm_loadl_epi64(reinterpret_cast<const __m128i*>(&kCompact.index[keep])));
  // The lambda names its target too: clang does not give it the enclosing function's.
  auto put = [&](void* dst, __m256i v) __attribute__((target("avx2"))) {
    _mm256_storeu_si256(static_cast<__m256i*>(dst), _mm256_permutevar8x32_epi32(v, perm));
  };
  put(c->x + at, xs);
  if (ys_uniform)
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(c->y + at), ys);
  else
    put(c->y + at, ys);
  put(c->e[0] + at, _mm256_castps_si256(_mm256_cvtepi32_ps(e0)));
  put(c->e[1] + at, _mm256_castps_si256(_mm256_cvtepi32_ps(e1)));
  put(c->e[2] + at, _mm256_castps_si256(_mm256_cvtepi32_ps(e2)));
}
#endif

// The box [x0, x1] x [y0, y1] (inside the tile) of triangle t, whose edges e are at (x0, y0).
// Per row, eight lanes of E - bias; a lane is inside when all three are >= 0 (sign bits of
// their OR clear). The covered lanes are compacted to the end of the candidates, whose slack
// takes a batch's overflow until it is flushed.
// kMarks: BatchQueue::marks(), in the template so that a scan that marks nothing has no trace
// of it in its loop.
template <bool kMarks>
__attribute__((target("avx2,popcnt"))) void scan_small_box(const SetupTriangle& t,
                                                           const Edge (&e)[3], int32_t x0,
                                                           int32_t y0, int32_t x1, int32_t y1,
                                                           BatchQueue& queue) {
  Candidates* c = &queue.current();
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
  const __m256i first_xs = _mm256_add_epi32(_mm256_set1_epi32(x0), lane);
  // Where the batch must hold each pixel once, each chunk's pixels marked in the batch's rows
  // as it is scanned (Candidates::taken; in the loop, not a call a chunk: that cost a call's
  // spills and the queue's fields reloaded past the stores), and whether one was already
  // there gathered in `meet`, which moves the triangle to a batch of its own (separate).
  if (kMarks) queue.begin_marks(t);
  uint64_t meet = 0;
  uint64_t* taken_row = c->taken + (y0 - c->tile_y0);
  const int32_t first_shift = x0 - c->tile_x0;
  __m256i ys = _mm256_set1_epi32(y0);
  int n = c->n;  // in a register: the stores into c's int32 arrays could alias c->n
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
      const uint32_t keep = uint32_t(_mm256_movemask_ps(_mm256_castsi256_ps(inside)));
      if constexpr (kMarks) {  // lanes past x1 are never kept: every bit lies in the tile's row
        const uint64_t bits = uint64_t(keep) << (first_shift + (x - x0));
        meet |= *taken_row & bits;
        *taken_row |= bits;
      }
      const int at = n;
      put_kept(c, at, keep, xs, ys, true, _mm256_add_epi32(ev0, bias[0]),
               _mm256_add_epi32(ev1, bias[1]), _mm256_add_epi32(ev2, bias[2]));
      const int total = at + __builtin_popcount(keep);
      n = total;
      if (total >= kFragmentBatch) {  // a full batch; the overflow, in the slack, goes on
        c = &queue.full(t, total, meet != 0);
        n = c->n;
        meet = 0;
        taken_row = c->taken + (y - c->tile_y0);
      }
      ev0 = _mm256_add_epi32(ev0, chunk_step[0]);
      ev1 = _mm256_add_epi32(ev1, chunk_step[1]);
      ev2 = _mm256_add_epi32(ev2, chunk_step[2]);
      xs = _mm256_add_epi32(xs, eight);
    }
    for (int j = 0; j < 3; ++j) row[j] = _mm256_add_epi32(row[j], row_step[j]);
    ys = _mm256_add_epi32(ys, _mm256_set1_epi32(1));
    ++taken_row;
  }
  c->n = n;
  if (meet) queue.separate(t);
}
#endif

#if defined(GLINT_HAVE_AVX2_PATH)
// A box of n <= kMaxPackedWidth pixels a row, scanned as scan_small_box scans it but several
// rows a chunk: lane l holds pixel (x0 + l % n, y + l / n), rows[n] = 8 / n rows of n pixels,
// so that the box takes a chunk for every two to eight of its rows where the row-by-row scan
// took one for each. At 128 x 128 the sphere's triangles have about four fragments: 84 % of
// their boxes are one to four pixels wide and one to five rows tall, and row by row a chunk
// held 1.2 fragments (docs/performance.md, session 25). The lanes past rows[n] * n, and those
// of rows past y1, are never kept; their edge values, of pixels at most seven rows below the
// box, stay within the bound that small_box_fits(t, e, n, y1 - y0 + 8) checks. The kept lanes
// are compacted in lane order, which is row-major: the candidates of the row-by-row scan, in
// its order.
struct PackedLanes {
  int32_t dx[5][8], dy[5][8], live[5][8];
  int32_t rows[5];
};
constexpr PackedLanes make_packed_lanes() {
  PackedLanes p{};
  for (int n = 1; n <= 4; ++n) {
    p.rows[n] = 8 / n;
    for (int l = 0; l < 8; ++l) {
      const bool in = l < (8 / n) * n;
      p.dx[n][l] = in ? l % n : 0;
      p.dy[n][l] = in ? l / n : 0;
      p.live[n][l] = in ? -1 : 0;
    }
  }
  return p;
}
constexpr PackedLanes kPackedLanes = make_packed_lanes();
constexpr int32_t kMaxPackedWidth = 4;

template <bool kMarks>
__attribute__((target("avx2,popcnt"))) void scan_packed_box(const SetupTriangle& t,
                                                            const Edge (&e)[3], int32_t x0,
                                                            int32_t y0, int32_t x1, int32_t y1,
                                                            BatchQueue& queue) {
  Candidates* c = &queue.current();
  const int32_t n = x1 - x0 + 1, rows = kPackedLanes.rows[n];
  const __m256i dx = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(kPackedLanes.dx[n]));
  const __m256i dy = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(kPackedLanes.dy[n]));
  const __m256i live = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(kPackedLanes.live[n]));
  // Named vectors, not arrays: GCC keeps an array of them on the stack, loaded and stored
  // again every chunk.
  auto edge_at = [&](const Edge& edge) __attribute__((target("avx2"))) {
    return _mm256_add_epi32(
        _mm256_set1_epi32(int32_t(edge.value)),
        _mm256_add_epi32(_mm256_mullo_epi32(_mm256_set1_epi32(int32_t(edge.step_x)), dx),
                         _mm256_mullo_epi32(_mm256_set1_epi32(int32_t(edge.step_y)), dy)));
  };
  __m256i ev0 = edge_at(e[0]), ev1 = edge_at(e[1]), ev2 = edge_at(e[2]);
  const __m256i step0 = _mm256_set1_epi32(int32_t(e[0].step_y) * rows);
  const __m256i step1 = _mm256_set1_epi32(int32_t(e[1].step_y) * rows);
  const __m256i step2 = _mm256_set1_epi32(int32_t(e[2].step_y) * rows);
  const __m256i bias0 = _mm256_set1_epi32(int32_t(e[0].bias));
  const __m256i bias1 = _mm256_set1_epi32(int32_t(e[1].bias));
  const __m256i bias2 = _mm256_set1_epi32(int32_t(e[2].bias));
  const __m256i xs = _mm256_add_epi32(_mm256_set1_epi32(x0), dx);
  __m256i ys = _mm256_add_epi32(_mm256_set1_epi32(y0), dy);
  const __m256i rows8 = _mm256_set1_epi32(rows);
  if (kMarks) queue.begin_marks(t);
  uint64_t meet = 0;
  const uint32_t row_bits = (1u << n) - 1;
  const int32_t first_shift = x0 - c->tile_x0;
  int count = c->n;  // in a register, as scan_small_box's
  for (int32_t y = y0; y <= y1; y += rows) {
    // Lanes of rows y .. y1 (dy <= y1 - y) of the live ones.
    const __m256i valid =
        _mm256_and_si256(live, _mm256_cmpgt_epi32(_mm256_set1_epi32(y1 - y + 1), dy));
    const __m256i outside = _mm256_or_si256(_mm256_or_si256(ev0, ev1), ev2);
    const __m256i inside = _mm256_andnot_si256(_mm256_srai_epi32(outside, 31), valid);
    const uint32_t keep = uint32_t(_mm256_movemask_ps(_mm256_castsi256_ps(inside)));
    if constexpr (kMarks) {
      // Row by row of the chunk's (the lanes of rows past y1 are not kept: no bits).
      uint64_t* taken_row = c->taken + (y - c->tile_y0);
      const int32_t last = std::min(rows, y1 - y + 1);
      uint32_t rest = keep;
      for (int32_t r = 0; r < last; ++r, rest >>= n) {
        const uint64_t bits = uint64_t(rest & row_bits) << first_shift;
        meet |= taken_row[r] & bits;
        taken_row[r] |= bits;
      }
    }
    const int at = count;
    put_kept(c, at, keep, xs, ys, false, _mm256_add_epi32(ev0, bias0), _mm256_add_epi32(ev1, bias1),
             _mm256_add_epi32(ev2, bias2));
    const int total = at + __builtin_popcount(keep);
    count = total;
    if (total >= kFragmentBatch) {  // a full batch; the overflow, in the slack, goes on
      c = &queue.full(t, total, meet != 0);
      count = c->n;
      meet = 0;
    }
    ev0 = _mm256_add_epi32(ev0, step0);
    ev1 = _mm256_add_epi32(ev1, step1);
    ev2 = _mm256_add_epi32(ev2, step2);
    ys = _mm256_add_epi32(ys, rows8);
  }
  c->n = count;
  if (meet) queue.separate(t);
}

// The tile's clear, 32 bytes a store (two colours, eight depths): the baseline build's fill
// stores 16 bytes a pixel, and the clear was a fifth of render_tile's samples on the 128 x 128
// sphere (a 64 x 64 tile is 80 KiB of colour and depth). The same values, bit for bit.
__attribute__((target("avx2"))) void clear_tile_avx2(const TilePixels& pix, int32_t x0, int32_t y0,
                                                     int32_t x1, int32_t y1,
                                                     const TargetClear& clear) {
  const __m128 c4 = _mm_loadu_ps(&clear.color.x);
  const __m256 c8 = _mm256_insertf128_ps(_mm256_castps128_ps256(c4), c4, 1);
  const __m256 d8 = _mm256_set1_ps(clear.depth);
  const int32_t n = x1 - x0 + 1;
  for (int32_t y = y0; y <= y1; ++y) {
    const size_t row = pix.index(x0, y);
    float* color = &pix.color[row].x;
    float* depth = pix.depth + row;
    int32_t i = 0;
    for (; i + 2 <= n; i += 2) _mm256_storeu_ps(color + 4 * i, c8);
    if (i < n) _mm_storeu_ps(color + 4 * i, c4);
    i = 0;
    for (; i + 8 <= n; i += 8) _mm256_storeu_ps(depth + i, d8);
    for (; i < n; ++i) depth[i] = clear.depth;
  }
}
#endif

}  // namespace

int64_t render_tile(const TileJob& job, int tile_x, int tile_y, const TileBin& bin) {
  const TilePixels& pix = job.pixels;
  const int32_t tx0 = tile_x * kTileSize, ty0 = tile_y * kTileSize;
  const int32_t tx1 = std::min(tx0 + kTileSize, job.width) - 1;
  const int32_t ty1 = std::min(ty0 + kTileSize, job.height) - 1;
#if defined(GLINT_HAVE_AVX2_PATH)
  if (job.clear_first && job.isa == VectorIsa::kAvx2) {
    clear_tile_avx2(pix, tx0, ty0, tx1, ty1, *job.clear_first);
  } else if (job.clear_first) {
#else
  if (job.clear_first) {
#endif
    for (int32_t y = ty0; y <= ty1; ++y) {
      const size_t row = pix.index(tx0, y);
      std::fill(pix.color + row, pix.color + row + (tx1 - tx0 + 1), job.clear_first->color);
      std::fill(pix.depth + row, pix.depth + row + (tx1 - tx0 + 1), job.clear_first->depth);
    }
  }
  int64_t shaded = 0;
  BatchQueue queue(job, tx0, ty0, shaded);
  // The tile's triangles, group after group (submission order).
  int group = 0;
  int32_t next = bin.group_count > 0 ? bin.groups[0].first[bin.tile] : 0;
  for (;;) {
    while (group < bin.group_count && next >= bin.groups[group].first[bin.tile + 1])
      if (++group < bin.group_count) next = bin.groups[group].first[bin.tile];
    if (group == bin.group_count) break;
    const SetupTriangle& t = *bin.groups[group].triangles[size_t(next++)];
    const int32_t x0 = std::max(t.bbox[0], tx0), x1 = std::min(t.bbox[2], tx1);
    const int32_t y0 = std::max(t.bbox[1], ty0), y1 = std::min(t.bbox[3], ty1);
    if (x0 > x1 || y0 > y1) continue;
    const int64_t px = pixel_centre(x0), py = pixel_centre(y0);
    // One array that the small-box test and scan take by reference: a braced {e0, e1, e2}
    // there was a copy of the three edges to the stack for each call, every triangle.
    const Edge e[3] = {triangle_edge(t, 0, px, py), triangle_edge(t, 1, px, py),
                       triangle_edge(t, 2, px, py)};
    const Edge &e0 = e[0], &e1 = e[1], &e2 = e[2];
    const Edge* edges[3] = {&e0, &e1, &e2};
    const int32_t n = x1 - x0 + 1;  // pixels of the box in a row
    // A pixel whose stored depth is below the triangle's smallest vertex depth (less a margin
    // of 1e-6 for the rounding of the interpolation, z in [0, 1]) fails the depth test under
    // LESS, LESS_EQUAL and EQUAL: the span scan below skips a row span of such pixels before
    // any fragment is made (the small-box scan does not: see scan_small_box). Exact: those
    // fragments would have been rejected before shading.
    const bool occlusion_test = job.state.depth_test != DepthTest::kAlways;
    const float z_floor = min3(t.z[0], t.z[1], t.z[2]) - 1e-6f;
#if defined(GLINT_HAVE_AVX2_PATH)
    if (job.isa == VectorIsa::kAvx2 && n <= kMaxPackedWidth &&
        small_box_fits(t, e, n, y1 - y0 + 8)) {
      queue.open(t, y1 - y0 < BatchQueue::kJoinSize);
      if (queue.marks())
        scan_packed_box<true>(t, e, x0, y0, x1, y1, queue);
      else
        scan_packed_box<false>(t, e, x0, y0, x1, y1, queue);
      continue;
    }
    if (job.isa == VectorIsa::kAvx2 && small_box_fits(t, e, n, y1 - y0 + 1)) {
      queue.open(t, n <= BatchQueue::kJoinSize && y1 - y0 < BatchQueue::kJoinSize);
      if (queue.marks())
        scan_small_box<true>(t, e, x0, y0, x1, y1, queue);
      else
        scan_small_box<false>(t, e, x0, y0, x1, y1, queue);
      continue;
    }
#endif
    queue.open(t, false);
    int64_t r[3] = {e0.value, e1.value, e2.value};
    if (n <= kScanWidth) {
      // A narrow box: test every pixel (cheaper than finding the crossings).
      Candidates* c = &queue.current();
      for (int32_t y = y0; y <= y1; ++y) {
        int64_t v0 = r[0], v1 = r[1], v2 = r[2];
        bool entered = false;
        for (int32_t x = x0; x <= x1; ++x) {
          if ((v0 | v1 | v2) >= 0) {
            entered = true;
            const int i = c->n++;
            c->x[i] = x, c->y[i] = y;
            c->e[0][i] = float(v0 + e0.bias);
            c->e[1][i] = float(v1 + e1.bias);
            c->e[2][i] = float(v2 + e2.bias);
            if (c->n == kFragmentBatch) c = &queue.full(t, kFragmentBatch);
          } else if (entered) {
            break;  // a triangle is convex: its pixels in a row are one span
          }
          v0 += e0.step_x, v1 += e1.step_x, v2 += e2.step_x;
        }
        r[0] += e0.step_y, r[1] += e1.step_y, r[2] += e2.step_y;
      }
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
        append_span(t, queue, x0 + lo, y, hi - lo + 1, unbiased, steps);
      }
      r[0] += e0.step_y, r[1] += e1.step_y, r[2] += e2.step_y;
    }
  }
  queue.finish();
  return shaded;
}

TileJob make_tile_job(const DrawCall& call, const VaryingLayout& layout, int32_t width,
                      int32_t height, VectorIsa isa) {
  TileJob job;
  job.layout = &layout, job.shader = call.pixel_shader;
  job.state = call.state;
  job.width = width, job.height = height;
  job.soa = call.pixel_shader->varying_storage() == VaryingStorage::kSoA;
  job.clear_first = call.clear_first;
  job.isa = isa;
  job.one_per_pixel = call.state.depth_write && call.state.depth_test != DepthTest::kAlways;
  return job;
}

}  // namespace glint::raster::detail
