// The restriction walk (method.md §7) and its triangle/box test, checked against a
// reference computed differently (fixed-point relaxation over all triangles).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "glint/highlight/restriction.h"
#include "glint/mesh/adjacency.h"
#include "support.h"

using namespace glint;
using namespace glint::highlight;
using namespace glint::highlight::test;

namespace {

glm::dvec3 face_normal(const mesh::TriangleMesh& m, int32_t t) {
  const auto& f = m.triangles[t];
  return glm::normalize(
      glm::cross(m.positions[f[1]] - m.positions[f[0]], m.positions[f[2]] - m.positions[f[0]]));
}

// Accepted = facing and overlapping the box; kept = the accepted triangles connected to the
// seed through accepted triangles. Computed by relaxation until nothing changes.
std::vector<int32_t> reference_kept(const mesh::TriangleMesh& m, const mesh::MeshAdjacency& adj,
                                    const Projector& pr, int32_t seed, double facing) {
  const int32_t nf = m.triangle_count();
  std::vector<char> accepted(nf, 0), reached(nf, 0);
  const glm::dvec3 half(pr.half_right, pr.half_up, pr.half_depth);
  for (int32_t t = 0; t < nf; ++t) {
    glm::dvec3 v[3];
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 x = m.positions[m.triangles[t][k]] - pr.centre;
      v[k] = {glm::dot(x, pr.right), glm::dot(x, pr.up), glm::dot(x, pr.axis)};
    }
    accepted[t] = glm::dot(face_normal(m, t), pr.axis) > facing &&
                  triangle_overlaps_box(v[0], v[1], v[2], glm::dvec3(0.0), half);
  }
  if (!accepted[seed]) return {};
  reached[seed] = 1;
  for (bool changed = true; changed;) {
    changed = false;
    for (int32_t t = 0; t < nf; ++t) {
      if (!accepted[t] || reached[t]) continue;
      for (int32_t u : adj.triangle_neighbors[t])
        if (u >= 0 && reached[u]) {
          reached[t] = 1;
          changed = true;
          break;
        }
    }
  }
  std::vector<int32_t> out;
  for (int32_t t = 0; t < nf; ++t)
    if (reached[t]) out.push_back(t);
  return out;
}

int32_t nearest_triangle(const mesh::TriangleMesh& m, glm::dvec3 p) {
  int32_t best = -1;
  double best_d = 1e300;
  for (int32_t t = 0; t < m.triangle_count(); ++t) {
    const auto& f = m.triangles[t];
    const glm::dvec3 c = (m.positions[f[0]] + m.positions[f[1]] + m.positions[f[2]]) / 3.0;
    if (glm::distance(c, p) < best_d) {
      best_d = glm::distance(c, p);
      best = t;
    }
  }
  return best;
}

Projector projector_at(glm::dvec3 p, glm::dvec3 n, double half) {
  Projector pr;
  pr.point = pr.centre = p;
  pr.axis = glm::normalize(n);
  const glm::dvec3 a = std::abs(pr.axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  pr.right = glm::normalize(a - glm::dot(a, pr.axis) * pr.axis);
  pr.up = glm::cross(pr.axis, pr.right);
  pr.half_right = pr.half_up = pr.half_depth = half;
  return pr;
}

}  // namespace

TEST_CASE("triangle/box overlap: separating axes, not just vertices or bounding boxes") {
  const glm::dvec3 c(0.0), h(1.0);
  // Fully inside, disjoint, touching a face (closed box).
  CHECK(triangle_overlaps_box({0, 0, 0}, {0.5, 0, 0}, {0, 0.5, 0}, c, h));
  CHECK_FALSE(triangle_overlaps_box({2, 0, 0}, {3, 0, 0}, {2, 1, 0}, c, h));
  CHECK(triangle_overlaps_box({1, 0, 0}, {2, 0, 0}, {1, 1, 0}, c, h));
  // A large triangle through the box with every vertex outside.
  CHECK(triangle_overlaps_box({-10, -10, 0}, {10, -10, 0}, {0, 10, 0}, c, h));
  // Bounding box overlaps the corner region, the triangle passes outside the corner: only
  // an edge x triangle-normal or triangle-plane axis separates it.
  CHECK_FALSE(triangle_overlaps_box({1.5, 0.8, 0}, {0.8, 1.5, 0}, {1.5, 1.5, 0}, c, h));
  CHECK_FALSE(triangle_overlaps_box({3.1, 0, 0}, {0, 3.1, 0}, {0, 0, 3.1}, c, h));  // x+y+z=3.1
  CHECK(
      triangle_overlaps_box({2.9, 0, 0}, {0, 2.9, 0}, {0, 0, 2.9}, c, h));  // corner (1,1,1) beyond
  // Degenerate (a segment) through the box.
  CHECK(triangle_overlaps_box({-2, 0, 0}, {2, 0, 0}, {0, 0, 0}, c, h));
}

