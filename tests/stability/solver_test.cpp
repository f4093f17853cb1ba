// Solver cases of the stability suite (docs/stability.md, "Solver"): eq. 6 nearly singular
// (N ~ H at all three vertices, the D_i nearly collinear, all three equal), and maxima
// exactly on a vertex and on an edge shared by two triangles (one point after merging).
#include <doctest/doctest.h>

#include <cmath>

#include "support.h"

using namespace glint;
using namespace glint::stability;

namespace {

// One triangle in the plane z = 0 with the given vertex normals; light and eye along +z, so
// H = (0, 0, 1) everywhere and D_i = N_i - H.
mesh::TriangleMesh triangle(const std::array<glm::dvec3, 3>& normals) {
  mesh::TriangleMesh m = mesh_of({glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)},
                                 {{0, 1, 2}}, "solver triangle");
  for (int k = 0; k < 3; ++k) m.normals[k] = glm::normalize(normals[k]);
  return m;
}

highlight::PrincipalFrames flat_frames(int n) {
  highlight::PrincipalFrames f;
  for (int i = 0; i < n; ++i) {
    f.normal.emplace_back(0, 0, 1);
    f.e_max.emplace_back(1, 0, 0);
    f.e_min.emplace_back(0, 1, 0);
    f.kappa_max.push_back(0);
    f.kappa_min.push_back(0);
  }
  return f;
}

const glm::dvec3 kZ(0, 0, 1);

}  // namespace

TEST_CASE("solver: eq. 6 nearly singular, N ~ H at all three vertices: the point, no NaN") {
  // N_i = H + 1e-9 (a_i, b_i, 0) with sum a_i = sum b_i = 0: the exact solution is the centroid.
  const double e = 1e-9;
  const mesh::TriangleMesh m =
      triangle({kZ + e * glm::dvec3(1, -1, 0), kZ + e * glm::dvec3(-1, -1, 0),
                kZ + e * glm::dvec3(0, 2, 0)});
  highlight::SpecularPointStats stats;
  const auto points = points_of(m, flat_frames(3), directional(kZ), orthographic(kZ), {}, &stats);
  REQUIRE(points.size() == 1);
  REQUIRE(point_finite(points[0]));
  const double error =
      std::max({std::abs(points[0].alpha - 1.0 / 3), std::abs(points[0].beta - 1.0 / 3),
                std::abs(points[0].gamma - 1.0 / 3)});
  STABILITY_FIGURE("N ~ H (1e-9): barycentric error %.3g, residual %.3g, 1 - N.H %.3g", error,
                   points[0].relative_residual, 1 - points[0].n_dot_h);
  CHECK(error < 1e-6);
  CHECK(points[0].relative_residual < 1e-6);
  CHECK(points[0].n_dot_h > 1 - 1e-15);
}

TEST_CASE("solver: the three D_i nearly collinear: rank-deficient, no spurious point") {
  // D_i = s_i u + 1e-13 w_i: a line of near-solutions crosses the triangle (a ridge).
  const glm::dvec3 u(1, 0, 0), w(0, 1, 0);
  const mesh::TriangleMesh m =
      triangle({kZ - 0.01 * u + 1e-13 * w, kZ + 0.02 * u - 1e-13 * w, kZ - 0.01 * u + 2e-13 * w});
  highlight::SpecularPointStats stats;
  const auto points = points_of(m, flat_frames(3), directional(kZ), orthographic(kZ), {}, &stats);
  CHECK(points.empty());
  CHECK(stats.rank_deficient == 1);
  // With ridges on, the one point of the line nearest the centroid, at N.H ~ 1.
  highlight::SpecularPointOptions ridges;
  ridges.ridges = true;
  const auto ridge = points_of(m, flat_frames(3), directional(kZ), orthographic(kZ), ridges);
  REQUIRE(ridge.size() == 1);
  REQUIRE(point_finite(ridge[0]));
  STABILITY_FIGURE("collinear D_i: rank-deficient; ridge point residual %.3g, 1 - N.H %.3g",
                   ridge[0].relative_residual, 1 - ridge[0].n_dot_h);
  CHECK(ridge[0].n_dot_h > 1 - 1e-9);
}

TEST_CASE("solver: all three D_i equal: rank-deficient, no point, no NaN") {
  for (const glm::dvec3 n : {kZ, glm::normalize(glm::dvec3(0.1, 0.2, 1))}) {
    const mesh::TriangleMesh m = triangle({n, n, n});
    highlight::SpecularPointStats stats;
    const auto points = points_of(m, flat_frames(3), directional(kZ), orthographic(kZ), {}, &stats);
    CHECK(points.empty());
    CHECK(stats.candidates == 0);
    // N = H: D_i = 0, rank-deficient. N != H: the residual bound rejects it first (the
    // residual is |D| / |D| = 1 everywhere); with the bound off, it is rank-deficient too.
    CHECK(stats.rank_deficient + stats.residual_rejected == 1);
    highlight::SpecularPointOptions no_bound;
    no_bound.cull_by_bound = false;
    highlight::SpecularPointStats exact;
    CHECK(
        points_of(m, flat_frames(3), directional(kZ), orthographic(kZ), no_bound, &exact).empty());
    CHECK(exact.rank_deficient == 1);
  }
}

