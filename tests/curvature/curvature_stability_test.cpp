// The named stability cases of issue 3: flat, umbilic, nearly umbilic, cylinder, saddle,
// sharp edges, slivers, duplicated vertices, boundaries, extreme scales and offsets.
#include <cmath>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "curvature_test_util.h"
#include "glint/curvature/line_field.h"
#include "glint/curvature/orientation.h"

namespace glint {
namespace {

using test::surface;

curvature::CurvatureField run(const mesh::TriangleMesh& m, const mesh::MeshAdjacency& a,
                              curvature::CurvatureOptions o = {}) {
  ThreadPool pool(1);
  return curvature::compute_curvature(m, a, o, pool);
}

void all_finite(const curvature::CurvatureField& f) {
  for (size_t v = 0; v < f.normal.size(); ++v) {
    for (const glm::dvec3* x : {&f.normal[v], &f.e_max[v], &f.e_min[v]})
      REQUIRE((std::isfinite(x->x) && std::isfinite(x->y) && std::isfinite(x->z)));
    REQUIRE(std::isfinite(f.kappa_max[v]));
    REQUIRE(std::isfinite(f.kappa_min[v]));
    REQUIRE(std::isfinite(f.anisotropy_weight[v]));
    REQUIRE(f.kappa_max[v] >= f.kappa_min[v]);
  }
}

mesh::TriangleMesh transformed(mesh::TriangleMesh m, double scale, glm::dvec3 offset,
                               glm::dmat3 rot = glm::dmat3(1)) {
  for (auto& p : m.positions) p = rot * p * scale + offset;
  for (auto& n : m.normals) n = glm::normalize(rot * n);
  return m;
}

// A unit cube, 12 triangles, outward.
mesh::TriangleMesh cube() {
  mesh::TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.positions.push_back(glm::dvec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  m.source = "cube";
  return m;
}

}  // namespace

TEST_CASE("flat plane: zero curvature, no NaN, the fallback frame") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kPlane;
  const auto s = surface(p);
  curvature::CurvatureOptions o;
  o.fallback_reference = glm::dvec3(1, 0, 0);  // tangent to the plane (normal +y)
  const curvature::CurvatureField f = run(s.p.mesh, s.adj, o);
  all_finite(f);
  for (int v = 0; v < s.p.mesh.vertex_count(); ++v) {
    CHECK(std::abs(f.kappa_max[v]) < 1e-12);
    CHECK(std::abs(f.kappa_min[v]) < 1e-12);
    CHECK(f.anisotropy_weight[v] == 0);
    CHECK(glm::length(f.e_max[v] - glm::dvec3(1, 0, 0)) < 1e-12);
    CHECK(glm::length(f.normal[v] - glm::dvec3(0, 1, 0)) < 1e-12);
  }
  CHECK(f.boundary_vertices > 0);
}

TEST_CASE("sphere: directions from the fallback, stable under small rotations") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kIcosphere;
  p.subdivisions = 3;
  const auto s = surface(p);
  const curvature::CurvatureField a = run(s.p.mesh, s.adj);
  const glm::dmat3 rot =
      glm::dmat3(glm::rotate(glm::dmat4(1), 1e-3, glm::normalize(glm::dvec3(1, 2, 3))));
  const mesh::TriangleMesh turned = transformed(s.p.mesh, 1, glm::dvec3(0), rot);
  const curvature::CurvatureField b = run(turned, s.adj);  // reference stays the camera's up
  for (int v = 0; v < s.p.mesh.vertex_count(); ++v) {
    CHECK(a.anisotropy_weight[v] == 0);
    // e_max is the reference projected on the tangent plane ...
    const glm::dvec3 n = a.normal[v];
    const glm::dvec3 f = glm::dvec3(0, 1, 0) - n.y * n;
    if (glm::length(f) > 0.1) CHECK(glm::length(a.e_max[v] - glm::normalize(f)) < 1e-9);
    // ... so a rotation of 1e-3 rad turns it by about that much, never flips it, away from the
    // two poles of the fallback (normal parallel to the reference, where the camera sees the
    // surface edge-on).
    if (glm::length(f) > 0.1) CHECK(glm::dot(a.e_max[v], b.e_max[v]) > std::cos(0.02));
  }
}

