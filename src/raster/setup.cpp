// Triangle setup: assembly, clipping, viewport, snapping, culling (see setup.h).
#include "raster/setup.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#endif

#include "glint/core/min_max3.h"

namespace glint::raster::detail {
namespace {

constexpr uint8_t kOutNonFinite = 128;  // a NaN or infinite component: the triangle is dropped

// Signed distances to the clip planes, in double (the same expressions give the outcodes and
// the clipper's intersection parameters, so the two never disagree).
enum Plane { kNear, kFar, kW, kLeft, kRight, kTop, kBottom, kPlaneCount };

inline double plane_distance(int plane, const double p[4], GuardBand g) {
  switch (plane) {
    case kNear:
      return p[2];
    case kFar:
      return p[3] - p[2];
    case kW:
      return p[3] - double(kMinClipW);
    case kLeft:
      return p[0] + double(g.x) * p[3];
    case kRight:
      return double(g.x) * p[3] - p[0];
    case kTop:
      return double(g.y) * p[3] - p[1];
    default:
      return p[1] + double(g.y) * p[3];  // kBottom
  }
}

inline void set_on_plane(int plane, GuardBand g, double p[4]) {
  switch (plane) {
    case kNear:
      p[2] = 0;
      break;
    case kFar:
      p[2] = p[3];
      break;
    case kW:
      p[3] = double(kMinClipW);
      break;
    case kLeft:
      p[0] = -double(g.x) * p[3];
      break;
    case kRight:
      p[0] = double(g.x) * p[3];
      break;
    case kTop:
      p[1] = double(g.y) * p[3];
      break;
    default:
      p[1] = -double(g.y) * p[3];
      break;  // kBottom
  }
}

// A polygon vertex during clipping: a position in double, its varyings, and the original
// vertex it is (or -1 for a point made by the clipper).
struct ClipVertex {
  double p[4];
  float v[kMaxVaryings];
  int32_t original;
};

// The largest polygon: a triangle clipped by 7 planes gains at most one vertex per plane.
constexpr int kMaxPolygon = 3 + kPlaneCount;

// Sutherland-Hodgman against one plane. The intersection is always computed from the inside
// vertex towards the outside one, so that an edge shared by two triangles is cut at the
// bit-identical point in both (no cracks along clipped shared edges). Varyings are linear in
// clip space along the edge.
int clip_polygon(int plane, GuardBand g, int nvar, const ClipVertex* in, int n, ClipVertex* out) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[i + 1 == n ? 0 : i + 1];
    const double da = plane_distance(plane, a.p, g);
    const double db = plane_distance(plane, b.p, g);
    if (da >= 0) out[m++] = a;
    if ((da >= 0) != (db >= 0)) {
      const ClipVertex& inside = da >= 0 ? a : b;
      const ClipVertex& outside = da >= 0 ? b : a;
      const double di = da >= 0 ? da : db;
      const double dout = da >= 0 ? db : da;
      const double t = di / (di - dout);  // in [0, 1): di >= 0 > dout
      // Both weights computed, not 1 - t: near the outside vertex (t = 1 - 1e-30, a vertex at
      // w = 1e-30 just behind the near plane) 1 - t rounds to 0 and the point would collapse
      // onto the outside vertex, drawing pixels outside the clipped triangle.
      const double s = -dout / (di - dout);
      ClipVertex& c = out[m++];
      for (int k = 0; k < 4; ++k) c.p[k] = s * inside.p[k] + t * outside.p[k];
      for (int k = 0; k < nvar; ++k)
        c.v[k] = float(double(inside.v[k]) + t * (double(outside.v[k]) - double(inside.v[k])));
      c.original = -1;
      // Put the point exactly on the plane. With vertices at 1e30 the interpolated coordinate
      // is only accurate to ~1e14 absolute, and a point left inside the plane (rather than on
      // it) would make the polygon lose the part between the two; along the plane, the
      // error is relative to the point's own magnitude and harmless.
      set_on_plane(plane, g, c.p);
    }
  }
  return m;
}

inline int64_t area2_of(const int32_t* X, const int32_t* Y) {
  return int64_t(X[1] - X[0]) * (Y[2] - Y[0]) - int64_t(X[2] - X[0]) * (Y[1] - Y[0]);
}

