// Maximum specular points: the paper's per-triangle least-squares solve (method.md §2),
// its residual and rank tests, the merge of duplicates, and the exact-maximum refinement.
#include "glint/highlight/specular_points.h"
#include "glint/core/finite.h"
#include "glint/core/union_find.h"
#include "glint/core/vector_isa.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#include <immintrin.h>
#endif

#include <Eigen/Dense>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "glint/core/error.h"
#include "glint/curvature/line_field.h"

namespace glint::highlight {

namespace {

// True when one of the n doubles at x is an infinity or a NaN (x - x is 0 for every finite x,
// NaN otherwise). Two lanes at a time without a branch: the frames were scanned every frame
// (a prepared scene's are now scanned once, FramesCheck), and the per-vertex loop below, with
// its finiteness test per value, cost the 128 x 128 sphere's frame 4.5 %; only frames that
// fail this scan take that loop, to name the vertex.
bool any_nonfinite(const double* x, size_t n) {
  size_t i = 0;
  bool bad = false;
#if defined(__SSE2__)
  __m128d unordered = _mm_setzero_pd();
  for (; i + 2 <= n; i += 2) {
    const __m128d v = _mm_loadu_pd(x + i), d = _mm_sub_pd(v, v);
    unordered = _mm_or_pd(unordered, _mm_cmpunord_pd(d, d));
  }
  bad = _mm_movemask_pd(unordered) != 0;
#endif
  for (; i < n; ++i) bad |= !std::isfinite(x[i]);
  return bad;
}

bool any_nonfinite(const std::vector<glm::dvec3>& v) {
  static_assert(sizeof(glm::dvec3) == 3 * sizeof(double));
  return any_nonfinite(&v.data()->x, 3 * v.size());
}

bool any_nonfinite(const std::vector<double>& v) { return any_nonfinite(v.data(), v.size()); }

}  // namespace

void validate_principal_frames(const PrincipalFrames& frames, int32_t vertex_count,
                               const std::string& source, FramesCheck check) {
  const size_t n = static_cast<size_t>(vertex_count);
  if (frames.normal.size() != n || frames.e_max.size() != n || frames.e_min.size() != n ||
      frames.kappa_max.size() != n || frames.kappa_min.size() != n ||
      (!frames.anisotropy_weight.empty() && frames.anisotropy_weight.size() != n))
    throw InputError(source, "principal frames",
                     "expected " + std::to_string(vertex_count) + " entries per array");
  if (check == FramesCheck::kSizesOnly) return;
  if (!any_nonfinite(frames.normal) && !any_nonfinite(frames.e_max) &&
      !any_nonfinite(frames.e_min) && !any_nonfinite(frames.kappa_max) &&
      !any_nonfinite(frames.kappa_min) && !any_nonfinite(frames.anisotropy_weight))
    return;
  for (size_t i = 0; i < n; ++i) {
    if (!all_finite(frames.normal[i]) || !all_finite(frames.e_max[i]) ||
        !all_finite(frames.e_min[i]) || !std::isfinite(frames.kappa_max[i]) ||
        !std::isfinite(frames.kappa_min[i]) ||
        (!frames.anisotropy_weight.empty() && !std::isfinite(frames.anisotropy_weight[i])))
      throw InputError(source, "principal frames: vertex " + std::to_string(i), "non-finite value");
  }
}

void validate_specular_point_options(const SpecularPointOptions& o, const std::string& file,
                                     const std::string& place) {
  auto bad = [&](const char* field, const std::string& what) {
    throw InputError(file, place + "/" + field, what);
  };
  if (!(o.barycentric_eps >= 0.0 && o.barycentric_eps <= 1.0))
    bad("barycentric_eps", "must be in [0, 1]");
  if (!(o.max_relative_residual > 0.0 && o.max_relative_residual <= 1.0))
    bad("max_relative_residual", "must be in (0, 1]");
  if (!(o.rank_threshold > 0.0 && o.rank_threshold < 1.0))
    bad("rank_threshold", "must be in (0, 1)");
  if (!(o.merge_tolerance >= 0.0) || !std::isfinite(o.merge_tolerance))
    bad("merge_tolerance", "must be a finite number >= 0");
  if (o.newton_iterations < 0 || o.newton_iterations > 100)
    bad("newton_iterations", "must be in [0, 100]");
}

glm::dvec3 to_light(const ObjectLight& light, const glm::dvec3& x) {
  glm::dvec3 d(0.0);
  switch (light.kind) {
    case LightKind::kDirectional:
      d = light.direction;
      break;
    case LightKind::kPoint:
      d = light.position - x;
      break;
  }
  const double len = glm::length(d);
  return len > 0 ? d / len : glm::dvec3(0.0);
}

bool light_direction_constant(LightKind kind) {
  switch (kind) {
    case LightKind::kDirectional:
      return true;
    case LightKind::kPoint:
      return false;
  }
  return false;
}

glm::dvec3 to_eye(const ObjectEye& eye, const glm::dvec3& x) {
  const glm::dvec3 d = eye.orthographic ? eye.direction : eye.position - x;
  const double len = glm::length(d);
  return len > 0 ? d / len : glm::dvec3(0.0);
}

namespace {

// normalize(l + v) for unit l, v; zero when either is zero or they are opposite.
glm::dvec3 halfway_from(const glm::dvec3& l, const glm::dvec3& v) {
  if (l == glm::dvec3(0.0) || v == glm::dvec3(0.0)) return glm::dvec3(0.0);
  const glm::dvec3 h = l + v;
  const double len = glm::length(h);
  // |L + V| below 1e-9 means L and V are opposite to within ~1e-9 rad: H is undefined there.
  return len > 1e-9 ? h / len : glm::dvec3(0.0);
}

}  // namespace

glm::dvec3 halfway_at(const ObjectLight& light, const ObjectEye& eye, const glm::dvec3& x) {
  return halfway_from(to_light(light, x), to_eye(eye, x));
}

namespace {

// What the per-triangle solve reads of each vertex, computed once per vertex (a vertex is
// shared by about six triangles): H, and D = N - H with |D|^2 (negative when H is undefined,
// |L + V| ~ 0). The bound that culls most triangles (residual_exceeds_everywhere) then reads
// only d and dd, side by side.
// Left uninitialized (vertex_terms writes every member of every vertex): the search makes a
// fresh array each frame; zeroing it first cost H per vertex 6 % (the 128 x 128 sphere).
struct VertexTerms {
  glm::dvec3 d;
  double dd;
  glm::dvec3 h;
};
// The lane kernels store and load D and |D|^2 as four doubles in a row (store_terms,
// gather_terms).
static_assert(sizeof(glm::dvec3) == 24 && offsetof(VertexTerms, dd) == 24 &&
              offsetof(VertexTerms, h) == 32 && sizeof(VertexTerms) == 56);

// One vertex's terms, from its L and V (to_light, to_eye) and render normal n.
inline void terms_from(const glm::dvec3& l, const glm::dvec3& v, const glm::dvec3& n,
                       VertexTerms& t) {
  const glm::dvec3 h = halfway_from(l, v);
  t.h = h;
  if (h == glm::dvec3(0.0)) {
    t.d = glm::dvec3(0.0), t.dd = -1;
    return;
  }
  t.d = n - h;
  t.dd = glm::dot(t.d, t.d);
}

#if defined(__SSE2__)
// The per-vertex terms and the residual bound's cull two vertices or triangles at a time in
// SSE2 lanes and, where the CPU has AVX2, four in AVX lanes: specular_points_terms.inc written
// once, included for each width. The terms are division and square-root bound (six divisions,
// two roots a vertex): two lanes are twice the scalar loop's throughput and four 1.7 times
// two's (halfway_per_vertex 0.0184 -> 0.0109 ms on the 128 x 128 sphere); the cull four
// triangles a time 1.27 times two's (point_search 0.0249 -> 0.0195 ms).
namespace sse2 {
using V = __m128d;
constexpr int kLanes = 2;
inline V set1(double a) { return _mm_set1_pd(a); }
inline V add(V a, V b) { return _mm_add_pd(a, b); }
inline V sub(V a, V b) { return _mm_sub_pd(a, b); }
inline V mul(V a, V b) { return _mm_mul_pd(a, b); }
inline V div(V a, V b) { return _mm_div_pd(a, b); }
inline V sqrt_lanes(V a) { return _mm_sqrt_pd(a); }
inline V greater(V a, V b) { return _mm_cmpgt_pd(a, b); }
inline V equal(V a, V b) { return _mm_cmpeq_pd(a, b); }
inline V and_lanes(V a, V b) { return _mm_and_pd(a, b); }
inline V or_lanes(V a, V b) { return _mm_or_pd(a, b); }
inline V andnot(V a, V b) { return _mm_andnot_pd(a, b); }
inline V gather(const glm::dvec3* p, int c) { return _mm_set_pd(p[1][c], p[0][c]); }
// Lane k's D, |D|^2 and H into out[k] (VertexTerms' d, dd side by side, then h).
inline void store_terms(VertexTerms* out, V dx, V dy, V dz, V dd, V hx, V hy, V hz) {
  _mm_storeu_pd(&out[0].d.x, _mm_unpacklo_pd(dx, dy)),
      _mm_storeu_pd(&out[1].d.x, _mm_unpackhi_pd(dx, dy));
  _mm_storeu_pd(&out[0].d.z, _mm_unpacklo_pd(dz, dd)),
      _mm_storeu_pd(&out[1].d.z, _mm_unpackhi_pd(dz, dd));
  _mm_storeu_pd(&out[0].h.x, _mm_unpacklo_pd(hx, hy)),
      _mm_storeu_pd(&out[1].h.x, _mm_unpackhi_pd(hx, hy));
  _mm_store_sd(&out[0].h.z, hz), _mm_storeh_pd(&out[1].h.z, hz);
}
inline V min_lanes(V a, V b) { return _mm_min_pd(a, b); }
inline V max_lanes(V a, V b) { return _mm_max_pd(a, b); }
inline int movemask(V a) { return _mm_movemask_pd(a); }
// Corner k's D and |D|^2 of triangles tris[0 .. 2), a triangle a lane.
inline void gather_terms(const VertexTerms* terms, const std::array<int32_t, 3>* tris, int k, V& x,
                         V& y, V& z, V& dd) {
  // Each vertex's (d.x, d.y) and (d.z, dd) in one load, paired up across the two triangles.
  const VertexTerms &a = terms[tris[0][size_t(k)]], &b = terms[tris[1][size_t(k)]];
  const V a0 = _mm_loadu_pd(&a.d.x), a1 = _mm_loadu_pd(&a.d.z);
  const V b0 = _mm_loadu_pd(&b.d.x), b1 = _mm_loadu_pd(&b.d.z);
  x = _mm_unpacklo_pd(a0, b0), y = _mm_unpackhi_pd(a0, b0);
  z = _mm_unpacklo_pd(a1, b1), dd = _mm_unpackhi_pd(a1, b1);
}
#include "specular_points_terms.inc"
}  // namespace sse2

// (A region, not an attribute a function, so that every function of the included file is
// compiled for AVX2: core/vector_isa.h.)
GLINT_AVX2_BEGIN
namespace avx2 {
using V = __m256d;
constexpr int kLanes = 4;
inline V set1(double a) { return _mm256_set1_pd(a); }
inline V add(V a, V b) { return _mm256_add_pd(a, b); }
inline V sub(V a, V b) { return _mm256_sub_pd(a, b); }
inline V mul(V a, V b) { return _mm256_mul_pd(a, b); }
inline V div(V a, V b) { return _mm256_div_pd(a, b); }
inline V sqrt_lanes(V a) { return _mm256_sqrt_pd(a); }
inline V greater(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OS); }  // as cmpgtpd
inline V equal(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }    // as cmpeqpd
inline V and_lanes(V a, V b) { return _mm256_and_pd(a, b); }
inline V or_lanes(V a, V b) { return _mm256_or_pd(a, b); }
inline V andnot(V a, V b) { return _mm256_andnot_pd(a, b); }
inline V gather(const glm::dvec3* p, int c) {
  return _mm256_set_pd(p[3][c], p[2][c], p[1][c], p[0][c]);
}
// Lane k's D, |D|^2 and H into out[k] (VertexTerms' d, dd side by side, then h): a 4 x 4
// transpose of (D, |D|^2), and H's x, y in pairs with z alone (a whole vector at h would write
// into the next vertex's record, which may be past the array or another chunk's).
inline void store_terms(VertexTerms* out, V dx, V dy, V dz, V dd, V hx, V hy, V hz) {
  const V t0 = _mm256_unpacklo_pd(dx, dy), t1 = _mm256_unpackhi_pd(dx, dy);  // x y of 0 2, of 1 3
  const V t2 = _mm256_unpacklo_pd(dz, dd), t3 = _mm256_unpackhi_pd(dz, dd);  // z dd of 0 2, 1 3
  _mm256_storeu_pd(&out[0].d.x, _mm256_permute2f128_pd(t0, t2, 0x20));
  _mm256_storeu_pd(&out[1].d.x, _mm256_permute2f128_pd(t1, t3, 0x20));
  _mm256_storeu_pd(&out[2].d.x, _mm256_permute2f128_pd(t0, t2, 0x31));
  _mm256_storeu_pd(&out[3].d.x, _mm256_permute2f128_pd(t1, t3, 0x31));
  const V u0 = _mm256_unpacklo_pd(hx, hy), u1 = _mm256_unpackhi_pd(hx, hy);
  const __m128d z01 = _mm256_castpd256_pd128(hz), z23 = _mm256_extractf128_pd(hz, 1);
  _mm_storeu_pd(&out[0].h.x, _mm256_castpd256_pd128(u0)), _mm_store_sd(&out[0].h.z, z01);
  _mm_storeu_pd(&out[1].h.x, _mm256_castpd256_pd128(u1)), _mm_storeh_pd(&out[1].h.z, z01);
  _mm_storeu_pd(&out[2].h.x, _mm256_extractf128_pd(u0, 1)), _mm_store_sd(&out[2].h.z, z23);
  _mm_storeu_pd(&out[3].h.x, _mm256_extractf128_pd(u1, 1)), _mm_storeh_pd(&out[3].h.z, z23);
}
inline V min_lanes(V a, V b) { return _mm256_min_pd(a, b); }
inline V max_lanes(V a, V b) { return _mm256_max_pd(a, b); }
inline int movemask(V a) { return _mm256_movemask_pd(a); }
// Corner k's D and |D|^2 of triangles tris[0 .. 4), a triangle a lane.
inline void gather_terms(const VertexTerms* terms, const std::array<int32_t, 3>* tris, int k, V& x,
                         V& y, V& z, V& dd) {
  // Each vertex's (d.x, d.y, d.z, dd) in one load, then a 4 x 4 transpose: triangle l in lane l.
  const VertexTerms &a = terms[tris[0][size_t(k)]], &b = terms[tris[1][size_t(k)]],
                    &c = terms[tris[2][size_t(k)]], &d = terms[tris[3][size_t(k)]];
  const V ra = _mm256_loadu_pd(&a.d.x), rb = _mm256_loadu_pd(&b.d.x);
  const V rc = _mm256_loadu_pd(&c.d.x), rd = _mm256_loadu_pd(&d.d.x);
  const V t0 = _mm256_unpacklo_pd(ra, rb), t1 = _mm256_unpackhi_pd(ra, rb);  // x z of a b, y dd
  const V t2 = _mm256_unpacklo_pd(rc, rd), t3 = _mm256_unpackhi_pd(rc, rd);  // x z of c d, y dd
  x = _mm256_permute2f128_pd(t0, t2, 0x20), y = _mm256_permute2f128_pd(t1, t3, 0x20);
  z = _mm256_permute2f128_pd(t0, t2, 0x31), dd = _mm256_permute2f128_pd(t1, t3, 0x31);
}
#include "specular_points_terms.inc"
}  // namespace avx2
GLINT_AVX2_END
#endif

// halfway_at at every vertex, with what does not depend on the point (a directional light's
// L, an orthographic eye's V) normalised once: the same operations on the same values, so the
// same bits as halfway_at's.
// avx2_lanes: four vertices a time (SpecularPointOptions::isa, where the CPU has AVX2).
void vertex_terms(const mesh::TriangleMesh& mesh, const ObjectLight& light, const ObjectEye& eye,
                  [[maybe_unused]] bool avx2_lanes, int64_t begin, int64_t end, VertexTerms* out) {
  const bool fixed_l = light_direction_constant(light.kind), fixed_v = eye.orthographic;
  const glm::dvec3 l0 = fixed_l ? to_light(light, glm::dvec3(0.0)) : glm::dvec3(0.0);
  const glm::dvec3 v0 = fixed_v ? to_eye(eye, glm::dvec3(0.0)) : glm::dvec3(0.0);
  int64_t i = begin;
#if defined(__SSE2__)
  if (avx2_lanes) i = avx2::vertex_terms(mesh, light, eye, fixed_l, fixed_v, l0, v0, i, end, out);
  i = sse2::vertex_terms(mesh, light, eye, fixed_l, fixed_v, l0, v0, i, end, out);
#endif
  for (; i < end; ++i) {
    const glm::dvec3& x = mesh.positions[size_t(i)];
    terms_from(fixed_l ? l0 : to_light(light, x), fixed_v ? v0 : to_eye(eye, x),
               mesh.normals[size_t(i)], out[i]);
  }
}

enum class Outcome : uint8_t { kNone, kDegenerate, kRankDeficient, kOutside, kResidual, kOk };

struct TriangleSolution {
  Outcome outcome = Outcome::kNone;
  bool ridge = false;   // rank 1, solved with options.ridges (a line of solutions)
  bool culled = false;  // kResidual from residual_exceeds_everywhere, without a solve
  double alpha = 0, beta = 0;
  double relative_residual = 0;
};

Eigen::Vector3d to_eigen(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// True when no point of the triangle grown by eps can pass the residual test, so that the
// solve may be skipped: the kept points are exactly those without this test.
//
// The residual at barycentrics b is r(b) = b_0 D_0 + b_1 D_1 + b_2 D_2 (A x - b of the solve,
// x = (b_0, b_1)). A solution is kept only if b lies in P = {sum b = 1, -eps <= b_k <= 1 + eps}
// AND |r(b)| <= max_relative_residual * d_max; the least-squares b minimises |r| over the
// plane, so if |r| exceeds the threshold all over P, every outcome is a rejection (residual,
// or outside when the minimiser leaves P). For a unit u, |r(b)| >= u.r(b) = sum b_k c_k with
// c_k = u.D_k, a linear function whose minimum over P is at one of P's vertices, the
// permutations of (1 + eps, -eps, 0); it is at least (1 + eps) c_min - eps c_max. u is the
// direction of S = D_0 + D_1 + D_2: far from the highlight the D_k nearly agree and the bound
// is close to |D|, which culls almost every triangle of a mesh. Evaluated without square
// roots: with c'_k = S.D_k = |S| c_k the test lower > t d_max reads L' > 0 and
// L'^2 > t^2 d_max^2 |S|^2, L' = (1 + eps) c'_min - eps c'_max. The margin 1e-9 in t covers
// rounding (here and in the solve's own residual, ~1e-15 relative).
bool residual_exceeds_everywhere(const glm::dvec3 d[3], double d_max_squared,
                                 const SpecularPointOptions& options) {
  const glm::dvec3 sum = (d[0] + d[1]) + d[2];
  const double len_squared = glm::dot(sum, sum);
  if (!(len_squared > 1e-24)) return false;
  const double c0 = glm::dot(sum, d[0]), c1 = glm::dot(sum, d[1]), c2 = glm::dot(sum, d[2]);
  const double c_min = std::min({c0, c1, c2}), c_max = std::max({c0, c1, c2});
  const double eps = options.barycentric_eps;
  const double lower = (1.0 + eps) * c_min - eps * c_max;
  const double t = options.max_relative_residual + 1e-9;
  return lower > 0 && lower * lower > t * t * d_max_squared * len_squared;
}

// The test that skips a whole search cluster (search_clusters.h), with what of it depends on
// the frame alone: the light's and the eye's directions where they are fixed (unit), the
// bound's eps and t.
struct ClusterBound {
  bool fixed_l = false, fixed_v = false;
  glm::dvec3 l{0.0}, v{0.0};              // where fixed
  glm::dvec3 light_at{0.0}, eye_at{0.0};  // where not
  double eps = 0, t = 0;

  ClusterBound(const ObjectLight& light, const ObjectEye& eye, const SpecularPointOptions& o)
      : fixed_l(light_direction_constant(light.kind)),
        fixed_v(eye.orthographic),
        l(fixed_l ? to_light(light, glm::dvec3(0.0)) : glm::dvec3(0.0)),
        v(fixed_v ? to_eye(eye, glm::dvec3(0.0)) : glm::dvec3(0.0)),
        light_at(light.position),
        eye_at(eye.position),
        eps(o.barycentric_eps),
        t(o.max_relative_residual + 1e-9) {}

  // A unit direction from the cluster's centre towards p, and its spread over the cluster.
  static bool towards(const glm::dvec3& p, const SearchCluster& c, glm::dvec3& d, double& spread) {
    const glm::dvec3 a = p - c.centre;
    const double len = std::sqrt(glm::dot(a, a));
    if (!(len > 0) || !(len < 1e300)) return false;
    const double inv = 1.0 / len;
    d = a * inv, spread = 2.0 * c.radius * inv;
    return true;
  }

  // True when residual_exceeds_everywhere holds for every triangle of cluster c, whatever its
  // vertices' positions and render normals within the cluster's balls: the search may then
  // skip the cluster, its counters being what the triangles' own bounds would give.
  //
  // Why it holds. V(x) = (E - x) / |E - x| over the position ball B(p, R): for vectors a, b,
  // |a/|a| - b/|b|| <= 2 |a - b| / |b|, so |V(x) - V(p)| <= 2 R / |E - p| (0 for an orthographic
  // eye), and the same for a point light's L. W = L + V is then within rho_w = rho_l + rho_v of
  // W(p), and H = W / |W| within rho_h = 2 rho_w / |W(p)| of H(p), W never zero where |W(p)| >
  // rho_w. Every D_k = N_k - H_k of the cluster is so in the ball B(c, rho), c = normal_centre -
  // H(p), rho = normal_radius + rho_h. In the triangle's bound, S = D_0 + D_1 + D_2 is 3 times a
  // point of that (convex) ball, so its direction u is within asin(rho / |c|) of c: u.c >=
  // sqrt(|c|^2 - rho^2), and each c_k = u.D_k >= lo = sqrt(|c|^2 - rho^2) - rho, while c_k and
  // |D_k| are at most hi = |c| + rho. The bound culls when (1 + eps) c_min - eps c_max > t d_max
  // (t with its 1e-9), which (1 + eps) lo - eps hi > t hi implies. Rounding: the vertex terms
  // and this test each err by a few ulps of quantities of order 1 (|D| <= 2): rho gains 1e-12,
  // and the inequality must hold by 1e-7 hi, so the computed triangle test agrees. |W(p)| - rho_w
  // > 1e-3 keeps every vertex's H defined (no kDegenerate vertex: an eye or a point light
  // within the cluster's position ball makes rho_w >= 2 and fails it) and |c| - rho > 1e-6
  // keeps |S|^2 far above the bound's 1e-24.
  bool culled(const SearchCluster& c) const {
    if (!(c.radius < 1e300) || !(c.normal_radius < 1e300)) return false;  // NaN or infinite
    glm::dvec3 lc = l, vc = v;
    double rho_l = 0, rho_v = 0;
    if ((!fixed_l && !towards(light_at, c, lc, rho_l)) ||
        (!fixed_v && !towards(eye_at, c, vc, rho_v)))
      return false;
    const glm::dvec3 w = lc + vc;
    const double w_len = std::sqrt(glm::dot(w, w)), rho_w = rho_l + rho_v;
    if (!(w_len - rho_w > 1e-3)) return false;
    const double inv = 1.0 / w_len;
    const double rho = c.normal_radius + 2.0 * rho_w * inv + 1e-12;
    const glm::dvec3 d = c.normal_centre - w * inv;
    const double c2 = glm::dot(d, d), c_len = std::sqrt(c2);
    if (!(c_len - rho > 1e-6)) return false;
    // (1 + eps) (sqrt(|c|^2 - rho^2) - rho) - (eps + t) hi > 1e-7 hi, squared (both sides
    // positive; the squares' rounding is far inside the 1e-7).
    const double hi = c_len + rho, rhs = (1.0 + eps) * rho + (eps + t + 1e-7) * hi;
    return (1.0 + eps) * (1.0 + eps) * (c2 - rho * rho) > rhs * rhs;
  }
};

// f(alpha, beta) = N^.H^ with N, H the affine interpolants (defined outside the triangle too),
// and its gradient with respect to (alpha, beta).
struct Objective {
  glm::dvec3 n2, dn0, dn1, h2, dh0, dh1;  // N = n2 + a dn0 + b dn1, same for H

  double value(double a, double b, glm::dvec2* grad) const {
    const glm::dvec3 n = n2 + a * dn0 + b * dn1, h = h2 + a * dh0 + b * dh1;
    const double ln = glm::length(n), lh = glm::length(h);
    if (ln < 1e-300 || lh < 1e-300) {
      if (grad) *grad = glm::dvec2(0.0);
      return -1.0;
    }
    const glm::dvec3 nh = n / ln, hh = h / lh;
    const double f = glm::dot(nh, hh);
    if (grad) {
      // d(n^) = (I - n^ n^T) dN / |N|, so df = g_n . dN + g_h . dH.
      const glm::dvec3 g_n = (hh - f * nh) / ln, g_h = (nh - f * hh) / lh;
      *grad = glm::dvec2(glm::dot(g_n, dn0) + glm::dot(g_h, dh0),
                         glm::dot(g_n, dn1) + glm::dot(g_h, dh1));
    }
    return f;
  }
};

// Newton ascent with a finite-difference Hessian and backtracking; falls back to a bounded
// gradient step where the Hessian is not negative definite. Where the gradient vanishes but
// the Hessian is not negative definite (a saddle or a minimum of N^.H^, where the linear
// solution can land: tests/stability, "saddle") it leaves along the direction of largest
// curvature instead of stopping there. Unconstrained: the caller applies the barycentric test
// to the result, so a maximum outside the triangle is left to the neighbour that holds it.
void refine_exact(const Objective& obj, int iterations, double* alpha, double* beta) {
  double a = *alpha, b = *beta;
  glm::dvec2 g;
  double f = obj.value(a, b, &g);
  for (int it = 0; it < iterations; ++it) {
    const double gn = glm::length(g);
    const double step_h = 1e-6;
    glm::dvec2 ga, gb;
    obj.value(a + step_h, b, &ga);
    obj.value(a, b + step_h, &gb);
    glm::dvec2 gam, gbm;
    obj.value(a - step_h, b, &gam);
    obj.value(a, b - step_h, &gbm);
    const double haa = (ga.x - gam.x) / (2 * step_h), hbb = (gb.y - gbm.y) / (2 * step_h);
    const double hab = 0.5 * ((ga.y - gam.y) + (gb.x - gbm.x)) / (2 * step_h);
    const double det = haa * hbb - hab * hab;
    glm::dvec2 step;
    if (!(gn > 1e-15)) {
      // No slope: a maximum unless some direction curves upwards.
      const double largest = 0.5 * (haa + hbb) + std::hypot(0.5 * (haa - hbb), hab);
      if (!(largest > 0)) break;
      const glm::dvec2 v1(hab, largest - haa), v2(largest - hbb, hab);
      const glm::dvec2 v = glm::dot(v1, v1) >= glm::dot(v2, v2) ? v1 : v2;
      if (!(glm::length(v) > 0)) break;
      step = v / glm::length(v) * 0.1;
    } else if (haa < 0 && det > 0) {
      step = glm::dvec2(-(hbb * g.x - hab * g.y) / det, -(-hab * g.x + haa * g.y) / det);
    } else {
      step = g / gn * 0.1;
    }
    const double sl = glm::length(step);
    if (sl > 0.25) step *= 0.25 / sl;  // stay near the triangle: barycentric units
    bool improved = false;
    for (int k = 0; k < 30; ++k) {
      glm::dvec2 g_new;
      const double f_new = obj.value(a + step.x, b + step.y, &g_new);
      if (f_new >= f) {
        a += step.x;
        b += step.y;
        f = f_new;
        g = g_new;
        improved = true;
        break;
      }
      step *= 0.5;
    }
    if (!improved || glm::length(step) < 1e-14) break;
  }
  if (std::isfinite(a) && std::isfinite(b)) {
    *alpha = a;
    *beta = b;
  }
}

TriangleSolution solve_triangle(const mesh::TriangleMesh& mesh, const std::array<int32_t, 3>& tri,
                                const VertexTerms* terms, const SpecularPointOptions& options) {
  TriangleSolution s;
  glm::dvec3 d[3];
  double d_max_squared = 0;
  for (int k = 0; k < 3; ++k) {
    const VertexTerms& t = terms[tri[k]];
    if (t.dd < 0) {  // H undefined at the vertex
      s.outcome = Outcome::kDegenerate;
      return s;
    }
    d[k] = t.d;
    d_max_squared = std::max(d_max_squared, t.dd);
  }
  if (options.cull_by_bound && options.solve == SpecularSolve::kLinear &&
      residual_exceeds_everywhere(d, d_max_squared, options)) {
    s.outcome = Outcome::kResidual;
    s.culled = true;
    return s;
  }
  glm::dvec3 n[3], h[3];
  for (int k = 0; k < 3; ++k) n[k] = mesh.normals[tri[k]], h[k] = terms[tri[k]].h;
  // max_k |D_k| (sqrt is monotonic and correctly rounded: the same as the max of the lengths).
  const double d_max = std::sqrt(d_max_squared);
  Eigen::Matrix<double, 3, 2> A;
  A.col(0) = to_eigen(d[0] - d[2]);
  A.col(1) = to_eigen(d[1] - d[2]);
  const Eigen::Vector3d b = -to_eigen(d[2]);
  // Scale so that the largest column is unit: the rank threshold is then relative. D_i are
  // differences of unit vectors (|D_i| <= 2), so a column below 1e-12 is rounding noise.
  const double scale = std::max(A.col(0).norm(), A.col(1).norm());
  if (!(scale > 1e-12)) {
    s.outcome = Outcome::kRankDeficient;
    return s;
  }
  Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 3, 2>> qr(A / scale);
  qr.setThreshold(options.rank_threshold);
  Eigen::Vector2d x;
  if (qr.rank() == 2) {
    x = qr.solve(b / scale);
  } else if (qr.rank() == 1 && options.ridges) {
    // A line of solutions: take the one nearest the centroid, x = x_c + v (w.(b - A x_c)) / |w|^2
    // with v the unit right singular vector of the nonzero singular value and w = A v, so
    // that w spans the range of A. v is the dominant eigenvector of the 2x2 A^T A (its gap
    // is sigma0^2 when rank is 1, so it is well conditioned).
    const Eigen::Matrix<double, 3, 2> As = A / scale;
    const Eigen::Vector3d bs = b / scale;
    const double p = As.col(0).squaredNorm(), r = As.col(1).squaredNorm();
    const double q = As.col(0).dot(As.col(1));
    const double lambda = 0.5 * (p + r) + std::hypot(0.5 * (p - r), q);
    Eigen::Vector2d v1(lambda - r, q), v2(q, lambda - p);
    Eigen::Vector2d v = v1.squaredNorm() >= v2.squaredNorm() ? v1 : v2;
    if (!(v.norm() > 0)) v = p >= r ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
    v.normalize();
    const Eigen::Vector3d w = As * v;
    const Eigen::Vector2d xc(1.0 / 3.0, 1.0 / 3.0);
    x = xc + v * (w.dot(bs - As * xc) / w.squaredNorm());
    s.ridge = true;
  } else {
    s.outcome = Outcome::kRankDeficient;
    return s;
  }
  s.alpha = x(0);
  s.beta = x(1);
  s.relative_residual = d_max > 0 ? (A * x - b).norm() / d_max : 0.0;
  if (!std::isfinite(s.alpha) || !std::isfinite(s.beta) || !std::isfinite(s.relative_residual)) {
    s.outcome = Outcome::kRankDeficient;
    return s;
  }
  if (s.relative_residual > options.max_relative_residual) {
    s.outcome = Outcome::kResidual;
    return s;
  }
  if (options.solve == SpecularSolve::kExact && !s.ridge) {
    // Refine only solutions near the triangle: far ones cannot pass the test below anyway.
    const double g = 1.0 - s.alpha - s.beta;
    if (std::min({s.alpha, s.beta, g}) > -1.0 && std::max({s.alpha, s.beta, g}) < 2.0) {
      Objective obj{n[2], n[0] - n[2], n[1] - n[2], h[2], h[0] - h[2], h[1] - h[2]};
      refine_exact(obj, options.newton_iterations, &s.alpha, &s.beta);
    }
  }
  const double gamma = 1.0 - s.alpha - s.beta;
  const double lo = -options.barycentric_eps, hi = 1.0 + options.barycentric_eps;
  if (s.alpha < lo || s.beta < lo || gamma < lo || s.alpha > hi || s.beta > hi || gamma > hi) {
    s.outcome = Outcome::kOutside;
    return s;
  }
  s.outcome = Outcome::kOk;
  return s;
}

double mean_edge_length(const mesh::TriangleMesh& mesh, int32_t t) {
  const auto& tri = mesh.triangles[t];
  const glm::dvec3 &a = mesh.positions[tri[0]], &b = mesh.positions[tri[1]],
                   &c = mesh.positions[tri[2]];
  return (glm::distance(a, b) + glm::distance(b, c) + glm::distance(c, a)) / 3.0;
}

bool share_vertex(const std::array<int32_t, 3>& s, const std::array<int32_t, 3>& t) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (s[i] == t[j]) return true;
  return false;
}

// Any unit vector perpendicular to n (deterministic).
glm::dvec3 any_perpendicular(const glm::dvec3& n) {
  const glm::dvec3 axis = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(axis - glm::dot(axis, n) * n);
}

// Fills the frame of the point from the render normals and the principal frames. Returns
// false when the interpolated normal vanishes (opposite vertex normals).
bool interpolate_frame(const mesh::TriangleMesh& mesh, const PrincipalFrames& frames,
                       SpecularPoint* p) {
  const auto& tri = mesh.triangles[p->triangle];
  const double w[3] = {p->alpha, p->beta, p->gamma};
  glm::dvec3 pos(0.0), nrm(0.0);
  double kmax = 0, kmin = 0;
  for (int k = 0; k < 3; ++k) {
    pos += w[k] * mesh.positions[tri[k]];
    nrm += w[k] * mesh.normals[tri[k]];
    kmax += w[k] * frames.kappa_max[tri[k]];
    kmin += w[k] * frames.kappa_min[tri[k]];
  }
  const double ln = glm::length(nrm);
  if (!(ln > 1e-12)) return false;
  nrm /= ln;
  // e_max: the vertices' directions as a line field in the point's tangent plane
  // (curvature/line_field.h; measured from vertex 0's, so its sign follows vertex 0's).
  const glm::dvec3 dirs[3] = {frames.e_max[tri[0]], frames.e_max[tri[1]], frames.e_max[tri[2]]};
  glm::dvec3 e = curvature::average_tangent_directions(dirs, w, nrm);
  if (e == glm::dvec3(0.0)) {  // undefined (e.g. arbitrary umbilic frames): the heaviest
    const int k = (w[0] >= w[1] && w[0] >= w[2]) ? 0 : (w[1] >= w[2] ? 1 : 2);
    e = frames.e_max[tri[k]] - glm::dot(frames.e_max[tri[k]], nrm) * nrm;
    const double le = glm::length(e);
    e = le > 1e-8 ? e / le : any_perpendicular(nrm);
  }
  p->position = pos;
  p->normal = nrm;
  p->e_max = e;
  p->e_min = glm::cross(nrm, e);
  p->kappa_max = std::max(kmax, kmin);  // linear interpolation keeps the order; rounding may not
  p->kappa_min = std::min(kmax, kmin);
  return true;
}

// Ridge candidates (in triangle order) form clusters through triangles sharing a vertex,
// transitively and whatever the distance: one ridge, one point. Each cluster is represented
// by its candidate nearest to the cluster's mean position (ties: the lower triangle index),
// which stands for all of them (merged = cluster size).
void merge_ridges(const mesh::TriangleMesh& mesh, const std::vector<SpecularPoint>& ridge,
                  std::vector<SpecularPoint>* kept) {
  const size_t n = ridge.size();
  UnionFind clusters(n);  // the smallest index represents a cluster
  auto find = [&](size_t i) { return clusters.find(i); };
  // Candidates sharing a vertex: bucket by vertex (sorted pairs), then join neighbours.
  std::vector<std::pair<int32_t, size_t>> by_vertex;
  for (size_t i = 0; i < n; ++i)
    for (int32_t v : mesh.triangles[ridge[i].triangle]) by_vertex.emplace_back(v, i);
  std::sort(by_vertex.begin(), by_vertex.end());
  for (size_t k = 1; k < by_vertex.size(); ++k)
    if (by_vertex[k].first == by_vertex[k - 1].first)
      clusters.unite(by_vertex[k].second, by_vertex[k - 1].second);
  std::vector<glm::dvec3> sum(n, glm::dvec3(0.0));
  std::vector<int32_t> count(n, 0);
  for (size_t i = 0; i < n; ++i) {
    sum[find(i)] += ridge[i].position;
    ++count[find(i)];
  }
  std::vector<size_t> best(n, n);
  std::vector<double> best_d(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const size_t r = find(i);
    const double d = glm::distance(ridge[i].position, sum[r] / double(count[r]));
    if (best[r] == n || d < best_d[r]) {
      best[r] = i;
      best_d[r] = d;
    }
  }
  for (size_t r = 0; r < n; ++r)
    if (count[r] > 0) {
      SpecularPoint p = ridge[best[r]];
      p.merged = count[r];
      kept->push_back(p);
    }
}

}  // namespace