TEST_CASE("sphere: the kept set is the connected cap the reference finds") {
  const mesh::ProceduralMesh pm = sphere(1.0, 64, 32);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  RestrictionWorkspace ws;
  std::vector<int32_t> kept;
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, 0.5, 0.8));
  const Projector pr = projector_at(n, n, 0.3);
  const int32_t seed = nearest_triangle(pm.mesh, n);
  const int64_t visited = restrict_projector(pm.mesh, adj, pr, seed, {}, ws, &kept);
  CHECK(kept == reference_kept(pm.mesh, adj, pr, seed, 0.0));
  REQUIRE(kept.size() > 10);
  CHECK(std::is_sorted(kept.begin(), kept.end()));
  CHECK(visited >= static_cast<int64_t>(kept.size()));
  CHECK(visited < pm.mesh.triangle_count() / 10);  // the walk stays local
  for (int32_t t : kept) {
    const auto& f = pm.mesh.triangles[t];
    for (int k = 0; k < 3; ++k) CHECK(glm::dot(pm.mesh.positions[f[k]], n) > 0.85);  // a cap
  }
  // Deterministic and reusable: the same call again, then another projector, then again.
  std::vector<int32_t> again;
  restrict_projector(pm.mesh, adj, pr, seed, {}, ws, &again);
  CHECK(again == kept);
  restrict_projector(pm.mesh, adj, projector_at(-n, -n, 0.5), nearest_triangle(pm.mesh, -n), {}, ws,
                     &again);
  CHECK(again != kept);
  restrict_projector(pm.mesh, adj, pr, seed, {}, ws, &again);
  CHECK(again == kept);
  // The bounding-box test keeps a superset.
  RestrictionOptions bbox;
  bbox.box_test = BoxTest::kBoundingBox;
  restrict_projector(pm.mesh, adj, pr, seed, bbox, ws, &again);
  CHECK(std::includes(again.begin(), again.end(), kept.begin(), kept.end()));
}

TEST_CASE("thin two-sided plate: the back sheet is not kept") {
  // A flat ellipsoid, 0.04 thick: the projector's box holds both sheets and the rim.
  const mesh::ProceduralMesh pm = ellipsoid({0.2, 0.02, 0.2}, 48, 24);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  RestrictionWorkspace ws;
  std::vector<int32_t> kept;
  const Projector pr = projector_at({0, 0.02, 0}, {0, 1, 0}, 0.5);
  const int32_t seed = nearest_triangle(pm.mesh, {0.01, 0.02, 0.01});
  restrict_projector(pm.mesh, adj, pr, seed, {}, ws, &kept);
  CHECK(kept == reference_kept(pm.mesh, adj, pr, seed, 0.0));
  REQUIRE(!kept.empty());
  int64_t back = 0;
  for (int32_t t : kept) {
    CHECK(face_normal(pm.mesh, t).y > 0);
    const auto& f = pm.mesh.triangles[t];
    if (pm.mesh.positions[f[0]].y + pm.mesh.positions[f[1]].y + pm.mesh.positions[f[2]].y < -0.03)
      ++back;
  }
  CHECK(back == 0);
  // Without the facing test the walk goes round the rim onto the back sheet: the facing
  // test is what stops it.
  RestrictionOptions all;
  all.facing_threshold = -1.0;
  std::vector<int32_t> everything;
  restrict_projector(pm.mesh, adj, pr, seed, all, ws, &everything);
  CHECK(everything.size() > kept.size() + 100);
}

