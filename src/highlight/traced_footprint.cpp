// The traced footprint (issue 28): rays walked across the mesh to the thresholded region's
// edge, and the ellipse of their moments (highlight/traced_footprint.h).
#include "glint/highlight/traced_footprint.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include <glm/geometric.hpp>

#include "glint/core/nelder_mead.h"

namespace glint::highlight {

const char* ray_end_name(RayEnd end) {
  switch (end) {
    case RayEnd::kThreshold:
      return "threshold";
    case RayEnd::kBoundary:
      return "boundary";
    case RayEnd::kSilhouette:
      return "silhouette";
    case RayEnd::kRadiusBound:
      return "radius_bound";
    case RayEnd::kStalled:
      return "stalled";
  }
  return "?";
}

namespace {

// eq. 8's half-size at scale 1: sqrt(1 - s_t^2) min(1/|kappa|, r).
double paper_half(double threshold, double kappa, double radius_bound) {
  const double rho =
      std::abs(kappa) > 0 ? std::min(1.0 / std::abs(kappa), radius_bound) : radius_bound;
  return std::sqrt(std::max(0.0, 1.0 - threshold * threshold)) * rho;
}

// A point of the section: its position and the affine (unnormalised) interpolation of the
// render normals there.
struct SectionPoint {
  glm::dvec3 x{0.0}, n{0.0};
};

struct Walk {
  Walk(const mesh::TriangleMesh& mesh_, const mesh::MeshAdjacency& adjacency_,
       const ObjectLight& light_, const ObjectEye& eye_, double threshold_, double radius_bound_,
       const glm::dvec3& p_)
      : mesh(mesh_),
        adjacency(adjacency_),
        light(light_),
        eye(eye_),
        threshold(threshold_),
        radius_bound(radius_bound_),
        p(p_) {
    // A directional light makes L the same everywhere, an orthographic eye V; both, H.
    l_constant = light_direction_constant(light.kind);
    v_constant = eye.orthographic;
    if (l_constant) l_unit = to_light(light, p);
    if (v_constant) v_unit = to_eye(eye, p);
    if (l_constant && v_constant) h_const = halfway_at(light, eye, p);
  }

  const mesh::TriangleMesh& mesh;
  const mesh::MeshAdjacency& adjacency;
  const ObjectLight& light;
  const ObjectEye& eye;
  double threshold;
  double radius_bound;
  glm::dvec3 p;
  bool l_constant = false, v_constant = false;
  glm::dvec3 l_unit{0.0}, v_unit{0.0}, h_const{0.0};  // where constant

  // The mask's predicate (shading/surface_shaders.cpp, SpecularMaskPixelShader) at q: inside
  // where nh = N^.H^ - s_t >= 0 and nl = N^.L^ > 0, N^ = q.n / |q.n|, L^ and V^ exact at q.x,
  // H^ their normalised sum (undefined, so outside, where |L^ + V^| <= 1e-9, as halfway_at
  // says; so is a zero normal). Both are smooth along a segment. (A division and up to four
  // square roots: the walk's inner loop; the values of to_light, to_eye and halfway_at to
  // rounding.)
  struct Margin {
    double nh = -1, nl = -1;
    bool defined = false;
    glm::dvec3 l{0.0}, h{0.0};  // L^ and H^ at q
    bool inside() const { return defined && nh >= 0 && nl > 0; }
  };
  [[gnu::always_inline]] Margin margin(const SectionPoint& q) const {
    Margin m;
    const double nn = glm::dot(q.n, q.n);
    if (!(nn > 0)) return m;
    if (l_constant) {
      m.l = l_unit;
    } else {
      const glm::dvec3 lx = light.position - q.x;
      const double ll = glm::dot(lx, lx);
      if (!(ll > 0)) return m;
      m.l = lx * (1.0 / std::sqrt(ll));
    }
    if (l_constant && v_constant) {
      m.h = h_const;
      if (m.h == glm::dvec3(0.0)) return m;
    } else {
      glm::dvec3 v = v_unit;
      if (!v_constant) {
        const glm::dvec3 vx = eye.position - q.x;
        const double vv = glm::dot(vx, vx);
        if (!(vv > 0)) return m;
        v = vx * (1.0 / std::sqrt(vv));
      }
      m.h = m.l + v;
      const double hh = glm::dot(m.h, m.h);
      if (!(hh > 1e-18)) return m;
      m.h *= 1.0 / std::sqrt(hh);
    }
    const double inv_n = 1.0 / std::sqrt(nn);
    m.nh = glm::dot(q.n, m.h) * inv_n - threshold;
    m.nl = glm::dot(q.n, m.l) * inv_n;
    m.defined = true;
    return m;
  }

