// Maximum specular points (method.md §2): closed forms on analytic surfaces, the rank,
// residual and barycentric tests, the merge of duplicates, linear versus exact.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include "glint/core/error.h"
#include "glint/core/vector_isa.h"
#include "glint/highlight/specular_points.h"
#include "support.h"

using namespace glint;
using namespace glint::highlight;
using namespace glint::highlight::test;

namespace {

// Closed-form error of the single point found, in mean edge lengths: the whole distance
// (which includes the flat triangle's distance below the curved surface, the same for every
// solver) and its part tangent to the surface at the expected point (what the solver
// controls). -1 when the count is not one.
struct Error {
  double total = -1, tangential = -1;
};

Error closed_form_error(const mesh::ProceduralMesh& pm, const ObjectLight& l, const ObjectEye& e,
                        const glm::dvec3& expected, const glm::dvec3& expected_normal,
                        SpecularSolve solve, size_t* count) {
  ThreadPool pool(1);
  SpecularPointOptions o;
  o.solve = solve;
  const auto points = find_specular_points(pm.mesh, frames_from_truth(pm), l, e, o, pool);
  *count = points.size();
  if (points.size() != 1) return {};
  const glm::dvec3 d = points[0].position - expected;
  const double h = mean_edge(pm.mesh);
  return {glm::length(d) / h, glm::length(d - glm::dot(d, expected_normal) * expected_normal) / h};
}

std::string name(SpecularSolve s) { return s == SpecularSolve::kLinear ? "linear" : "exact"; }

// A light and an eye per config: directional (even) or point (odd) light, orthographic
// (config % 4 < 2) or perspective eye, their directions turning with the config.
std::pair<ObjectLight, ObjectEye> light_and_eye(int config) {
  const glm::dvec3 dir =
      glm::normalize(glm::dvec3(std::cos(1.3 * config), 0.6 - 0.2 * config, 1.0));
  ObjectLight l = directional(dir);
  if (config % 2) {
    l.kind = LightKind::kPoint;
    l.position = 4.0 * dir;
  }
  ObjectEye e = orthographic(glm::normalize(glm::dvec3(0.2, -0.1 * config, 1)));
  if (config % 4 >= 2) {
    e.orthographic = false;
    e.position = {0.3, 0.2 * config - 0.5, 4};
  }
  return {l, e};
}

glm::dvec3 ellipsoid_point(glm::dvec3 r, glm::dvec3 h) {
  const glm::dvec3 r2 = r * r;
  return r2 * h / std::sqrt(glm::dot(r2, h * h));
}

}  // namespace

TEST_CASE("sphere, directional light, orthographic eye: one point at R H") {
  const glm::dvec3 L = glm::normalize(glm::dvec3(1, 2, 3)), V(0, 0, 1);
  const glm::dvec3 H = glm::normalize(L + V);
  for (int res : {16, 32, 64}) {
    const double R = 1.5;
    const mesh::ProceduralMesh pm = sphere(R, res, res / 2);
    for (SpecularSolve solve : {SpecularSolve::kLinear, SpecularSolve::kExact}) {
      size_t count = 0;
      const Error err =
          closed_form_error(pm, directional(L), orthographic(V), R * H, H, solve, &count);
      MESSAGE("sphere " << res << "x" << res / 2 << " " << name(solve) << ": error " << err.total
                        << " (tangential " << err.tangential << ") mean edge lengths");
      REQUIRE(count == 1);
      CHECK(err.total < 0.1);
    }
  }
}