namespace {

// finish_specular_points on frames already validated (find_specular_points checked them).
std::vector<SpecularPoint> finish_points(const mesh::TriangleMesh& mesh,
                                         const PrincipalFrames& frames, const ObjectLight& light,
                                         const ObjectEye& eye, const SpecularPointOptions& options,
                                         const std::vector<PointCandidate>& candidates,
                                         SpecularPointStats* stats) {
  SpecularPointStats st;
  std::vector<SpecularPoint> kept, ridge;
  int32_t previous = -1;
  for (const PointCandidate& c : candidates) {
    // A port's search hands them over: in range, one per triangle, in triangle order.
    GLINT_CHECK(c.triangle > previous && c.triangle < mesh.triangle_count());
    previous = c.triangle;
    ++st.candidates;
    SpecularPoint p;
    p.triangle = c.triangle;
    p.alpha = c.alpha;
    p.beta = c.beta;
    p.gamma = 1.0 - c.alpha - c.beta;
    p.relative_residual = c.relative_residual;
    const auto& tri = mesh.triangles[c.triangle];
    for (int k = 0; k < 3; ++k)
      p.position += (k == 0 ? p.alpha : k == 1 ? p.beta : p.gamma) * mesh.positions[tri[k]];
    if (c.ridge) {
      ++st.ridge_candidates;
      ridge.push_back(p);
      continue;
    }
    // Merge with an earlier (lower-index) candidate of a triangle sharing a vertex.
    bool merged = false;
    const double edge_t = mean_edge_length(mesh, c.triangle);
    for (SpecularPoint& q : kept) {
      if (!share_vertex(mesh.triangles[q.triangle], tri)) continue;
      const double tol =
          options.merge_tolerance * 0.5 * (edge_t + mean_edge_length(mesh, q.triangle));
      if (glm::distance(q.position, p.position) <= tol) {
        ++q.merged;
        merged = true;
        break;
      }
    }
    if (merged) {
      ++st.merged_away;
      continue;
    }
    kept.push_back(p);
  }

  if (!ridge.empty()) {
    merge_ridges(mesh, ridge, &kept);
    std::sort(kept.begin(), kept.end(), [](const SpecularPoint& a, const SpecularPoint& b) {
      return a.triangle < b.triangle;
    });
  }

  std::vector<SpecularPoint> points;
  points.reserve(kept.size());
  for (SpecularPoint& p : kept) {
    if (!interpolate_frame(mesh, frames, &p)) {
      ++st.facing_rejected;
      continue;
    }
    const glm::dvec3 v = to_eye(eye, p.position), l = to_light(light, p.position);
    if (!(glm::dot(p.normal, v) > 0) || !(glm::dot(p.normal, l) > 0)) {
      ++st.facing_rejected;
      continue;
    }
    p.halfway = halfway_at(light, eye, p.position);
    p.n_dot_h = glm::dot(p.normal, p.halfway);
    points.push_back(p);
  }
  st.points = static_cast<int64_t>(points.size());
  if (stats) {
    stats->candidates += st.candidates;
    stats->ridge_candidates += st.ridge_candidates;
    stats->merged_away += st.merged_away;
    stats->facing_rejected += st.facing_rejected;
    stats->points += st.points;
  }
  return points;
}

}  // namespace