TEST_CASE("nearly umbilic ellipsoid (1, 1 + 1e-6, 1): treated as umbilic") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kEllipsoid;
  p.radii = glm::dvec3(1, 1 + 1e-6, 1);
  const auto s = surface(p);
  const curvature::CurvatureField f = run(s.p.mesh, s.adj);
  all_finite(f);
  // The UV tessellation's own anisotropy stays below the umbilic band at most vertices; where
  // it does not (near the poles) the weight is still small.
  std::vector<double> w(f.anisotropy_weight.begin(), f.anisotropy_weight.end());
  CHECK(test::percentile(w, 0.5) == 0);
  CHECK(test::percentile(w, 0.95) < 0.5);
}

TEST_CASE("cylinder: 1/R across the axis, 0 along it, e_max around") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kCylinder;
  p.radius = 0.5;
  p.height = 4;
  p.resolution_u = 64;
  p.resolution_v = 32;
  const auto s = surface(p);
  const curvature::CurvatureField f = run(s.p.mesh, s.adj);
  all_finite(f);
  const auto inside = test::interior(s.p.mesh, s.adj, 2 * f.radius_used);
  int counted = 0;
  for (int v = 0; v < s.p.mesh.vertex_count(); ++v) {
    if (!inside[v]) continue;
    ++counted;
    CHECK(f.kappa_max[v] == doctest::Approx(2.0).epsilon(0.12));  // paper bias, +11 % measured
    CHECK(std::abs(f.kappa_min[v]) < 0.02);
    CHECK(std::abs(f.e_max[v].y) < 0.02);  // around the y axis
    CHECK(f.anisotropy_weight[v] == 1);
  }
  CHECK(counted > 100);
}

TEST_CASE("saddle: signed dihedral resolves k1 = -k2, the paper's unsigned angle does not") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kSaddle;
  p.saddle_scale = 0.5;
  const auto s = surface(p);
  const auto inside = test::interior(s.p.mesh, s.adj, 0.5);
  const curvature::CurvatureField f = run(s.p.mesh, s.adj);
  curvature::CurvatureOptions u;
  u.unsigned_dihedral = true;
  const curvature::CurvatureField g = run(s.p.mesh, s.adj, u);
  const auto es = test::errors(f, s.p.truth, inside), eu = test::errors(g, s.p.truth, inside);
  MESSAGE("signed: kmin p95 ", es.p95_min, " angle p95 ", es.p95_angle_deg, "; unsigned: kmin p95 ",
          eu.p95_min, " angle p95 ", eu.p95_angle_deg);
  CHECK(es.p95_max < 0.15);  // 0.115 measured
  CHECK(es.p95_min < 0.08);
  CHECK(es.p95_angle_deg < 1.5);
  // Unsigned: kappa_min comes out positive (~ +|k|), an error of about 2|k|.
  CHECK(eu.median_min > 1.0);
  for (int v = 0; v < s.p.mesh.vertex_count(); ++v)
    if (inside[v]) CHECK(g.kappa_min[v] > 0);
}

TEST_CASE("cube: sharp 90 degree edges, finite, the tensor's normal tied -> vertex normal") {
  const mesh::TriangleMesh m = cube();
  const mesh::MeshAdjacency a = mesh::build_adjacency(m);
  const curvature::CurvatureField f = run(m, a);
  all_finite(f);
  CHECK(f.skipped.empty());
  CHECK(f.inconsistent_edges == 0);
  for (int v = 0; v < 8; ++v) {
    // Corners: the tensor is isotropic (three edges of pi/2), the normal the diagonal.
    const glm::dvec3 diag = glm::normalize(m.positions[v] - glm::dvec3(0.5));
    CHECK(glm::dot(f.normal[v], diag) > 0.999);
    CHECK(f.kappa_max[v] > 0);
  }
}