TEST_CASE("ellipsoid (1, 0.7, 0.5): one point where the normal equals H") {
  const glm::dvec3 radii(1, 0.7, 0.5);
  const glm::dvec3 L = glm::normalize(glm::dvec3(0.4, 0.8, 0.5)),
                   V = glm::normalize(glm::dvec3(0.3, 0.2, 1));
  const glm::dvec3 H = glm::normalize(L + V);
  const glm::dvec3 expected = ellipsoid_point(radii, H);
  for (int res : {24, 48, 96}) {
    const mesh::ProceduralMesh pm = ellipsoid(radii, res, res / 2);
    for (SpecularSolve solve : {SpecularSolve::kLinear, SpecularSolve::kExact}) {
      size_t count = 0;
      const Error err =
          closed_form_error(pm, directional(L), orthographic(V), expected, H, solve, &count);
      MESSAGE("ellipsoid " << res << "x" << res / 2 << " " << name(solve) << ": error " << err.total
                           << " (tangential " << err.tangential << ") mean edge lengths");
      REQUIRE(count == 1);
      CHECK(err.total < 0.1);
    }
  }
}

TEST_CASE("sphere: exactly one point for many light directions (eps and merge)") {
  const mesh::ProceduralMesh pm = sphere(1.0, 32, 16);
  const PrincipalFrames f = frames_from_truth(pm);
  ThreadPool pool(1);
  int bad = 0;
  double worst = 0;
  // A deterministic spiral of directions over the upper hemisphere seen from +z.
  for (int i = 0; i < 60; ++i) {
    const double z = 0.05 + 0.9 * (i + 0.5) / 60.0, phi = 2.399963229728653 * i;
    const double s = std::sqrt(1 - z * z);
    const glm::dvec3 L(s * std::cos(phi), s * std::sin(phi), z), V(0, 0, 1);
    const auto pts = find_specular_points(pm.mesh, f, directional(L), orthographic(V), {}, pool);
    if (pts.size() != 1) {
      ++bad;
      continue;
    }
    worst =
        std::max(worst, glm::distance(pts[0].position, glm::normalize(L + V)) / mean_edge(pm.mesh));
  }
  MESSAGE("60 directions: worst error " << worst << " mean edge lengths");
  CHECK(bad == 0);
  CHECK(worst < 0.1);
}

TEST_CASE("plane, point light, perspective eye: the mirror point, within the measured bound") {
  // Light and eye above the plane y = 0; the reflected ray reaches the eye at the point where
  // the segment from the light to the eye's mirror image (y -> -y) crosses the plane.
  const glm::dvec3 light_pos(0.3, 1.0, 0.2), eye_pos(-0.4, 2.0, 0.1);
  const glm::dvec3 mirror(eye_pos.x, -eye_pos.y, eye_pos.z);
  const double t = light_pos.y / (light_pos.y - mirror.y);
  const glm::dvec3 expected = light_pos + t * (mirror - light_pos);
  ObjectLight l;
  l.kind = LightKind::kPoint;
  l.position = light_pos;
  ObjectEye e;
  e.position = eye_pos;
  ThreadPool pool(1);
  double previous = 1e9;
  for (int res : {10, 20, 40}) {
    const mesh::ProceduralMesh pm = plane(2.0, res);
    for (SpecularSolve solve : {SpecularSolve::kLinear, SpecularSolve::kExact}) {
      SpecularPointOptions o;
      o.solve = solve;
      const auto pts = find_specular_points(pm.mesh, frames_from_truth(pm), l, e, o, pool);
      REQUIRE(pts.size() == 1);
      const double err = glm::distance(pts[0].position, expected) / mean_edge(pm.mesh);
      MESSAGE("plane " << res << "x" << res << " " << name(solve) << ": error " << err
                       << " mean edge lengths");
      // Measured: at most 0.006 mean edge lengths for both solvers at these resolutions (H
      // varies non-linearly over a triangle and both interpolate it linearly).
      CHECK(err < 0.01);
      CHECK(std::abs(pts[0].position.y) < 1e-12);
      if (solve == SpecularSolve::kLinear) {
        CHECK(err * 2.0 / res <= previous);  // the error in length shrinks with the mesh
        previous = err * 2.0 / res;
      }
    }
  }
}