TEST_CASE("torus, box holding the whole mesh: exactly the front-facing connected triangles") {
  mesh::SurfaceParams sp;
  sp.kind = mesh::SurfaceKind::kTorus;
  sp.major_radius = 1.0;
  sp.minor_radius = 0.35;
  sp.resolution_u = 48;
  sp.resolution_v = 24;
  const mesh::ProceduralMesh pm = mesh::make_procedural(sp);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  RestrictionWorkspace ws;
  std::vector<int32_t> kept;
  const Projector pr = projector_at({1.0, 0.35, 0}, {0, 1, 0}, 5.0);
  restrict_projector(pm.mesh, adj, pr, nearest_triangle(pm.mesh, {1.0, 0.35, 0}), {}, ws, &kept);
  // The upper half of a torus is one annulus: every face with n.y > 0 is connected to it.
  std::vector<int32_t> facing;
  for (int32_t t = 0; t < pm.mesh.triangle_count(); ++t)
    if (face_normal(pm.mesh, t).y > 0) facing.push_back(t);
  CHECK(kept == facing);
  CHECK(kept.size() < static_cast<size_t>(pm.mesh.triangle_count()));
}

TEST_CASE("translated projector: the walk reaches a box that misses the seed") {
  const mesh::ProceduralMesh pm = sphere(1.0, 64, 32);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  RestrictionWorkspace ws;
  Projector pr = projector_at({0, 0, 1}, {0, 0, 1}, 0.1);
  pr.centre = pr.point + 0.4 * pr.right;  // far outside the untranslated box
  const int32_t seed = nearest_triangle(pm.mesh, {0, 0, 1});
  std::vector<int32_t> kept;
  restrict_projector(pm.mesh, adj, pr, seed, {}, ws, &kept);
  REQUIRE(!kept.empty());
  CHECK(!std::binary_search(kept.begin(), kept.end(), seed));
  const glm::dvec3 half(pr.half_right, pr.half_up, pr.half_depth);
  for (int32_t t : kept) {
    glm::dvec3 v[3];
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 x = pm.mesh.positions[pm.mesh.triangles[t][k]] - pr.centre;
      v[k] = {glm::dot(x, pr.right), glm::dot(x, pr.up), glm::dot(x, pr.axis)};
    }
    CHECK(triangle_overlaps_box(v[0], v[1], v[2], glm::dvec3(0.0), half));
  }
  // The whole part of the cap inside the translated box is kept (it is connected).
  Projector moved = pr;
  moved.point = moved.centre;
  std::vector<int32_t> direct;
  restrict_projector(pm.mesh, adj, moved, nearest_triangle(pm.mesh, glm::normalize(moved.centre)),
                     {}, ws, &direct);
  CHECK(kept == direct);
}

TEST_CASE("a seed that fails the tests keeps nothing, out-of-range seed too") {
  const mesh::ProceduralMesh pm = sphere(1.0, 16, 8);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  RestrictionWorkspace ws;
  std::vector<int32_t> kept{1, 2, 3};
  const Projector pr = projector_at({0, 0, 1}, {0, 0, 1}, 0.3);
  restrict_projector(pm.mesh, adj, pr, nearest_triangle(pm.mesh, {0, 0, -1}), {}, ws, &kept);
  CHECK(kept.empty());
  kept = {1};
  CHECK(restrict_projector(pm.mesh, adj, pr, pm.mesh.triangle_count(), {}, ws, &kept) == 0);
  CHECK(kept.empty());
}

TEST_CASE("corrugated sheet: the walk does not cross rejected triangles") {
  // y = 0.15 sin(4 pi x): with facing_threshold 0.9 the accepted triangles are strips along
  // the crests and troughs, parted by steep flanks. The box covers the whole sheet; only the
  // crest holding the seed may be kept.
  mesh::ProceduralMesh pm = plane(2.0, 64);
  for (auto& p : pm.mesh.positions) p.y = 0.15 * std::sin(4 * 3.14159265358979323846 * p.x);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  RestrictionWorkspace ws;
  RestrictionOptions o;
  o.facing_threshold = 0.9;
  const Projector pr = projector_at({0.125, 0.15, 0}, {0, 1, 0}, 3.0);
  const int32_t seed = nearest_triangle(pm.mesh, {0.125, 0.15, 0});
  std::vector<int32_t> kept;
  restrict_projector(pm.mesh, adj, pr, seed, o, ws, &kept);
  CHECK(kept == reference_kept(pm.mesh, adj, pr, seed, 0.9));
  REQUIRE(!kept.empty());
  for (int32_t t : kept) {
    const auto& f = pm.mesh.triangles[t];
    const double x =
        (pm.mesh.positions[f[0]].x + pm.mesh.positions[f[1]].x + pm.mesh.positions[f[2]].x) / 3;
    CHECK(std::abs(x - 0.125) < 0.13);  // the seed's crest, not the next one at 0.625
  }
}