TEST_CASE("slivers and zero-area triangles: skipped, no NaN") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kIcosphere;
  p.subdivisions = 2;
  auto s = surface(p);
  mesh::TriangleMesh m = s.p.mesh;
  // A zero-area triangle (repeated index) and a collinear one, plus a sliver: a vertex nudged
  // almost onto the edge of its triangle's opposite side.
  m.triangles.push_back({0, 0, 1});
  const int32_t c = m.vertex_count();
  m.positions.push_back(0.5 * (m.positions[0] + m.positions[1]));
  m.normals.push_back(m.normals[0]);
  m.triangles.push_back({0, 1, c});
  const mesh::MeshAdjacency a = mesh::build_adjacency(m);
  const curvature::CurvatureField f = run(m, a);
  all_finite(f);
  CHECK(f.degenerate_faces == 2);
  // The new vertex touches only the collinear face: isolated.
  REQUIRE(f.skipped.size() == 1);
  CHECK(f.skipped[0] == c);
  CHECK(f.skip_reasons[0] == curvature::SkipReason::kIsolated);
}

TEST_CASE("duplicated and isolated vertices are reported, never NaN") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kIcosphere;
  p.subdivisions = 2;
  auto s = surface(p);
  mesh::TriangleMesh m = s.p.mesh;
  m.positions.push_back(m.positions[5]);  // an unused duplicate
  m.normals.push_back(m.normals[5]);
  // A lone triangle: each vertex has a ball but no interior edge.
  const int32_t b = m.vertex_count();
  for (int i = 0; i < 3; ++i) {
    m.positions.push_back(glm::dvec3(5 + i, 5 + (i == 2), 5));
    m.normals.push_back(glm::dvec3(0, 0, 1));
  }
  m.triangles.push_back({b, b + 1, b + 2});
  const mesh::MeshAdjacency a = mesh::build_adjacency(m);
  const curvature::CurvatureField f = run(m, a);
  all_finite(f);
  REQUIRE(f.skipped.size() == 4);
  CHECK(f.skipped[0] == b - 1);
  CHECK(f.skip_reasons[0] == curvature::SkipReason::kIsolated);
  for (int i = 1; i < 4; ++i) CHECK(f.skip_reasons[i] == curvature::SkipReason::kSmallBall);
  CHECK(f.kappa_max[b - 1] == 0);
  // The sphere's own vertex 5 is unaffected by its duplicate.
  CHECK(f.kappa_max[5] > 0.5);
}

TEST_CASE("boundary vertices: finite and counted (open cylinder rims)") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kCylinder;
  const auto s = surface(p);
  const curvature::CurvatureField f = run(s.p.mesh, s.adj);
  all_finite(f);
  CHECK(f.boundary_vertices > 0);
  CHECK(f.skipped.empty());
}

TEST_CASE("scaled by 1e-6 and 1e6: curvature scales by exactly 1/s") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kTorus;
  p.resolution_u = 32;
  p.resolution_v = 16;
  const auto s = surface(p);
  for (curvature::Ball ball :
       {curvature::Ball::kPaper, curvature::Ball::kExact, curvature::Ball::kBalanced}) {
    curvature::CurvatureOptions o;
    o.ball = ball;
    const curvature::CurvatureField base = run(s.p.mesh, s.adj, o);
    for (double scale : {1e-6, 1e6}) {
      const curvature::CurvatureField f =
          run(transformed(s.p.mesh, scale, glm::dvec3(0)), s.adj, o);
      CHECK(f.radius_used == doctest::Approx(base.radius_used * scale).epsilon(1e-12));
      double worst = 0, worst_dir = 0;
      for (int v = 0; v < s.p.mesh.vertex_count(); ++v) {
        const double k = std::max(std::abs(base.kappa_max[v]), std::abs(base.kappa_min[v]));
        worst = std::max(worst, std::abs(f.kappa_max[v] * scale - base.kappa_max[v]) / k);
        worst = std::max(worst, std::abs(f.kappa_min[v] * scale - base.kappa_min[v]) / k);
        worst_dir = std::max(worst_dir, glm::length(f.e_max[v] - base.e_max[v]));
      }
      CHECK(worst < 1e-9);
      CHECK(worst_dir < 1e-6);
    }
  }
}