TEST_CASE("rank-deficient: flat plane under a directional light and an orthographic eye") {
  const mesh::ProceduralMesh pm = plane(2.0, 6);
  ThreadPool pool(1);
  SpecularPointStats st;
  SpecularPointOptions o;
  o.cull_by_bound = false;  // the bound would reject these first (as residual): test the solve
  // D_i constant and non-zero.
  auto pts = find_specular_points(pm.mesh, frames_from_truth(pm), directional({1, 2, 0}),
                                  orthographic({0, 1, 1}), o, pool, &st);
  CHECK(pts.empty());
  CHECK(st.rank_deficient == pm.mesh.triangle_count());
  // With the bound: the same (no) points, every triangle culled without a solve.
  pts = find_specular_points(pm.mesh, frames_from_truth(pm), directional({1, 2, 0}),
                             orthographic({0, 1, 1}), {}, pool, &st);
  CHECK(pts.empty());
  CHECK(st.residual_bound == pm.mesh.triangle_count());
  // D_i = 0 exactly (N = H everywhere): still no crash, no NaN, no point; the bound cannot
  // decide (its direction is undefined) and leaves it to the rank test.
  for (bool cull : {false, true}) {
    o.cull_by_bound = cull;
    pts = find_specular_points(pm.mesh, frames_from_truth(pm), directional({0, 1, 0}),
                               orthographic({0, 1, 0}), o, pool, &st);
    CHECK(pts.empty());
    CHECK(st.rank_deficient == pm.mesh.triangle_count());
  }
}

namespace {

// A flat grid (y = 0) whose render normals are H + k (x - x0): the linear model of eq. 6 is
// then exact and its solution is x0, with zero residual.
mesh::TriangleMesh linear_field_grid(glm::dvec3 x0, const glm::dvec3& H, double k) {
  mesh::TriangleMesh m = plane(2.0, 8).mesh;  // spacing 0.25
  for (size_t i = 0; i < m.positions.size(); ++i) m.normals[i] = H + k * (m.positions[i] - x0);
  return m;
}

}  // namespace

TEST_CASE("solution exactly on a vertex: one point across the triangles sharing it") {
  const glm::dvec3 H(0, 1, 0);
  mesh::TriangleMesh m = linear_field_grid(glm::dvec3(0.25, 0, -0.5), H, 0.5);
  ThreadPool pool(1);
  SpecularPointStats st;
  const auto pts =
      find_specular_points(m, flat_frames(m, H), directional(H), orthographic(H), {}, pool, &st);
  REQUIRE(pts.size() == 1);
  CHECK(glm::distance(pts[0].position, glm::dvec3(0.25, 0, -0.5)) < 1e-12);
  CHECK(st.candidates >= 3);  // every triangle around the vertex finds it
  CHECK(pts[0].merged == st.candidates);
  CHECK(st.merged_away == st.candidates - 1);
}

TEST_CASE("solution exactly on a shared edge: one point") {
  const glm::dvec3 H(0, 1, 0);
  // Midpoint of the grid edge from (0, 0, 0) to (0.25, 0, 0).
  mesh::TriangleMesh m = linear_field_grid(glm::dvec3(0.125, 0, 0), H, 0.5);
  ThreadPool pool(1);
  SpecularPointStats st;
  const auto pts =
      find_specular_points(m, flat_frames(m, H), directional(H), orthographic(H), {}, pool, &st);
  REQUIRE(pts.size() == 1);
  CHECK(glm::distance(pts[0].position, glm::dvec3(0.125, 0, 0)) < 1e-12);
  CHECK(st.candidates == 2);
  CHECK(pts[0].merged == 2);
}

