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
TriangleMesh triangle(const std::array<glm::dvec3, 3>& normals) {
  TriangleMesh m = mesh_of({glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)},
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
  const TriangleMesh m = triangle({kZ + e * glm::dvec3(1, -1, 0), kZ + e * glm::dvec3(-1, -1, 0),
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
  const TriangleMesh m =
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
    const TriangleMesh m = triangle({n, n, n});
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
  const ProceduralMesh pm = uv_sphere(1.0, 24, 12);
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
  const ProceduralMesh pm = uv_sphere(1.0, 24, 12);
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