  // Facing away from the eye at x (the silhouette): face normal . V <= 0. A triangle of zero
  // area has no facing and never stops a walk.
  bool faces_away(int32_t t, const glm::dvec3& x) const {
    const std::array<int32_t, 3>& v = mesh.triangles[size_t(t)];
    const glm::dvec3& a = mesh.positions[size_t(v[0])];
    const glm::dvec3 face =
        glm::cross(mesh.positions[size_t(v[1])] - a, mesh.positions[size_t(v[2])] - a);
    if (!(glm::dot(face, face) > 0)) return false;
    return glm::dot(face, eye.orthographic ? eye.direction : eye.position - x) <= 0;
  }

  // Where the section plane (normal `plane`, through p) crosses the edge (i, j) whose ends lie
  // on opposite sides: taken from the lower vertex id, so both triangles of the edge get the
  // same bits.
  SectionPoint crossing(int32_t i, int32_t j, const glm::dvec3& plane) const {
    if (j < i) std::swap(i, j);
    const glm::dvec3 &xi = mesh.positions[size_t(i)], &xj = mesh.positions[size_t(j)];
    const double si = glm::dot(xi - p, plane), sj = glm::dot(xj - p, plane);
    const double t = si / (si - sj);
    const glm::dvec3 &ni = mesh.normals[size_t(i)], &nj = mesh.normals[size_t(j)];
    return {xi + t * (xj - xi), ni + t * (nj - ni)};
  }

  // The section plane's side of vertex v: sigma >= 0 counts as the positive side, so a
  // vertex on the plane belongs to one side and a triangle has 0 or 2 crossed edges.
  bool side(int32_t v, const glm::dvec3& plane) const {
    return glm::dot(mesh.positions[size_t(v)] - p, plane) >= 0;
  }
  bool crossed(int32_t t, int k, const glm::dvec3& plane) const {
    const std::array<int32_t, 3>& v = mesh.triangles[size_t(t)];
    return side(v[size_t(k)], plane) != side(v[size_t((k + 1) % 3)], plane);
  }

  // Barycentrics of p's projection on triangle t's plane; false when t has no area.
  bool barycentrics(int32_t t, glm::dvec3* out) const {
    const std::array<int32_t, 3>& v = mesh.triangles[size_t(t)];
    const glm::dvec3& x0 = mesh.positions[size_t(v[0])];
    const glm::dvec3 e1 = mesh.positions[size_t(v[1])] - x0, e2 = mesh.positions[size_t(v[2])] - x0,
                     q = p - x0;
    const double d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
    const double det = d11 * d22 - d12 * d12;
    if (!(det > 0)) return false;
    const double q1 = glm::dot(q, e1), q2 = glm::dot(q, e2);
    const double beta = (d22 * q1 - d12 * q2) / det, gamma = (d11 * q2 - d12 * q1) / det;
    *out = {1.0 - beta - gamma, beta, gamma};
    return true;
  }

  // The triangle the walks start in. The point may lie up to barycentric_eps outside its seed
  // (specular_points.h), and a section plane through a point outside a triangle may miss it:
  // step across the edge of the most negative barycentric while that brings p nearer the
  // inside (at most 4 steps).
  int32_t locate_start(const SpecularPoint& point, glm::dvec3* bary) const {
    int32_t t = point.triangle;
    *bary = {point.alpha, point.beta, point.gamma};
    for (int step = 0; step < 4; ++step) {
      int k = 0;
      for (int i = 1; i < 3; ++i)
        if ((*bary)[i] < (*bary)[k]) k = i;
      if ((*bary)[k] >= 0) break;
      const int32_t next = adjacency.triangle_neighbors[size_t(t)][size_t((k + 1) % 3)];
      glm::dvec3 b;
      if (next < 0 || !barycentrics(next, &b) || std::min({b[0], b[1], b[2]}) <= (*bary)[k]) break;
      t = next;
      *bary = b;
    }
    return t;
  }