TEST_CASE("residual test rejects a least-squares solution inside the triangle") {
  // One triangle whose normals point away from H: the least-squares foot point lies inside
  // (barycentrics ~1/3) but explains nothing (relative residual ~1).
  mesh::TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}};
  m.normals = {glm::normalize(glm::dvec3(0.1, -1, 0)), glm::normalize(glm::dvec3(-0.05, -1, 0.09)),
               glm::normalize(glm::dvec3(-0.05, -1, -0.09))};
  const glm::dvec3 H(0, 1, 0);
  ThreadPool pool(1);
  SpecularPointStats st;
  auto pts =
      find_specular_points(m, flat_frames(m, H), directional(H), orthographic(H), {}, pool, &st);
  CHECK(pts.empty());
  CHECK(st.residual_rejected == 1);
  CHECK(st.candidates == 0);
  // Without the residual test it would be a candidate (then dropped as facing away).
  SpecularPointOptions o;
  o.max_relative_residual = 1.0;
  pts = find_specular_points(m, flat_frames(m, H), directional(H), orthographic(H), o, pool, &st);
  CHECK(st.candidates == 1);
  CHECK(st.facing_rejected == 1);
}

TEST_CASE("the residual test removes the antipodal minimum on a sphere") {
  const mesh::ProceduralMesh pm = sphere(1.0, 32, 16);
  ThreadPool pool(1);
  SpecularPointStats st;
  const glm::dvec3 L = glm::normalize(glm::dvec3(0.3, 0.4, 1));
  find_specular_points(pm.mesh, frames_from_truth(pm), directional(L), orthographic(L), {}, pool,
                       &st);
  CHECK(st.residual_rejected >= 1);
  CHECK(st.facing_rejected == 0);
  SpecularPointOptions o;
  o.max_relative_residual = 1.0;
  find_specular_points(pm.mesh, frames_from_truth(pm), directional(L), orthographic(L), o, pool,
                       &st);
  CHECK(st.facing_rejected >= 1);  // the minimum at -H came through
}

TEST_CASE("exact maximum versus linear solve on coarse meshes") {
  const glm::dvec3 L = glm::normalize(glm::dvec3(1, 2, 3)), V(0, 0, 1);
  const glm::dvec3 H = glm::normalize(L + V);
  const glm::dvec3 radii(1, 0.7, 0.5);
  for (int which = 0; which < 2; ++which) {
    const mesh::ProceduralMesh pm = which == 0 ? sphere(1.0, 12, 6) : ellipsoid(radii, 12, 6);
    const glm::dvec3 expected = which == 0 ? H : ellipsoid_point(radii, H);
    size_t n_lin = 0, n_exact = 0;
    const Error lin = closed_form_error(pm, directional(L), orthographic(V), expected, H,
                                        SpecularSolve::kLinear, &n_lin);
    const Error exact = closed_form_error(pm, directional(L), orthographic(V), expected, H,
                                          SpecularSolve::kExact, &n_exact);
    MESSAGE(std::string(which == 0 ? "sphere" : "ellipsoid")
            << " 12x6: tangential error linear " << lin.tangential << ", exact " << exact.tangential
            << " (total " << lin.total << ", " << exact.total << ") mean edge lengths");
    REQUIRE(n_lin == 1);
    REQUIRE(n_exact == 1);
    // On the sphere the exact maximiser of the normalised interpolated normal is where the
    // ray along H meets the flat triangle: no tangential error at all.
    // On the ellipsoid the interpolated normals are not the surface's, and neither solver is
    // the better one: measured 0.080 (linear) against 0.081 (exact) at 12x6. Reported in
    // docs/highlights.md; both must stay well inside a tenth of an edge.
    if (which == 0) {
      CHECK(exact.tangential < 1e-9);
      CHECK(exact.tangential <= lin.tangential);
    }
    CHECK(lin.tangential < 0.1);
    CHECK(exact.tangential < 0.1);
  }
}