// Fills bbox from the snapped positions, and small (setup.h's kSmallSpan); false when no
// pixel centre of the target can be inside it. Pixel i's centre is at i * 256 + 128, so the
// first pixel at or right of X is ceil((X - 128) / 256) and the last at or left of X is
// floor((X - 128) / 256).
inline bool bounding_box(const int32_t* X, const int32_t* Y, int width, int height, int32_t* bbox,
                         bool& small) {
  const int32_t x_min = min3(X[0], X[1], X[2]), x_max = max3(X[0], X[1], X[2]);
  const int32_t y_min = min3(Y[0], Y[1], Y[2]), y_max = max3(Y[0], Y[1], Y[2]);
  small = x_max - x_min <= kSmallSpan * kSubpixelScale &&  // |X|, |Y| <= 2^23: no overflow
          y_max - y_min <= kSmallSpan * kSubpixelScale;
  bbox[0] = std::max(0, (x_min - kSubpixelHalf + kSubpixelScale - 1) >> kSubpixelBits);
  bbox[1] = std::max(0, (y_min - kSubpixelHalf + kSubpixelScale - 1) >> kSubpixelBits);
  bbox[2] = std::min(width - 1, (x_max - kSubpixelHalf) >> kSubpixelBits);
  bbox[3] = std::min(height - 1, (y_max - kSubpixelHalf) >> kSubpixelBits);
  return bbox[0] <= bbox[2] && bbox[1] <= bbox[3];
}

// Front-facing: counter-clockwise to the viewer in NDC (y up) is clockwise in window space
// (y down), where it has a negative area2.
inline bool is_front(int64_t area2, FrontFace front_face) {
  return front_face == FrontFace::kCounterClockwise ? area2 < 0 : area2 > 0;
}

inline bool is_culled(bool front, CullMode cull) {
  return (cull == CullMode::kBack && !front) || (cull == CullMode::kFront && front);
}

// Window data of one polygon corner.
struct WindowVertex {
  int32_t X, Y;
  float z, inv_w;
  const float* var;  // nullptr: a clipper vertex, its varyings at clip_offset in the chunk
  int64_t clip_offset;
};

// A chunk's records, written in place at `count`: while the chunk is set up the vector is kept
// as long as its capacity (its records past `count` unset), and it is cut to `count` when done
// (also when a bad index throws). An append is then a compare and an increment, where
// std::vector::emplace_back stayed an out-of-line call a triangle (25 instructions of the
// ~115 a triangle of the 128 x 128 sphere's setup).
class TriangleAppender {
 public:
  TriangleAppender(std::vector<SetupTriangle>& v, size_t expected) : v_(v) {
    v_.clear();
    v_.resize(std::max(v_.capacity(), expected));
  }
  ~TriangleAppender() { v_.resize(count_); }
  TriangleAppender(const TriangleAppender&) = delete;
  TriangleAppender& operator=(const TriangleAppender&) = delete;
  size_t count() const { return count_; }
  SetupTriangle& append() {
    if (count_ == v_.size()) [[unlikely]]
      v_.resize(2 * count_ + 16);
    return v_[count_++];
  }
  SetupTriangle& operator[](size_t i) { return v_[i]; }

 private:
  std::vector<SetupTriangle>& v_;
  size_t count_ = 0;
};

// Emits the triangle (v(0), v(1), v(2)) of primitive `prim`, given its facing, with area2 != 0
// of the sign that matches the facing. Swaps v(1) and v(2) to make the area positive. v(k):
// vertex k as a WindowVertex; kClipped: some vertex may be a clipper's (its varyings fixed up
// at the chunk's end). A template, so that an unclipped triangle's vertices are read from the
// vertex arrays straight into the record (no WindowVertex on the stack, no fixup test).
template <bool kClipped, class VertexAt>
[[gnu::always_inline]] inline void emit(const VertexAt& v, int64_t area2, bool front, int32_t prim,
                                        const float* flat, int width, int height,
                                        std::vector<std::pair<int64_t, int64_t>>& fixups,
                                        TriangleAppender& out) {
  int order[3] = {0, 1, 2};
  if (area2 < 0) std::swap(order[1], order[2]), area2 = -area2;
  int32_t X[3], Y[3], bbox[4];
  for (int i = 0; i < 3; ++i) X[i] = v(order[i]).X, Y[i] = v(order[i]).Y;
  bool small;
  if (!bounding_box(X, Y, width, height, bbox, small)) return;
  const int64_t index = int64_t(out.count());
  SetupTriangle& t = out.append();  // in place: no copy of the record
  for (int i = 0; i < 3; ++i) {
    const WindowVertex w = v(order[i]);
    t.X[i] = X[i], t.Y[i] = Y[i], t.z[i] = w.z, t.inv_w[i] = w.inv_w;
    t.var[i] = w.var;
    if (kClipped && !w.var) fixups.push_back({index * 3 + i, w.clip_offset});
  }
  for (int k = 0; k < 4; ++k) t.bbox[k] = bbox[k];
  t.area2 = area2;
  t.flat = flat;
  t.primitive = prim;
  t.front_facing = front;
  t.small = small;
}

}  // namespace