TEST_CASE("translated by 1e7: the same curvature to the precision the positions keep") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kTorus;
  p.resolution_u = 32;
  p.resolution_v = 16;
  const auto s = surface(p);
  const curvature::CurvatureField base = run(s.p.mesh, s.adj);
  const curvature::CurvatureField f =
      run(transformed(s.p.mesh, 1, glm::dvec3(1e7, -1e7, 1e7)), s.adj);
  all_finite(f);
  double worst = 0;
  for (int v = 0; v < s.p.mesh.vertex_count(); ++v) {
    const double k = std::max(std::abs(base.kappa_max[v]), std::abs(base.kappa_min[v]));
    worst = std::max(worst, std::abs(f.kappa_max[v] - base.kappa_max[v]) / k);
  }
  // Positions near 1e7 keep 2e-9 absolute; edges of 0.1 then carry 2e-8 relative error.
  CHECK(worst < 1e-5);
}

TEST_CASE("inconsistently oriented faces: detected, and repaired on a closed mesh") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kIcosphere;
  p.subdivisions = 2;
  auto s = surface(p);
  mesh::TriangleMesh m = s.p.mesh;
  std::swap(m.triangles[7][1], m.triangles[7][2]);
  std::swap(m.triangles[30][1], m.triangles[30][2]);
  const mesh::MeshAdjacency a = mesh::build_adjacency(m);
  CHECK(curvature::count_inconsistent_edges(m, a) == 6);
  CHECK(run(m, a).inconsistent_edges == 6);
  const curvature::OrientationRepair r = curvature::orient_consistently(m, a);
  CHECK(r.changed);
  CHECK(r.flipped_faces == 2);
  CHECK(curvature::count_inconsistent_edges(m, a) == 0);
  // Outward again: every face is the original up to a cyclic rotation of its corners.
  for (int32_t t = 0; t < m.triangle_count(); ++t) {
    const auto &x = m.triangles[t], &y = s.p.mesh.triangles[t];
    const bool same = (x[0] == y[0] && x[1] == y[1]) || (x[0] == y[1] && x[1] == y[2]) ||
                      (x[0] == y[2] && x[1] == y[0]);
    CHECK(same);
  }
  // Open meshes are left alone.
  mesh::SurfaceParams q;
  q.kind = mesh::SurfaceKind::kPlane;
  auto open = surface(q);
  std::swap(open.p.mesh.triangles[3][1], open.p.mesh.triangles[3][2]);
  const mesh::MeshAdjacency oa = mesh::build_adjacency(open.p.mesh);
  const curvature::OrientationRepair ro = curvature::orient_consistently(open.p.mesh, oa);
  CHECK_FALSE(ro.changed);
  CHECK(ro.message.find("open") != std::string::npos);
}

TEST_CASE("line fields: aligned before averaging") {
  const glm::dvec3 d(1, 0, 0);
  CHECK(curvature::align_direction(-d, d) == d);
  const glm::dvec3 dirs[] = {glm::normalize(glm::dvec3(1, 0.1, 0)),
                             glm::normalize(glm::dvec3(-1, 0.1, 0))};
  // Naive averaging would give (0, 1, 0); aligned, the mean stays near the x axis.
  const glm::dvec3 m = curvature::average_directions(dirs);
  CHECK(std::abs(m.x) > 0.99);
  CHECK(std::abs(m.y) < 1e-12);
  const glm::dvec3 i =
      curvature::interpolate_directions(d, -d, glm::dvec3(0, 1, 0), glm::dvec3(0.4, 0.4, 0.2));
  CHECK(glm::dot(i, d) > 0.9);
  // All cancelling: the reference, never NaN.
  const glm::dvec3 zero[] = {glm::dvec3(0), glm::dvec3(0)};
  CHECK(curvature::average_directions(zero, {}, d) == d);
}