TEST_CASE("frame at the point: unit, orthogonal, right-handed, finite, curvature of the sphere") {
  const mesh::ProceduralMesh pm = sphere(2.0, 32, 16);
  ThreadPool pool(1);
  const glm::dvec3 L = glm::normalize(glm::dvec3(-1, 1, 2)), V(0, 0, 1);
  const auto pts = find_specular_points(pm.mesh, frames_from_truth(pm), directional(L),
                                        orthographic(V), {}, pool);
  REQUIRE(pts.size() == 1);
  const SpecularPoint& p = pts[0];
  CHECK(finite3(p.e_max));
  CHECK(std::abs(glm::length(p.normal) - 1) < 1e-12);
  CHECK(std::abs(glm::length(p.e_max) - 1) < 1e-12);
  CHECK(std::abs(glm::dot(p.e_max, p.normal)) < 1e-12);
  CHECK(glm::distance(glm::cross(p.e_max, p.e_min), p.normal) < 1e-12);
  CHECK(p.kappa_max == doctest::Approx(0.5).epsilon(1e-9));
  CHECK(p.kappa_min == doctest::Approx(0.5).epsilon(1e-9));
  CHECK(p.n_dot_h > 0.999);
  CHECK(p.alpha + p.beta + p.gamma == doctest::Approx(1.0));
}

TEST_CASE("line-field directions: opposite signs at the vertices do not cancel") {
  mesh::ProceduralMesh pm = ellipsoid({1, 0.7, 0.5}, 48, 24);
  PrincipalFrames f = frames_from_truth(pm);
  for (size_t i = 0; i < f.e_max.size(); i += 2) {  // flip every other vertex's directions
    f.e_max[i] = -f.e_max[i];
    f.e_min[i] = -f.e_min[i];
  }
  ThreadPool pool(1);
  const glm::dvec3 L = glm::normalize(glm::dvec3(0.4, 0.8, 0.5)), V(0, 0, 1);
  const auto a = find_specular_points(pm.mesh, frames_from_truth(pm), directional(L),
                                      orthographic(V), {}, pool);
  const auto b = find_specular_points(pm.mesh, f, directional(L), orthographic(V), {}, pool);
  REQUIRE(a.size() == 1);
  REQUIRE(b.size() == 1);
  CHECK(std::abs(glm::dot(a[0].e_max, b[0].e_max)) > 1 - 1e-12);
}

TEST_CASE("facing: every point faces both the eye and the light, even with grazing light") {
  const mesh::ProceduralMesh pm = sphere(1.0, 32, 16);
  ThreadPool pool(1);
  SpecularPointOptions o;
  o.max_relative_residual = 1.0;  // let the minima through: the facing test must stop them
  int64_t rejected = 0;
  for (double a : {0.02, 0.1, 0.5, 1.0}) {
    // L and V almost opposite (a -> 0): H is nearly tangent to both.
    const ObjectLight l = directional({std::sin(a), 0, -std::cos(a)});
    const ObjectEye e = orthographic({std::sin(a), 0.01, std::cos(a)});
    SpecularPointStats st;
    const auto pts = find_specular_points(pm.mesh, frames_from_truth(pm), l, e, o, pool, &st);
    rejected += st.facing_rejected;
    for (const SpecularPoint& p : pts) {
      CHECK(glm::dot(p.normal, to_eye(e, p.position)) > 0);
      CHECK(glm::dot(p.normal, to_light(l, p.position)) > 0);
    }
  }
  CHECK(rejected >= 4);  // at least the minimum of each configuration
}

TEST_CASE("result does not depend on the thread count") {
  const mesh::ProceduralMesh pm = ellipsoid({1, 0.7, 0.5}, 96, 48);
  const glm::dvec3 L = glm::normalize(glm::dvec3(0.4, 0.8, 0.5));
  ObjectEye e;
  e.position = {0.5, 0.5, 3};
  ThreadPool one(1), two(2);
  for (SpecularSolve solve : {SpecularSolve::kLinear, SpecularSolve::kExact}) {
    SpecularPointOptions o;
    o.solve = solve;
    const auto a = find_specular_points(pm.mesh, frames_from_truth(pm), directional(L), e, o, one);
    const auto b = find_specular_points(pm.mesh, frames_from_truth(pm), directional(L), e, o, two);
    REQUIRE(a.size() == b.size());
    REQUIRE(!a.empty());
    for (size_t i = 0; i < a.size(); ++i) {
      CHECK(a[i].triangle == b[i].triangle);
      CHECK(a[i].position == b[i].position);
      CHECK(a[i].e_max == b[i].e_max);
    }
  }
}