namespace {

// outcode and to_window, forced inline: window_vertices calls them once a vertex, and GCC
// kept both out of line (4 % of the 128 x 128 sphere's one-thread frame in their own
// symbols, perf cpu-clock samples), the calls and their spills of the by-reference outputs
// included. The exported functions below are these.
[[gnu::always_inline]] inline uint8_t outcode_of(const glm::vec4& clip, GuardBand guard) {
  if (!std::isfinite(clip.x) || !std::isfinite(clip.y) || !std::isfinite(clip.z) ||
      !std::isfinite(clip.w))
    return kOutNonFinite;
  const double p[4] = {clip.x, clip.y, clip.z, clip.w};
  uint8_t code = 0;
  for (int plane = 0; plane < kPlaneCount; ++plane)
    if (plane_distance(plane, p, guard) < 0) code |= uint8_t(1u << plane);
  return code;
}

[[gnu::always_inline]] inline void window_of(const glm::vec4& clip, int width, int height,
                                             int32_t& X, int32_t& Y, float& z, float& inv_w) {
  inv_w = 1.0f / clip.w;
  const float xw = (clip.x * inv_w * 0.5f + 0.5f) * float(width);
  const float yw = (0.5f - clip.y * inv_w * 0.5f) * float(height);
  // Scaling by 256 is exact; the rounding is to nearest even in the default mode.
#if defined(__SSE2__)
  // Clamped, then rounded by cvtss2si in the current (MXCSR) mode, as nearbyint rounds: the
  // bounds are integers, so clamping before rounding gives what clamping after does, and the
  // clamped value converts exactly. Without SSE4.1 GCC makes nearbyint a libm call, two a
  // vertex (3 % of the 128 x 128 sphere's one-thread frame in them and to_window). The
  // caller's vertex is finite (its outcode has no kOutNonFinite), so no NaN reaches this.
  auto snap = [](float v) {
    return _mm_cvtss_si32(_mm_set_ss(std::clamp(v, -float(kMaxFixed), float(kMaxFixed))));
  };
  X = snap(xw * float(kSubpixelScale));
  Y = snap(yw * float(kSubpixelScale));
#else
  const float fx =
      std::clamp(std::nearbyint(xw * float(kSubpixelScale)), -float(kMaxFixed), float(kMaxFixed));
  const float fy =
      std::clamp(std::nearbyint(yw * float(kSubpixelScale)), -float(kMaxFixed), float(kMaxFixed));
  X = int32_t(fx);
  Y = int32_t(fy);
#endif
  z = std::clamp(clip.z * inv_w, 0.0f, 1.0f);
}

}  // namespace

uint8_t outcode(const glm::vec4& clip, GuardBand guard) { return outcode_of(clip, guard); }

void to_window(const glm::vec4& clip, int width, int height, int32_t& X, int32_t& Y, float& z,
               float& inv_w) {
  window_of(clip, width, height, X, Y, z, inv_w);
}