std::vector<SpecularPoint> finish_specular_points(const mesh::TriangleMesh& mesh,
                                                  const PrincipalFrames& frames,
                                                  const ObjectLight& light, const ObjectEye& eye,
                                                  const SpecularPointOptions& options,
                                                  const std::vector<PointCandidate>& candidates,
                                                  SpecularPointStats* stats) {
  validate_principal_frames(frames, mesh.vertex_count(), mesh.source);
  return finish_points(mesh, frames, light, eye, options, candidates, stats);
}

std::vector<SpecularPoint> find_specular_points(
    const mesh::TriangleMesh& mesh, const PrincipalFrames& frames, const ObjectLight& light,
    const ObjectEye& eye, const SpecularPointOptions& options, ThreadPool& pool,
    SpecularPointStats* stats, FramesCheck frames_check, const SearchClusters* clusters) {
  if (mesh.normals.size() != mesh.positions.size())
    throw InputError(mesh.source, "normals", "the mesh needs one render normal per vertex");
  validate_principal_frames(frames, mesh.vertex_count(), mesh.source, frames_check);

  // H_i once per vertex (a vertex is shared by ~6 triangles), then the solve per triangle.
  const auto t_start = std::chrono::steady_clock::now();
  const int64_t nv = mesh.vertex_count(), nf = mesh.triangle_count();
  const bool avx2_lanes = options.isa == VectorIsa::kAvx2 && best_vector_isa() == VectorIsa::kAvx2;
  const std::unique_ptr<VertexTerms[]> terms =
      std::make_unique_for_overwrite<VertexTerms[]>(static_cast<size_t>(nv));
  const bool cull = options.cull_by_bound && options.solve == SpecularSolve::kLinear;
  bool by_clusters =
      cull && clusters != nullptr && !clusters->clusters.empty() && clusters->fits(mesh);

  // A run of triangles' outcomes into r, in the run's order: corners[i] is triangle
  // id(i)'s. With the cull, the bound four (AVX2) or two triangles at a time; the survivors
  // solved as before (their bound, evaluated again by solve_triangle, gives the same answer).
  struct ChunkResult {
    SpecularPointStats counts;
    std::vector<PointCandidate> solved;  // outcome kOk only
  };
  auto scan = [&](const std::array<int32_t, 3>* corners, auto id, int64_t count, ChunkResult& r) {
    auto solve = [&](int64_t i) {
      const TriangleSolution s = solve_triangle(mesh, corners[i], terms.get(), options);
      switch (s.outcome) {
        case Outcome::kDegenerate:
          ++r.counts.degenerate_halfway;
          break;
        case Outcome::kRankDeficient:
          ++r.counts.rank_deficient;
          break;
        case Outcome::kOutside:
          ++r.counts.outside;
          break;
        case Outcome::kResidual:
          ++r.counts.residual_rejected;
          r.counts.residual_bound += s.culled;
          break;
        case Outcome::kNone:
          break;
        case Outcome::kOk:
          r.solved.push_back({id(i), s.alpha, s.beta, s.relative_residual, s.ridge});
          break;
      }
    };
    int64_t i = 0;
#if defined(__SSE2__)
    if (cull) {
      auto lanes = [&](int k_lanes, int culled) {
        for (int k = 0; k < k_lanes; ++k) {
          if (culled >> k & 1) {
            ++r.counts.residual_rejected;
            ++r.counts.residual_bound;
          } else {
            solve(i + k);
          }
        }
      };
      if (avx2_lanes)
        for (; i + 4 <= count; i += 4)
          lanes(4, avx2::culled_lanes(terms.get(), corners + i, options));
      for (; i + 2 <= count; i += 2)
        lanes(2, sse2::culled_lanes(terms.get(), corners + i, options));
    }
#endif
    for (; i < count; ++i) solve(i);
  };

  // The clusters the bound culls whole (search_clusters.h), when given: the others are kept,
  // and only their triangles are searched, with H at their vertices alone (their vertex list
  // sorted, deduplicated and taken in runs of consecutive vertices; each vertex's terms are
  // its own: the same bits as over every vertex). That pays while the kept clusters hold at
  // most a quarter of the triangles; beyond, the search goes on triangle by triangle as
  // without clusters, having spent only the clusters' tests.
  std::vector<int32_t> kept;
  int64_t kept_triangles = 0, halfway_vertices = nv;
  if (by_clusters) {
    const std::vector<SearchCluster>& all = clusters->clusters;
    std::vector<uint8_t> culled(all.size());
    const ClusterBound bound(light, eye, options);
    parallel_for(pool, int64_t(all.size()), 256, [&](int64_t begin, int64_t end) {
      for (int64_t c = begin; c < end; ++c) culled[size_t(c)] = bound.culled(all[size_t(c)]);
    });
    for (size_t c = 0; c < all.size(); ++c)
      if (!culled[c]) kept.push_back(int32_t(c)), kept_triangles += all[c].triangle_count;
    by_clusters = kept_triangles * 4 <= nf;
  }
  if (by_clusters) {
    const std::vector<SearchCluster>& all = clusters->clusters;
    std::vector<int32_t> needed;
    for (const int32_t c : kept) {
      const int32_t* v = &clusters->vertices[size_t(all[size_t(c)].first_vertex)];
      needed.insert(needed.end(), v, v + all[size_t(c)].vertex_count);
    }
    std::sort(needed.begin(), needed.end());
    needed.erase(std::unique(needed.begin(), needed.end()), needed.end());
    halfway_vertices = int64_t(needed.size());
    parallel_for(pool, int64_t(needed.size()), 256, [&](int64_t begin, int64_t end) {
      for (int64_t i = begin; i < end;) {
        int64_t j = i + 1;  // needed[i, j): consecutive vertices
        while (j < end && needed[size_t(j)] == needed[size_t(j - 1)] + 1) ++j;
        vertex_terms(mesh, light, eye, avx2_lanes, needed[size_t(i)], needed[size_t(j - 1)] + 1,
                     terms.get());
        i = j;
      }
    });
  } else {
    parallel_for(pool, nv, 256, [&](int64_t begin, int64_t end) {
      vertex_terms(mesh, light, eye, avx2_lanes, begin, end, terms.get());
    });
  }
  const auto t_halfway = std::chrono::steady_clock::now();

  std::vector<ChunkResult> chunks;
  constexpr int64_t kChunk = 256;
  if (by_clusters) {
    // The kept clusters' triangles, in chunks of consecutive kept clusters holding kChunk
    // triangles or more, as the plain path's chunks hold (a cluster holds tens), each cluster
    // scanned as a run.
    const std::vector<SearchCluster>& all = clusters->clusters;
    std::vector<size_t> first_kept{0};  // chunk k: kept[first_kept[k], first_kept[k + 1])
    int64_t held = 0;
    for (size_t k = 0; k < kept.size(); ++k) {
      held += all[size_t(kept[k])].triangle_count;
      if (held >= kChunk || k + 1 == kept.size()) first_kept.push_back(k + 1), held = 0;
    }
    chunks.resize(first_kept.size() - 1);
    pool.run(int64_t(chunks.size()), [&](int64_t k) {
      for (size_t i = first_kept[size_t(k)]; i < first_kept[size_t(k) + 1]; ++i) {
        const SearchCluster& c = all[size_t(kept[i])];
        const int32_t* ids = &clusters->triangles[size_t(c.first_triangle)];
        scan(
            &clusters->corners[size_t(c.first_triangle)], [ids](int64_t j) { return ids[j]; },
            c.triangle_count, chunks[size_t(k)]);
      }
    });
  } else {
    // Fixed chunks of triangles; each keeps its counters and its (few) solutions, in triangle
    // order, so that the sequential pass below sees them in triangle order whatever the pool.
    chunks.resize(static_cast<size_t>((nf + kChunk - 1) / kChunk));
    pool.run(int64_t(chunks.size()), [&](int64_t c) {
      const int64_t first = c * kChunk, end = std::min(nf, (c + 1) * kChunk);
      scan(
          &mesh.triangles[size_t(first)], [first](int64_t i) { return int32_t(first + i); },
          end - first, chunks[size_t(c)]);
    });
  }

  SpecularPointStats st;
  st.triangles = nf;
  std::vector<PointCandidate> candidates;
  for (const ChunkResult& r : chunks) {
    st.degenerate_halfway += r.counts.degenerate_halfway;
    st.rank_deficient += r.counts.rank_deficient;
    st.outside += r.counts.outside;
    st.residual_rejected += r.counts.residual_rejected;
    st.residual_bound += r.counts.residual_bound;
    candidates.insert(candidates.end(), r.solved.begin(), r.solved.end());
  }
  const int64_t skipped = by_clusters ? nf - kept_triangles : 0;  // counted as their bound says
  st.residual_rejected += skipped;
  st.residual_bound += skipped;
  st.residual_cluster = skipped;
  st.halfway_vertices = halfway_vertices;
  // The kept clusters' candidates in increasing triangle order, as the plain path's chunks
  // give them (a triangle gives at most one).
  if (by_clusters)
    std::sort(
        candidates.begin(), candidates.end(),
        [](const PointCandidate& a, const PointCandidate& b) { return a.triangle < b.triangle; });
  std::vector<SpecularPoint> points =
      finish_points(mesh, frames, light, eye, options, candidates, &st);
  const auto t_end = std::chrono::steady_clock::now();
  st.halfway_ms = std::chrono::duration<double, std::milli>(t_halfway - t_start).count();
  st.search_ms = std::chrono::duration<double, std::milli>(t_end - t_halfway).count();
  if (stats) *stats = st;
  return points;
}

}  // namespace glint::highlight