TEST_CASE("the residual bound skips solves without changing a single point") {
  // Surfaces with one, several and ridge-like maxima; directional and point lights;
  // orthographic and perspective eyes; ridges on and off. With the bound the points must be
  // bit-identical to the full solve's, and most triangles must be culled.
  mesh::SurfaceParams torus_params;
  torus_params.kind = mesh::SurfaceKind::kTorus;
  mesh::SurfaceParams knot_params;
  knot_params.kind = mesh::SurfaceKind::kTorusKnot;
  mesh::SurfaceParams cylinder_params;
  cylinder_params.kind = mesh::SurfaceKind::kCylinder;
  const mesh::ProceduralMesh meshes[] = {sphere(1.0, 12, 6),
                                         sphere(1.0, 32, 16),
                                         ellipsoid({1, 0.7, 0.5}, 48, 24),
                                         mesh::make_procedural(torus_params),
                                         mesh::make_procedural(knot_params),
                                         mesh::make_procedural(cylinder_params)};
  ThreadPool pool(2);
  int64_t triangles = 0, culled = 0, points = 0;
  for (const mesh::ProceduralMesh& pm : meshes) {
    for (int config = 0; config < 24; ++config) {
      const auto [l, e] = light_and_eye(config);
      SpecularPointOptions full;
      full.cull_by_bound = false;
      full.ridges = config % 8 >= 4;
      // Tight thresholds put kept points' residuals close to the threshold, where a bound
      // that is not a true lower bound would drop them.
      full.max_relative_residual = config < 8 ? 0.25 : config < 16 ? 0.05 : 0.02;
      SpecularPointOptions culling = full;
      culling.cull_by_bound = true;
      SpecularPointStats st_full, st_cull;
      const auto a =
          find_specular_points(pm.mesh, frames_from_truth(pm), l, e, full, pool, &st_full);
      const auto b =
          find_specular_points(pm.mesh, frames_from_truth(pm), l, e, culling, pool, &st_cull);
      check_same_points(a, b);
      CHECK(st_full.residual_bound == 0);
      CHECK(st_cull.candidates == st_full.candidates);
      CHECK(st_cull.rank_deficient + st_cull.outside + st_cull.residual_rejected ==
            st_full.rank_deficient + st_full.outside + st_full.residual_rejected);
      triangles += st_cull.triangles;
      culled += st_cull.residual_bound;
      points += int64_t(b.size());
    }
  }
  CHECK(points >= 40);                 // the comparison saw points
  CHECK(culled > triangles * 7 / 10);  // and the bound does its job
  MESSAGE("bound culled " << culled << " of " << triangles << " triangles");
}