namespace {

void window_vertices_scalar(const glm::vec4* clip, int64_t begin, int64_t end, GuardBand guard,
                            int width, int height, PostVertices& post) {
  for (int64_t v = begin; v < end; ++v) {
    const uint8_t code = outcode_of(clip[v], guard);
    post.outcode[size_t(v)] = code;
    if (code == 0)
      window_of(clip[v], width, height, post.X[size_t(v)], post.Y[size_t(v)], post.z[size_t(v)],
                post.inv_w[size_t(v)]);
  }
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// Four vertices a time, each lane the scalar loop's operations in its order: the plane
// distances in double (vcvtps2pd is exact, and the add, subtract and multiply are the IEEE
// ones, never contracted by intrinsics), the window position in float, rounded by cvtps2dq
// in the current mode as cvtss2si is, and the clamps as min / max in the operand order that
// gives std::clamp's result (fragment_batch.cpp's depth clamp does the same). The window data
// is stored for every lane: PostVertices is valid only where the outcode is 0, and a lane
// with another outcode (a non-finite one included: the float operations raise no trap)
// leaves unread values. Returns the first vertex it did not do.
__attribute__((target("avx2"))) int64_t window_vertices_avx2(const glm::vec4* clip, int64_t begin,
                                                             int64_t end, GuardBand guard,
                                                             int width, int height,
                                                             PostVertices& post) {
  const __m256d gx = _mm256_set1_pd(double(guard.x)), gy = _mm256_set1_pd(double(guard.y));
  const __m256d min_w = _mm256_set1_pd(double(kMinClipW)), zero_d = _mm256_setzero_pd();
  const __m128 inf = _mm_set1_ps(std::numeric_limits<float>::infinity());
  const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
  const __m128 one = _mm_set1_ps(1.0f), half = _mm_set1_ps(0.5f), zero = _mm_setzero_ps();
  const __m128 fw = _mm_set1_ps(float(width)), fh = _mm_set1_ps(float(height));
  const __m128 scale = _mm_set1_ps(float(kSubpixelScale));
  const __m128 lo = _mm_set1_ps(-float(kMaxFixed)), hi = _mm_set1_ps(float(kMaxFixed));
  int64_t v = begin;
  for (; v + 4 <= end; v += 4) {
    __m128 x = _mm_loadu_ps(&clip[v].x), y = _mm_loadu_ps(&clip[v + 1].x);
    __m128 z = _mm_loadu_ps(&clip[v + 2].x), w = _mm_loadu_ps(&clip[v + 3].x);
    _MM_TRANSPOSE4_PS(x, y, z, w);  // now x = the four x, and so on
    // Finite: |c| < inf for all four components (a NaN compares false).
    const __m128 finite = _mm_and_ps(_mm_and_ps(_mm_cmplt_ps(_mm_and_ps(x, abs_mask), inf),
                                                _mm_cmplt_ps(_mm_and_ps(y, abs_mask), inf)),
                                     _mm_and_ps(_mm_cmplt_ps(_mm_and_ps(z, abs_mask), inf),
                                                _mm_cmplt_ps(_mm_and_ps(w, abs_mask), inf)));
    const __m256d xd = _mm256_cvtps_pd(x), yd = _mm256_cvtps_pd(y);
    const __m256d zd = _mm256_cvtps_pd(z), wd = _mm256_cvtps_pd(w);
    // plane_distance's expressions, plane by plane, each "< 0" its bit.
    const __m256d d[kPlaneCount] = {
        zd,                                        // kNear
        _mm256_sub_pd(wd, zd),                     // kFar
        _mm256_sub_pd(wd, min_w),                  // kW
        _mm256_add_pd(xd, _mm256_mul_pd(gx, wd)),  // kLeft
        _mm256_sub_pd(_mm256_mul_pd(gx, wd), xd),  // kRight
        _mm256_sub_pd(_mm256_mul_pd(gy, wd), yd),  // kTop
        _mm256_add_pd(yd, _mm256_mul_pd(gy, wd)),  // kBottom
    };
    // Each plane's "< 0" lanes (all ones in 64 bits) and its bit, OR-ed: the four codes in
    // 64-bit lanes; a lane with a non-finite component gets kOutNonFinite alone.
    __m256i codes = _mm256_setzero_si256();
    for (int plane = 0; plane < kPlaneCount; ++plane)
      codes = _mm256_or_si256(
          codes, _mm256_and_si256(_mm256_castpd_si256(_mm256_cmp_pd(d[plane], zero_d, _CMP_LT_OQ)),
                                  _mm256_set1_epi64x(int64_t(1) << plane)));
    const __m256i finite64 = _mm256_cvtepi32_epi64(_mm_castps_si128(finite));
    codes = _mm256_blendv_epi8(_mm256_set1_epi64x(kOutNonFinite), codes, finite64);
    // The low 32 bits of each 64-bit lane together, then packed to bytes (each < 256).
    const __m128i codes32 = _mm256_castsi256_si128(
        _mm256_permutevar8x32_epi32(codes, _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6)));
    const __m128i codes8 = _mm_packus_epi16(_mm_packus_epi32(codes32, codes32), codes32);
    const int32_t packed = _mm_cvtsi128_si32(codes8);
    std::memcpy(post.outcode.data() + v, &packed, 4);
    // window_of, four lanes.
    const __m128 inv_w = _mm_div_ps(one, w);
    const __m128 xw = _mm_mul_ps(_mm_add_ps(_mm_mul_ps(_mm_mul_ps(x, inv_w), half), half), fw);
    const __m128 yw = _mm_mul_ps(_mm_sub_ps(half, _mm_mul_ps(_mm_mul_ps(y, inv_w), half)), fh);
    auto snap = [&](__m128 t) __attribute__((target("avx2"))) {
      return _mm_cvtps_epi32(_mm_min_ps(hi, _mm_max_ps(lo, _mm_mul_ps(t, scale))));
    };
    _mm_storeu_si128(reinterpret_cast<__m128i*>(post.X.data() + v), snap(xw));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(post.Y.data() + v), snap(yw));
    _mm_storeu_ps(post.z.data() + v, _mm_min_ps(one, _mm_max_ps(zero, _mm_mul_ps(z, inv_w))));
    _mm_storeu_ps(post.inv_w.data() + v, inv_w);
  }
  return v;
}
#endif

}  // namespace