  // Where segment a -> b (inside at a, not at b) leaves the region: the first root in t of
  // the condition that fails at b (nh, or nl, or both: the nearer root); t = 1 where b's
  // margin is undefined. Returns s there.
  double first_outside(const SectionPoint& a, const Margin& ma, const SectionPoint& b,
                       const Margin& mb, const glm::dvec3& d) const {
    // The first trial point: the root with L^ and H^ held at the normalised mean of their
    // values at the ends, where the normal alone varies, affinely: for nl a linear equation,
    // for nh the quadratic (n(t).h)^2 = s_t^2 |n(t)|^2 on its branch n(t).h >= 0. Exact where
    // L^ and H^ are constant (a directional light, an orthographic eye).
    const glm::dvec3 dn = b.n - a.n;
    auto guess = [&](bool for_nh) {
      const glm::dvec3 dir = for_nh ? ma.h + mb.h : ma.l + mb.l;
      const double len = glm::length(dir);
      if (!(len > 0)) return -1.0;
      const glm::dvec3 u = dir / len;
      const double a0 = glm::dot(a.n, u), b0 = glm::dot(dn, u);
      if (!for_nh) return b0 != 0 ? -a0 / b0 : -1.0;
      const double s2 = threshold * threshold;
      const double qa = b0 * b0 - s2 * glm::dot(dn, dn), qb = a0 * b0 - s2 * glm::dot(a.n, dn),
                   qc = a0 * a0 - s2 * glm::dot(a.n, a.n);
      double best = -1;
      auto take = [&](double t) {
        if (t > 0 && t < 1 && a0 + b0 * t >= 0 && (best < 0 || t < best)) best = t;
      };
      if (std::abs(qa) > 1e-300) {
        const double disc = qb * qb - qa * qc;
        if (disc >= 0) {
          const double r = std::sqrt(disc);
          take((-qb - r) / qa);
          take((-qb + r) / qa);
        }
      } else if (qb != 0) {
        take(-qc / (2 * qb));
      }
      return best;
    };
    // The root of one part (nh or nl) on [0, 1], inside at 0 (margin g0 >= 0), outside at 1
    // (g1 <= 0): secant steps from the guess and a point 1e-6 of the segment beside it, each
    // kept inside the bracket the signs so far allow (else its midpoint), until the margin is
    // within 1e-9 of zero or the bracket below 1e-9 (then its end that is not inside), 64
    // steps at most.
    auto root = [&](double Margin::*part, double g0, double g1, double first) {
      double lo = 0, hi = 1;  // inside at lo, not at hi
      auto eval = [&](double t, double* g) {
        const Margin m = margin({a.x + t * (b.x - a.x), a.n + t * (b.n - a.n)});
        *g = m.defined ? m.*part : -1;
        // nh >= 0 is inside, nl > 0 is: a zero of nl is outside, of nh inside.
        return part == &Margin::nh ? *g >= 0 : *g > 0;
      };
      double xa = 0, ga = g0, xb = 1, gb = g1;  // the last two points, for the secant
      double x = first > 0 && first < 1 ? first : g0 / (g0 - g1);
      for (int i = 0; i < 64 && hi - lo > 1e-9; ++i) {
        if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
        double g;
        const bool in = eval(x, &g);
        if (std::abs(g) <= 1e-9) return x;  // at the root (1e-9 of a cosine)
        (in ? lo : hi) = x;
        xa = xb, ga = gb, xb = x, gb = g;
        if (i == 0 && first > 0) {  // a second point beside the guess, towards the root
          x += in ? 1e-6 : -1e-6;
          continue;
        }
        x = gb != ga ? xb - gb * (xb - xa) / (gb - ga) : 0.5 * (lo + hi);
      }
      return hi;
    };
    double t = 1;
    if (mb.defined) {
      if (mb.nh < 0) t = std::min(t, root(&Margin::nh, std::max(ma.nh, 0.0), mb.nh, guess(true)));
      if (mb.nl <= 0) t = std::min(t, root(&Margin::nl, std::max(ma.nl, 0.0), mb.nl, guess(false)));
    }
    return glm::dot(a.x + t * (b.x - a.x) - p, d);
  }