TEST_CASE("the search's lanes four wide (AVX2) give the two-lane search's bits") {
  // The same searches with SpecularPointOptions::isa kAvx2 and kBaseline: every counter and
  // every point the same, on meshes whose vertex counts leave 0 to 3 vertices after the last
  // four (the SSE2 pair and the scalar tail then finish them), under directional and point
  // lights and orthographic and perspective eyes, with every triangle solved (the bound off:
  // each triangle's solve reads its three vertices' D and |D|^2) and with the bound on (its
  // cull four or two triangles a time: residual_bound counts the culled).
  if (best_vector_isa() != VectorIsa::kAvx2) {
    MESSAGE("skipped: this CPU has no AVX2");
    return;
  }
  // 62, 80, 107, 482 and 1277 vertices.
  const mesh::ProceduralMesh meshes[] = {sphere(1.0, 12, 6), sphere(1.0, 13, 7), sphere(1.0, 15, 8),
                                         sphere(1.0, 32, 16), ellipsoid({1, 0.7, 0.5}, 51, 26)};
  ThreadPool pool(2);
  int64_t points = 0;
  int remainders = 0;  // bit r set: a mesh with #V mod 4 == r
  for (const mesh::ProceduralMesh& pm : meshes) {
    remainders |= 1 << (pm.mesh.vertex_count() % 4);
    for (int config = 0; config < 8; ++config) {
      const auto [l, e] = light_and_eye(config);
      SpecularPointOptions two;
      two.isa = VectorIsa::kBaseline;
      two.cull_by_bound = config < 4 ? false : true;
      two.max_relative_residual = 0.05;
      SpecularPointOptions four = two;
      four.isa = VectorIsa::kAvx2;
      SpecularPointStats st_two, st_four;
      const auto a = find_specular_points(pm.mesh, frames_from_truth(pm), l, e, two, pool, &st_two);
      const auto b =
          find_specular_points(pm.mesh, frames_from_truth(pm), l, e, four, pool, &st_four);
      check_same_outcomes(st_two, st_four);
      check_same_points(a, b);
      points += int64_t(a.size());
    }
  }
  CHECK(remainders == 0xf);  // every tail length was exercised
  CHECK(points >= 20);       // and the comparison saw points
}

TEST_CASE("cylinder (a ridge of maxima): rank-deficient everywhere, no point, no NaN") {
  // Documented limitation (docs/highlights.md): a change here must update the docs.
  mesh::SurfaceParams sp;
  sp.kind = mesh::SurfaceKind::kCylinder;
  sp.resolution_u = 48;
  sp.resolution_v = 24;
  const mesh::ProceduralMesh pm = mesh::make_procedural(sp);
  ThreadPool pool(1);
  SpecularPointStats st;
  SpecularPointOptions o;
  o.cull_by_bound = false;  // away from the ridge the bound would reject first
  const glm::dvec3 L = glm::normalize(glm::dvec3(0.3, 0.5, 1));
  const auto pts = find_specular_points(pm.mesh, frames_from_truth(pm), directional(L),
                                        orthographic(L), o, pool, &st);
  CHECK(pts.empty());
  CHECK(st.rank_deficient == pm.mesh.triangle_count());
}

TEST_CASE("cylinder with ridges on: one point on the ridge, mid-way along it") {
  mesh::SurfaceParams sp;
  sp.kind = mesh::SurfaceKind::kCylinder;
  sp.resolution_u = 48;
  sp.resolution_v = 24;
  const mesh::ProceduralMesh pm = mesh::make_procedural(sp);
  ThreadPool pool(1);
  SpecularPointOptions o;
  o.ridges = true;
  const glm::dvec3 L = glm::normalize(glm::dvec3(0.3, 0.5, 1)),
                   V = glm::normalize(glm::dvec3(0.1, -0.5, 1));
  SpecularPointStats st;
  const auto pts = find_specular_points(pm.mesh, frames_from_truth(pm), directional(L),
                                        orthographic(V), o, pool, &st);
  REQUIRE(pts.size() == 1);
  const SpecularPoint& p = pts[0];
  CHECK(st.ridge_candidates >= sp.resolution_v);  // the whole line along the axis
  CHECK(p.merged == st.ridge_candidates);
  // On the ridge: the normal is H projected across the axis (y).
  const glm::dvec3 H = glm::normalize(L + V);
  const glm::dvec3 across = glm::normalize(glm::dvec3(H.x, 0, H.z));
  const double h = mean_edge(pm.mesh);
  CHECK(glm::distance(glm::dvec3(p.position.x, 0, p.position.z), across) < 0.1 * h);
  CHECK(std::abs(p.position.y) < h);  // the middle of the cylinder (height 2 about y = 0)
  CHECK(p.kappa_min == doctest::Approx(0.0));
  CHECK(std::abs(p.e_min.y) > 0.999);  // e_min along the axis
}