TEST_CASE("line fields: tangent-plane average of directions far from the first") {
  // The coarse-knot case: in the plane z = 0, vertex 0's direction at 0 degrees, vertices 1
  // and 2 at 80 and 95 degrees (as lines: 15 degrees apart, both far from vertex 0). 3D
  // alignment with vertex 0 flips vertex 2 (dot < 0) but not vertex 1, so they cancel and
  // the mean swings with the weights; the doubled-angle mean does not.
  const glm::dvec3 n(0, 0, 1);
  auto at = [](double deg) {
    const double r = deg * M_PI / 180.0;
    return glm::dvec3(std::cos(r), std::sin(r), 0.0);
  };
  auto angle_of = [](const glm::dvec3& e) {  // as a line, in [0, 180)
    double a = std::atan2(e.y, e.x) * 180.0 / M_PI;
    while (a < 0) a += 180.0;
    while (a >= 180.0) a -= 180.0;
    return a;
  };
  const glm::dvec3 dirs[] = {at(0.0), at(80.0), at(95.0)};
  // Weights mostly on vertices 1 and 2: the mean must lie between 80 and 95 degrees.
  const double w[] = {0.02, 0.49, 0.49};
  const glm::dvec3 m = curvature::average_tangent_directions(dirs, w, n);
  CHECK(std::abs(glm::length(m) - 1.0) < 1e-12);
  CHECK(std::abs(glm::dot(m, n)) < 1e-12);
  CHECK(angle_of(m) > 80.0);
  CHECK(angle_of(m) < 95.0);
  // Continuous: moving the weights a little moves the mean a little.
  double previous = angle_of(m), worst = 0;
  for (int k = 1; k <= 100; ++k) {
    const double a = 0.02 + 0.004 * k;
    const double wk[] = {a, 0.5 * (1 - a), 0.5 * (1 - a)};
    const double now = angle_of(curvature::average_tangent_directions(dirs, wk, n));
    worst = std::max(worst, std::abs(now - previous));
    previous = now;
  }
  CHECK(worst < 2.0);
  // Signs of the inputs do not matter, except the first's, which sets the result's sense.
  const glm::dvec3 flipped[] = {at(0.0), -at(80.0), -at(95.0)};
  CHECK(glm::distance(curvature::average_tangent_directions(flipped, w, n), m) < 1e-12);
  // Directions out of the plane are projected first; a normal direction has no projection.
  const glm::dvec3 tilted[] = {at(0.0) + glm::dvec3(0, 0, 3), at(80.0) - glm::dvec3(0, 0, 0.5),
                               at(95.0) + glm::dvec3(0, 0, 2)};
  CHECK(glm::distance(curvature::average_tangent_directions(tilted, w, n), m) < 1e-12);
  const glm::dvec3 along_normal[] = {n, -n};
  CHECK(curvature::average_tangent_directions(along_normal, {}, n) == glm::dvec3(0.0));
  // A doubled-angle sum that cancels (two lines 90 degrees apart, equal weights): undefined.
  const glm::dvec3 crossed[] = {at(10.0), at(100.0)};
  CHECK(curvature::average_tangent_directions(crossed, {}, n) == glm::dvec3(0.0));
}

}  // namespace glint

namespace glint {

TEST_CASE("a NaN position: that vertex reported, its faces skipped, no NaN anywhere") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kIcosphere;
  p.subdivisions = 2;
  auto s = test::surface(p);
  mesh::TriangleMesh m = s.p.mesh;
  m.positions[10].x = std::nan("");
  m.normals.clear();  // computed inside, from the finite faces
  ThreadPool pool(2);
  const curvature::CurvatureField f = curvature::compute_curvature(m, s.adj, {}, pool);
  // The fan of vertex 10 (valence 5: one of the icosahedron's corners).
  CHECK(f.degenerate_faces ==
        s.adj.vertex_triangle_offsets[11] - s.adj.vertex_triangle_offsets[10]);
  REQUIRE(f.skipped.size() == 1);
  CHECK(f.skipped[0] == 10);
  CHECK(f.skip_reasons[0] == curvature::SkipReason::kNonFinite);
  CHECK(std::isfinite(f.mean_edge_length));
  for (size_t v = 0; v < f.normal.size(); ++v) {
    REQUIRE(std::isfinite(f.kappa_max[v]));
    REQUIRE(std::isfinite(f.e_max[v].x + f.e_max[v].y + f.e_max[v].z));
    REQUIRE(std::isfinite(f.normal[v].x + f.normal[v].y + f.normal[v].z));
  }
}

}  // namespace glint