  // One ray from p, which lies in triangle `start` (locate_start), along d (tangent at p);
  // normal N_p.
  // `at_p` is p with its normal interpolated in `start`, `margin_p` its margin.
  RayEnd trace(int32_t start, const SectionPoint& at_p, const Margin& margin_p,
               const glm::dvec3& normal, const glm::dvec3& d, double* extent,
               int64_t* crossed_count) const {
    const glm::dvec3 plane = glm::cross(normal, d);
    int32_t t = start;
    const std::array<int32_t, 3>& sv = mesh.triangles[size_t(t)];
    SectionPoint a = at_p;
    double s_a = 0;
    *extent = 0;
    Margin ma = margin_p;
    if (!ma.inside()) return RayEnd::kThreshold;
    if (faces_away(t, p)) return RayEnd::kSilhouette;
    // The seed: leave through the crossed edge whose crossing lies further along d.
    int exit = -1;
    SectionPoint b;
    double s_b = 0;
    for (int k = 0; k < 3; ++k) {
      if (!crossed(t, k, plane)) continue;
      const SectionPoint q = crossing(sv[size_t(k)], sv[size_t((k + 1) % 3)], plane);
      const double s = glm::dot(q.x - p, d);
      if (exit < 0 || s > s_b) exit = k, b = q, s_b = s;
    }
    if (exit < 0) return RayEnd::kStalled;  // p lies outside `start` and the plane misses it
    const int64_t limit = mesh.triangle_count();
    // The reach: the largest s of the section's inside points so far. Where the section turns
    // back (s decreasing: a fold, faces turned far from N_p) the walk goes on along it, and
    // the extent is the reach where it leaves the region: continuous as the fold forms.
    double reach = 0;
    for (int64_t steps = 0;; ++steps) {
      if (s_b > s_a || steps > 0) {  // (p may lie just outside the seed, past its exit)
        const Margin mb = margin(b);
        if (!mb.inside()) {
          *extent = std::max(reach, first_outside(a, ma, b, mb, d));
          if (*extent <= radius_bound) return RayEnd::kThreshold;
          *extent = radius_bound;
          return RayEnd::kRadiusBound;
        }
        if (s_b > radius_bound) return *extent = radius_bound, RayEnd::kRadiusBound;
        ma = mb;
        reach = std::max(reach, s_b);
      }
      // Across the exit edge into the next triangle.
      const std::array<int32_t, 3>& tv = mesh.triangles[size_t(t)];
      const int32_t u = tv[size_t(exit)], w = tv[size_t((exit + 1) % 3)];
      const int32_t next = adjacency.triangle_neighbors[size_t(t)][size_t(exit)];
      if (next < 0) return *extent = reach, RayEnd::kBoundary;
      if (steps >= limit) return *extent = reach, RayEnd::kStalled;
      ++*crossed_count;
      t = next;
      a = b;
      s_a = s_b;
      if (faces_away(t, a.x)) return *extent = reach, RayEnd::kSilhouette;
      // The other crossed edge of the next triangle is the exit: the one joining its third
      // vertex z to whichever entry vertex lies on the other side of the plane from z.
      const std::array<int32_t, 3>& nv = mesh.triangles[size_t(t)];
      int kz = -1;
      for (int k = 0; k < 3; ++k)
        if (nv[size_t(k)] != u && nv[size_t(k)] != w) kz = k;
      if (kz < 0) return *extent = reach, RayEnd::kStalled;  // degenerate
      const int32_t z = nv[size_t(kz)];
      const int32_t other = side(z, plane) != side(u, plane) ? u : w;
      exit = nv[size_t((kz + 1) % 3)] == other ? kz : (kz + 2) % 3;  // edge (z, other)
      b = crossing(nv[size_t(exit)], nv[size_t((exit + 1) % 3)], plane);
      s_b = glm::dot(b.x - p, d);
    }
  }
};

// Step 4, the polish: the semi-axes (A, B) of the ellipse centred at (uc, vc), in the scaled
// coordinates (u / a0, v / b0) where the rays are evenly spaced, of the largest IoU with the
// rays' star-shaped region, the intersection and the union of the two star-shaped regions
// around p taken by the same trapezoid rule as the moments: sum min(r_k, rho_k)^2 over
// sum max(r_k, rho_k)^2, rho_k the ellipse's radius from p along ray k. Nelder-Mead in
// (ln A, ln B) (so both stay positive; core/nelder_mead.h) from the moments' ellipse, steps
// 0.1, at most kPolishSteps steps, stopping once the simplex's values agree to 1e-7; the
// moments' semi-axes stay where nothing beats them or p is not inside them. Why: the moments'
// ellipse is the region's where the region is an ellipse; where it is not (a spike along a
// ridge, a flat side on a facet), its second moments weigh the far rays as r^4 and overshoot,
// and the IoU itself is what the footprint is judged by. The centre stays the centroid (the
// study's centre goal; a polished centre moved it up to 0.12 mean edges off on the torus).
constexpr int kPolishSteps = 40;

// The objective's per-ray terms, which the centre fixes: computed once per polish, not once
// per evaluation (the products are the ones the evaluation would form, so the bits are the
// same: c^2, n^2, c uc and n vc, each multiplied by 1/A^2 or 1/B^2 there).
struct PolishRays {
  int rays = 0;
  double uc = 0, vc = 0;
  alignas(32) std::array<double, kMaxFootprintRays> cc{}, nn{}, cu{}, nv{}, r{};
};

// -IoU at (ln A, ln B); 1 (worse than any IoU) where p is not inside the ellipse. Each ray's
// rho (the positive root of qa rho^2 - 2 qb rho + c0 = 0; c0 < 0: one root of each sign) and
// its min and max with r_k squared, two rays to an SSE2 register, or four to an AVX one where
// the CPU has AVX2 (the same IEEE operations as the scalar lines, lane by lane, no FMA); the
// sums then in ray order, so the value is the scalar loop's to the bit on either path. (The
// division and the square root, one each a ray, are the evaluation's cost: 75 evaluations a
// projector on table_head2, so the wider lanes; lo2 and hi2 are written before they are read,
// ray by ray, so they are not zeroed.)
#if defined(__SSE2__)
GLINT_AVX2_BEGIN
int iou_terms_avx2(const PolishRays& p, double ia, double ib, double c0, double* lo2, double* hi2) {
  int k = 0;
  const __m256d via = _mm256_set1_pd(ia), vib = _mm256_set1_pd(ib), vc0 = _mm256_set1_pd(c0);
  for (; k + 4 <= p.rays; k += 4) {
    const size_t i = size_t(k);
    const __m256d qa = _mm256_add_pd(_mm256_mul_pd(_mm256_load_pd(&p.cc[i]), via),
                                     _mm256_mul_pd(_mm256_load_pd(&p.nn[i]), vib));
    const __m256d qb = _mm256_add_pd(_mm256_mul_pd(_mm256_load_pd(&p.cu[i]), via),
                                     _mm256_mul_pd(_mm256_load_pd(&p.nv[i]), vib));
    const __m256d disc = _mm256_sub_pd(_mm256_mul_pd(qb, qb), _mm256_mul_pd(qa, vc0));
    const __m256d rho = _mm256_div_pd(_mm256_add_pd(qb, _mm256_sqrt_pd(disc)), qa);
    const __m256d r = _mm256_load_pd(&p.r[i]);
    const __m256d lo = _mm256_min_pd(rho, r), hi = _mm256_max_pd(rho, r);
    _mm256_store_pd(&lo2[i], _mm256_mul_pd(lo, lo));
    _mm256_store_pd(&hi2[i], _mm256_mul_pd(hi, hi));
  }
  return k;
}
GLINT_AVX2_END
#endif

double negative_iou(const PolishRays& p, bool avx2_lanes, double la, double lb) {
  const double ia = std::exp(-2 * la), ib = std::exp(-2 * lb);  // 1 / A^2, 1 / B^2
  const double c0 = p.uc * p.uc * ia + p.vc * p.vc * ib - 1;
  if (!(c0 < 0)) return 1.0;
  alignas(32) std::array<double, kMaxFootprintRays> lo2, hi2;
  int k = 0;
#if defined(__SSE2__)
  if (avx2_lanes) k = iou_terms_avx2(p, ia, ib, c0, lo2.data(), hi2.data());
  const __m128d via = _mm_set1_pd(ia), vib = _mm_set1_pd(ib), vc0 = _mm_set1_pd(c0);
  for (; k + 2 <= p.rays; k += 2) {
    const __m128d qa = _mm_add_pd(_mm_mul_pd(_mm_load_pd(&p.cc[size_t(k)]), via),
                                  _mm_mul_pd(_mm_load_pd(&p.nn[size_t(k)]), vib));
    const __m128d qb = _mm_add_pd(_mm_mul_pd(_mm_load_pd(&p.cu[size_t(k)]), via),
                                  _mm_mul_pd(_mm_load_pd(&p.nv[size_t(k)]), vib));
    const __m128d disc = _mm_sub_pd(_mm_mul_pd(qb, qb), _mm_mul_pd(qa, vc0));
    const __m128d rho = _mm_div_pd(_mm_add_pd(qb, _mm_sqrt_pd(disc)), qa);
    const __m128d r = _mm_load_pd(&p.r[size_t(k)]);
    const __m128d lo = _mm_min_pd(rho, r), hi = _mm_max_pd(rho, r);  // std::min(r, rho), max
    _mm_store_pd(&lo2[size_t(k)], _mm_mul_pd(lo, lo));
    _mm_store_pd(&hi2[size_t(k)], _mm_mul_pd(hi, hi));
  }
#endif
  for (; k < p.rays; ++k) {
    const size_t i = size_t(k);
    const double qa = p.cc[i] * ia + p.nn[i] * ib, qb = p.cu[i] * ia + p.nv[i] * ib;
    const double rho = (qb + std::sqrt(qb * qb - qa * c0)) / qa;
    const double lo = std::min(p.r[i], rho), hi = std::max(p.r[i], rho);
    lo2[i] = lo * lo;
    hi2[i] = hi * hi;
  }
  double inter = 0, uni = 0;
  for (size_t i = 0; i < size_t(p.rays); ++i) {
    inter += lo2[i];
    uni += hi2[i];
  }
  return uni > 0 ? -inter / uni : 1.0;
}

void polish_semi_axes(int rays, const std::array<double, kMaxFootprintRays>& cs,
                      const std::array<double, kMaxFootprintRays>& sn,
                      const std::array<double, kMaxFootprintRays>& scaled, double uc, double vc,
                      bool avx2_lanes, double* A, double* B) {
  PolishRays p;
  p.rays = rays;
  p.uc = uc;
  p.vc = vc;
  for (size_t k = 0; k < size_t(rays); ++k) {
    p.cc[k] = cs[k] * cs[k];
    p.nn[k] = sn[k] * sn[k];
    p.cu[k] = cs[k] * uc;
    p.nv[k] = sn[k] * vc;
    p.r[k] = scaled[k];
  }
  const NelderMeadResult best = nelder_mead_2d(
      [&](double la, double lb) { return negative_iou(p, avx2_lanes, la, lb); }, std::log(*A),
      std::log(*B), {.step = 0.1, .max_steps = kPolishSteps, .tolerance = 1e-7});
  if (best.improved()) {
    *A = std::exp(best.x);
    *B = std::exp(best.y);
  }
}

}  // namespace

TracedFootprint trace_footprint(const mesh::TriangleMesh& mesh,
                                const mesh::MeshAdjacency& adjacency, const SpecularPoint& point,
                                const ObjectLight& light, const ObjectEye& eye,
                                const ProjectorParams& params, VectorIsa isa) {
  TracedFootprint out;
  FootprintTrace& tr = out.trace;
  const int rays = params.footprint_rays;
  tr.rays = rays;
  const glm::dvec3 normal = point.normal;
  const glm::dvec3 e_max = glm::normalize(point.e_max - glm::dot(point.e_max, normal) * normal);
  const glm::dvec3 e_min = glm::cross(normal, e_max);
  const double a0 = paper_half(params.threshold, point.kappa_max, params.radius_bound);
  const double b0 = paper_half(params.threshold, point.kappa_min, params.radius_bound);
  const Walk walk{mesh,          adjacency, light, eye, params.threshold, params.radius_bound,
                  point.position};
  glm::dvec3 bary;
  const int32_t start = walk.locate_start(point, &bary);
  const std::array<int32_t, 3>& sv = mesh.triangles[size_t(start)];
  const SectionPoint at_p{point.position, bary[0] * mesh.normals[size_t(sv[0])] +
                                              bary[1] * mesh.normals[size_t(sv[1])] +
                                              bary[2] * mesh.normals[size_t(sv[2])]};
  const Walk::Margin margin_p = walk.margin(at_p);
  // Rays evenly spaced in the parametric angle theta of eq. 8's ellipse (scale 1, semi-axes
  // a0, b0): in the coordinates (u / a0, v / b0) that make it a circle they are evenly spaced
  // in angle, and so is the trapezoid rule of the moments below. (Evenly spaced in the true
  // angle, a long highlight's tips fall between rays: 16 such rays gave the paper's knot, where
  // a0 / b0 is about 1/4, an IoU of 0.81 against 0.83 at s_t = 0.9.)
  std::array<double, kMaxFootprintRays> cs{}, sn{};  // cos, sin theta_k
  std::array<double, kMaxFootprintRays> scaled{};    // extent / eq. 8's radius along the ray
  for (int k = 0; k < rays; ++k) {
    const double theta = 2.0 * std::numbers::pi * k / rays;
    cs[size_t(k)] = std::cos(theta);
    sn[size_t(k)] = std::sin(theta);
    const double du = a0 * cs[size_t(k)], dv = b0 * sn[size_t(k)];
    const double len = std::hypot(du, dv);  // eq. 8's radius along the ray
    const glm::dvec3 d = (du / len) * e_max + (dv / len) * e_min;
    double s = 0;
    tr.end[size_t(k)] = walk.trace(start, at_p, margin_p, normal, d, &s, &tr.triangles_crossed);
    tr.extent[size_t(k)] = s;
    scaled[size_t(k)] = s / len;
  }
  // Moments of the star-shaped region whose boundary is at scaled radius scaled_k at angle
  // theta_k, in the scaled coordinates, by the trapezoid rule (the common factor 2 pi / K
  // cancels): area A = sum r^2 / 2, first moments sum r^3 / 3 (cos, sin), second moments
  // sum r^4 / 4 (cos^2, sin^2). For an ellipse the variance along an axis is a^2 / 4.
  double area = 0, mu = 0, mv = 0, muu = 0, mvv = 0;
  for (int k = 0; k < rays; ++k) {
    const double r = scaled[size_t(k)], c = cs[size_t(k)], n = sn[size_t(k)];
    const double r2 = r * r, r3 = r2 * r, r4 = r2 * r2;
    area += 0.5 * r2;
    mu += r3 / 3 * c;
    mv += r3 / 3 * n;
    muu += r4 / 4 * c * c;
    mvv += r4 / 4 * n * n;
  }
  Footprint& f = out.footprint;
  if (area > 0) {
    const double uc = mu / area, vc = mv / area;
    const double var_u = muu / area - uc * uc, var_v = mvv / area - vc * vc;
    f.offset_max = a0 * uc;
    f.offset_min = b0 * vc;
    double A = 2 * std::sqrt(std::max(0.0, var_u)), B = 2 * std::sqrt(std::max(0.0, var_v));
    if (A > 0 && B > 0) {
      const bool avx2_lanes = isa == VectorIsa::kAvx2 && best_vector_isa() == VectorIsa::kAvx2;
      polish_semi_axes(rays, cs, sn, scaled, uc, vc, avx2_lanes, &A, &B);
    }
    f.half_max = a0 * A;
    f.half_min = b0 * B;
    // A region that is a sliver at p (most rays ended where they started: p on the region's
    // edge, a seed facing away) makes no box: aspect ratio at most 1000.
    tr.fitted = std::isfinite(f.offset_max + f.offset_min + f.half_max + f.half_min) &&
                std::min(f.half_max, f.half_min) >= 1e-3 * std::max(f.half_max, f.half_min);
  }
  // No region (every ray ended at p, or the moments make no ellipse): the empty footprint,
  // which draws nothing. Not eq. 8's box: the region is empty, and a fitted box shrinks
  // towards nothing as N.H at p falls to s_t, so nothing is the limit where eq. 8's whole box
  // was a jump (fig. 8's knot: docs/highlights.md, coherence).
  if (!tr.fitted) {
    f = Footprint{.offset_max = 0, .offset_min = 0, .half_max = 0, .half_min = 0};
    return out;
  }
  f.offset_max /= params.scale_max;
  f.half_max /= params.scale_max;
  f.offset_min /= params.scale_min;
  f.half_min /= params.scale_min;
  return out;
}

}  // namespace glint::highlight