TEST_CASE("bad input throws InputError") {
  mesh::ProceduralMesh pm = sphere(1.0, 8, 4);
  ThreadPool pool(1);
  PrincipalFrames f = frames_from_truth(pm);
  f.kappa_max.pop_back();
  CHECK_THROWS_AS(
      find_specular_points(pm.mesh, f, directional({0, 1, 0}), orthographic({0, 0, 1}), {}, pool),
      InputError);
  f = frames_from_truth(pm);
  f.kappa_min[3] = std::nan("");
  CHECK_THROWS_AS(
      find_specular_points(pm.mesh, f, directional({0, 1, 0}), orthographic({0, 0, 1}), {}, pool),
      InputError);
  pm.mesh.normals.clear();
  CHECK_THROWS_AS(find_specular_points(pm.mesh, frames_from_truth(pm), directional({0, 1, 0}),
                                       orthographic({0, 0, 1}), {}, pool),
                  InputError);
}

TEST_CASE("a non-finite value anywhere in the frames is named by its vertex") {
  // validate_principal_frames scans the arrays two values at a time before it looks for the
  // vertex: every array, every component, the first and the last vertex, with an even and an
  // odd vertex count (the last value of an odd-length array is the scan's tail).
  int cases = 0;
  for (const int u : {8, 7}) {
    const mesh::ProceduralMesh pm = sphere(1.0, u, 4);
    const int32_t nv = pm.mesh.vertex_count();
    const PrincipalFrames good = frames_from_truth(pm);
    CHECK_NOTHROW(validate_principal_frames(good, nv, "m.off"));
    const double bad_values[] = {std::nan(""), std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity()};
    for (const int32_t vertex : {0, nv / 2, nv - 1})
      for (const double bad : bad_values)
        for (int field = 0; field < 12; ++field) {
          PrincipalFrames f = good;
          if (f.anisotropy_weight.empty()) f.anisotropy_weight.assign(size_t(nv), 1.0);
          const size_t v = size_t(vertex);
          if (field < 3)
            f.normal[v][field] = bad;
          else if (field < 6)
            f.e_max[v][field - 3] = bad;
          else if (field < 9)
            f.e_min[v][field - 6] = bad;
          else if (field == 9)
            f.kappa_max[v] = bad;
          else if (field == 10)
            f.kappa_min[v] = bad;
          else
            f.anisotropy_weight[v] = bad;
          try {
            validate_principal_frames(f, nv, "m.off");
            FAIL("no error for field " << field << " of vertex " << vertex);
          } catch (const InputError& e) {
            CHECK(e.file() == "m.off");
            CHECK(e.place() == "principal frames: vertex " + std::to_string(vertex));
            ++cases;
          }
        }
  }
  CHECK(cases == 2 * 3 * 3 * 12);
}

TEST_CASE("option validation names the field") {
  SpecularPointOptions o;
  CHECK_NOTHROW(validate_specular_point_options(o, "s.json", "/highlight"));
  o.barycentric_eps = -0.1;
  try {
    validate_specular_point_options(o, "s.json", "/highlight");
    FAIL("no throw");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "s.json: /highlight/barycentric_eps: must be in [0, 1]");
  }
  o = {};
  o.max_relative_residual = 0;
  CHECK_THROWS_AS(validate_specular_point_options(o, "f", "p"), InputError);
  o = {};
  o.merge_tolerance = std::nan("");
  CHECK_THROWS_AS(validate_specular_point_options(o, "f", "p"), InputError);
  o = {};
  o.newton_iterations = -1;
  CHECK_THROWS_AS(validate_specular_point_options(o, "f", "p"), InputError);
}