TEST_CASE("solver: maximum exactly on a vertex: one point, on the vertex") {
  const mesh::ProceduralMesh pm = uv_sphere(1.0, 24, 12);
  const Chain c = analyse(pm.mesh);
  const int32_t v = 24 * 4 + 7;  // a vertex of the fifth ring, shared by six triangles
  const glm::dvec3 n = pm.mesh.normals[v];
  highlight::SpecularPointStats stats;
  const auto points = points_of(c.mesh, c.frames, directional(n), orthographic(n), {}, &stats);
  REQUIRE(points.size() == 1);
  REQUIRE(point_finite(points[0]));
  const double error = glm::distance(points[0].position, pm.mesh.positions[v]);
  STABILITY_FIGURE("on a vertex: %d candidates merged into one, %.3g from the vertex",
                   points[0].merged, error);
  CHECK(points[0].merged >= 2);
  CHECK(error < 1e-12);
}

TEST_CASE("solver: maximum exactly on an edge shared by two triangles: one point") {
  const mesh::ProceduralMesh pm = uv_sphere(1.0, 24, 12);
  const Chain c = analyse(pm.mesh);
  // A ring edge: H along the sum of its two vertex normals, which by symmetry puts both
  // triangles' least-squares solutions on the edge, at its midpoint.
  const int32_t a = 24 * 4 + 7, b = 24 * 4 + 8;
  const glm::dvec3 h = glm::normalize(pm.mesh.normals[a] + pm.mesh.normals[b]);
  const glm::dvec3 mid = 0.5 * (pm.mesh.positions[a] + pm.mesh.positions[b]);
  // The paper's linear solve: both triangles find the point (the third vertex pulls it 1e-3
  // off the edge), merged into one.
  const auto points = points_of(c.mesh, c.frames, directional(h), orthographic(h));
  REQUIRE(points.size() == 1);
  REQUIRE(point_finite(points[0]));
  // The exact maximum of N^.H^ is the edge's midpoint (N^ = H there): one point, on it.
  highlight::SpecularPointOptions exact;
  exact.solve = highlight::SpecularSolve::kExact;
  const auto refined = points_of(c.mesh, c.frames, directional(h), orthographic(h), exact);
  REQUIRE(refined.size() == 1);
  REQUIRE(point_finite(refined[0]));
  const double error = glm::distance(points[0].position, mid);
  const double exact_error = glm::distance(refined[0].position, mid);
  STABILITY_FIGURE(
      "on an edge: %d candidates merged into one, %.3g from the midpoint (exact "
      "solve: %d merged, %.3g)",
      points[0].merged, error, refined[0].merged, exact_error);
  CHECK(points[0].merged == 2);
  CHECK(error < 2e-3);
  CHECK(exact_error < 1e-9);
}

namespace {

// The exact solve's objective (specular_points.cpp, Objective): N^.H^ of the interpolated
// render normals and the interpolated vertex halfway vectors, at barycentrics (a, b).
double objective(const std::array<glm::dvec3, 3>& n, const std::array<glm::dvec3, 3>& h, double a,
                 double b) {
  const glm::dvec3 N = a * n[0] + b * n[1] + (1 - a - b) * n[2];
  const glm::dvec3 H = a * h[0] + b * h[1] + (1 - a - b) * h[2];
  return glm::dot(glm::normalize(N), glm::normalize(H));
}

}  // namespace