void window_vertices(const glm::vec4* clip, int64_t begin, int64_t end, GuardBand guard, int width,
                     int height, PostVertices& post, VectorIsa isa) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  if (isa == VectorIsa::kAvx2)
    begin = window_vertices_avx2(clip, begin, end, guard, width, height, post);
#else
  (void)isa;
#endif
  window_vertices_scalar(clip, begin, end, guard, width, height, post);
}

namespace {

[[noreturn, gnu::noinline, gnu::cold]] void throw_bad_index(int32_t prim,
                                                            const std::array<int32_t, 3>& tri,
                                                            int32_t vertex_count) {
  int32_t v = tri[0];
  for (int32_t k : tri)
    if (k < 0 || k >= vertex_count) {
      v = k;
      break;
    }
  throw std::out_of_range("glint::raster::Renderer::draw: triangle " + std::to_string(prim) +
                          " has vertex index " + std::to_string(v) + " out of range");
}

}  // namespace

void setup_triangles(const SetupContext& ctx, const std::array<int32_t, 3>* triangles,
                     int32_t begin, int32_t end, SetupChunk& out) {
  TriangleAppender triangles_out(out.triangles, size_t(end - begin));
  out.clip_varyings.clear();
  // Counted in locals, stored once at the end: `out` shares no cache line with another
  // chunk's (SetupChunk is cache-line aligned), but an increment through it a triangle is a
  // load and a store the compiler cannot keep in a register (SetupTriangle::area2 may alias).
  int64_t culled = 0, clipped = 0;
  std::vector<std::pair<int64_t, int64_t>>& fixups = out.fixups;
  fixups.clear();
  const PostVertices& post = *ctx.post;
  const int nvar = ctx.layout.count;
  const int W = ctx.width, H = ctx.height;
  // The common path's inputs in locals: read through ctx and post, each was loaded again a
  // triangle (the records written between may alias them, as far as the compiler knows; the
  // 128 x 128 sphere's setup 534k -> 520k instructions a frame, 0.971 of its time at 1 thread).
  const int32_t* const post_X = post.X.data();
  const int32_t* const post_Y = post.Y.data();
  const float* const post_z = post.z.data();
  const float* const post_inv_w = post.inv_w.data();
  const uint8_t* const post_outcode = post.outcode.data();
  const float* const varyings = ctx.varyings;
  const FrontFace front_face = ctx.state.front_face;
  const CullMode cull = ctx.state.cull;

  // The indices checked where they are read, one never-taken branch a triangle: a separate
  // pass over the draw's indices before setup was 1.6 % of the 128 x 128 sphere's one-thread
  // frame (perf samples).
  const uint32_t nv = uint32_t(ctx.vertex_count);
  for (int32_t prim = begin; prim < end; ++prim) {
    const std::array<int32_t, 3>& tri = triangles[prim];
    if ((uint32_t(tri[0]) >= nv) | (uint32_t(tri[1]) >= nv) | (uint32_t(tri[2]) >= nv)) [[unlikely]]
      throw_bad_index(prim, tri, ctx.vertex_count);
    const uint8_t c0 = post_outcode[tri[0]], c1 = post_outcode[tri[1]], c2 = post_outcode[tri[2]];
    const float* flat = varyings + size_t(tri[0]) * size_t(nvar);  // provoking vertex
    if (((c0 | c1 | c2) & kOutNonFinite) || (c0 & c1 & c2)) {      // bad, or all outside one plane
      ++culled;
      continue;
    }
    if ((c0 | c1 | c2) == 0) {  // the common case: no clipping
      // The facing from the snapped positions straight from the vertex arrays, and the
      // vertices gathered only for a triangle that survives it: about half of a closed mesh's
      // triangles face away, and gathering first (to the stack, then reading X and Y back)
      // cost the 128 x 128 sphere's setup a store-forwarding stall a triangle.
      const int32_t X[3] = {post_X[tri[0]], post_X[tri[1]], post_X[tri[2]]},
                    Y[3] = {post_Y[tri[0]], post_Y[tri[1]], post_Y[tri[2]]};
      const int64_t area2 = area2_of(X, Y);
      const bool front = is_front(area2, front_face);
      if (area2 == 0 || is_culled(front, cull)) {
        ++culled;
        continue;
      }
      auto vertex = [&](int k) {
        const int32_t v = tri[size_t(k)];
        return WindowVertex{
            X[k], Y[k], post_z[v], post_inv_w[v], varyings + size_t(v) * size_t(nvar), 0};
      };
      const size_t before = triangles_out.count();
      emit<false>(vertex, area2, front, prim, flat, W, H, fixups, triangles_out);
      if (triangles_out.count() == before) ++culled;  // off-screen
      continue;
    }

    // Clip the triangle as a polygon against the planes its vertices are outside of.
    ++clipped;
    ClipVertex buf[2][kMaxPolygon]{};  // zeroed: unused varyings are copied too
    int n = 3;
    for (int i = 0; i < 3; ++i) {
      const glm::vec4& c = ctx.clip[tri[i]];
      ClipVertex& cv = buf[0][i];
      cv.p[0] = c.x, cv.p[1] = c.y, cv.p[2] = c.z, cv.p[3] = c.w;
      const float* src = ctx.varyings + size_t(tri[i]) * size_t(nvar);
      std::copy(src, src + nvar, cv.v);
      cv.original = tri[i];
    }
    int cur = 0;
    const uint8_t any = c0 | c1 | c2;
    for (int plane = 0; plane < kPlaneCount && n >= 3; ++plane) {
      if (!(any & (1u << plane))) continue;
      n = clip_polygon(plane, ctx.guard, nvar, buf[cur], n, buf[1 - cur]);
      cur = 1 - cur;
    }
    if (n < 3) {
      ++culled;
      continue;
    }
    WindowVertex w[kMaxPolygon];
    for (int i = 0; i < n; ++i) {
      const ClipVertex& cv = buf[cur][i];
      if (cv.original >= 0) {  // an original vertex: exactly the data its neighbours use
        const int32_t v = cv.original;
        w[i] = {
            post.X[v], post.Y[v], post.z[v], post.inv_w[v], ctx.varyings + size_t(v) * size_t(nvar),
            0};
      } else {
        const glm::vec4 c(float(cv.p[0]), float(cv.p[1]), float(cv.p[2]),
                          std::max(float(cv.p[3]), kMinClipW));
        to_window(c, W, H, w[i].X, w[i].Y, w[i].z, w[i].inv_w);
        w[i].var = nullptr;
        w[i].clip_offset = int64_t(out.clip_varyings.size());
        out.clip_varyings.insert(out.clip_varyings.end(), cv.v, cv.v + kMaxVaryings);
      }
    }
    // Facing of the whole polygon (the sum of its fan's areas); fan triangles whose snapped
    // area has the other sign or is zero are snapping slivers and are dropped.
    int64_t total = 0, areas[kMaxPolygon];
    for (int i = 1; i + 1 < n; ++i) {
      const int32_t X[3] = {w[0].X, w[i].X, w[i + 1].X}, Y[3] = {w[0].Y, w[i].Y, w[i + 1].Y};
      areas[i] = area2_of(X, Y);
      total += areas[i];
    }
    const bool front = is_front(total, ctx.state.front_face);
    if (total == 0 || is_culled(front, ctx.state.cull)) {
      ++culled;
      continue;
    }
    const size_t before = triangles_out.count();
    for (int i = 1; i + 1 < n; ++i) {
      if (areas[i] == 0 || (areas[i] < 0) != (total < 0)) continue;
      const WindowVertex* fan[3] = {&w[0], &w[i], &w[i + 1]};
      emit<true>([&](int k) { return *fan[k]; }, areas[i], front, prim, flat, W, H, fixups,
                 triangles_out);
    }
    if (triangles_out.count() == before) ++culled;
  }
  for (const auto& [slot, offset] : fixups)
    triangles_out[size_t(slot / 3)].var[slot % 3] = out.clip_varyings.data() + offset;
  out.culled = culled, out.clipped = clipped;
}

}  // namespace glint::raster::detail