TEST_CASE("solver: the exact solve started at a saddle point of N^.H^ reports no point there") {
  // A triangle symmetric about the plane x = 0 (vertex 1 mirrors vertex 0, vertex 2 on the
  // plane), so the least-squares solution of eq. 6 lies on the mirror line a = b and N^.H^
  // has no slope across it. The halfway vector of vertex 2 (angle b2 in the plane) is
  // solved for by bisection so that the slope along the line vanishes there too, to the last
  // bit: the Newton start is a critical point with N^ != H^, a minimum along the line and a
  // maximum across it.
  auto in_plane = [](double x, double angle) {
    const double c = std::sqrt(1 - x * x);
    return glm::dvec3(x, c * std::sin(angle), c * std::cos(angle));
  };
  const glm::dvec3 n0 = in_plane(0.2, -1.0), h0 = in_plane(0.4, -1.0);
  const std::array<glm::dvec3, 3> n = {n0, glm::dvec3(-n0.x, n0.y, n0.z), in_plane(0, 1.0)};

  // d/dt of N^.H^ along the mirror line (a = b = t) at eq. 6's least-squares t, analytic.
  auto slope_at_solution = [&](double b2) {
    const glm::dvec3 h2 = in_plane(0, b2), h0m(-h0.x, h0.y, h0.z), n0m(-n0.x, n0.y, n0.z);
    const glm::dvec3 d2 = n[2] - h2, u = (n0 - h0) + (n0m - h0m) - 2.0 * d2;
    const double t = -glm::dot(d2, u) / glm::dot(u, u);  // min |d2 + t u|
    const glm::dvec3 N = t * (n0 + n0m) + (1 - 2 * t) * n[2], dN = n0 + n0m - 2.0 * n[2];
    const glm::dvec3 H = t * (h0 + h0m) + (1 - 2 * t) * h2, dH = h0 + h0m - 2.0 * h2;
    const double ln = glm::length(N), lh = glm::length(H), f = glm::dot(N, H) / (ln * lh);
    return (glm::dot(dN, H) + glm::dot(N, dH)) / (ln * lh) -
           f * (glm::dot(N, dN) / (ln * ln) + glm::dot(H, dH) / (lh * lh));
  };
  double lo = 0.7, hi = 0.9;  // the slope changes sign in between (near 0.7942)
  REQUIRE((slope_at_solution(lo) > 0) != (slope_at_solution(hi) > 0));
  for (int i = 0; i < 200 && lo < hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    ((slope_at_solution(mid) > 0) == (slope_at_solution(lo) > 0) ? lo : hi) = mid;
  }
  // 129 starts: b2 and its neighbours up to 64 ulps away, each a saddle to rounding (the
  // slope left is ~1e-15, sometimes exactly 0, where Newton has no gradient to follow).
  int starts = 0, spurious = 0, to_maximum = 0, none = 0;
  double worst_slope = 0;
  for (int k = -64; k <= 64; ++k) {
    double b2 = lo;
    for (int j = 0; j < std::abs(k); ++j) b2 = std::nextafter(b2, k > 0 ? 1.0 : 0.0);
    const std::array<glm::dvec3, 3> h = {h0, glm::dvec3(-h0.x, h0.y, h0.z), in_plane(0, b2)};
    // Any unit H_i with H_i.V > 0 comes from an orthographic eye V and a point light at P:
    // the vertex at P - 10 d_i with d_i = 2 (H_i.V) H_i - V (V mirrored about H_i) sees the
    // light along d_i, so normalize(d_i + V) = H_i. V near the halfway vector at the start,
    // so that the point faces both the eye and the light.
    const glm::dvec3 V = glm::normalize(0.3848 * (h[0] + h[1]) + (1 - 2 * 0.3848) * h[2]);
    const glm::dvec3 P(0, 0, 10);
    std::vector<glm::dvec3> positions;
    for (int i = 0; i < 3; ++i) {
      REQUIRE(glm::dot(h[i], V) > 0);
      positions.push_back(P - 10.0 * (2 * glm::dot(h[i], V) * h[i] - V));
    }
    mesh::TriangleMesh m = mesh_of(positions, {{0, 1, 2}}, "saddle start");
    m.normals = {n[0], n[1], n[2]};
    highlight::ObjectLight light;
    light.kind = highlight::LightKind::kPoint;
    light.position = P;
    for (int i = 0; i < 3; ++i)
      REQUIRE(glm::distance(highlight::halfway_at(light, orthographic(V), positions[i]), h[i]) <
              1e-12);
    // The linear solution: the start, at the saddle.
    const auto linear = points_of(m, flat_frames(3), light, orthographic(V));
    REQUIRE(linear.size() == 1);
    const double a = linear[0].alpha, b = linear[0].beta, e = 1e-4;
    const double f0 = objective(n, h, a, b);
    const double along = objective(n, h, a + e, b + e) + objective(n, h, a - e, b - e) - 2 * f0;
    const double across = objective(n, h, a + e, b - e) + objective(n, h, a - e, b + e) - 2 * f0;
    REQUIRE(std::abs(a - b) < 1e-12);
    REQUIRE(along > 0);   // a minimum along the mirror line ...
    REQUIRE(across < 0);  // ... and a maximum across it: a saddle
    worst_slope = std::max(worst_slope, std::abs(slope_at_solution(b2)));
    ++starts;
    // The exact solve must not stop there: either no point, or one uphill of the saddle.
    highlight::SpecularPointOptions exact;
    exact.solve = highlight::SpecularSolve::kExact;
    const auto refined = points_of(m, flat_frames(3), light, orthographic(V), exact);
    REQUIRE(refined.size() <= 1);
    if (refined.empty()) ++none;
    for (const auto& p : refined) {
      REQUIRE(point_finite(p));
      if (objective(n, h, p.alpha, p.beta) - f0 > 1e-9)
        ++to_maximum;
      else
        ++spurious;
    }
  }
  STABILITY_FIGURE(
      "saddle starts: %d (N^.H^ = 1 - 2.5e-4 there, slope up to %.2g): %d left "
      "for the maximum in the triangle, %d for one outside it, %d stayed",
      starts, worst_slope, to_maximum, none, spurious);
  CHECK(worst_slope < 1e-13);
  CHECK(spurious == 0);
}
