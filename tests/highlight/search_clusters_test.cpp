// The specular-point search's clusters (highlight/search_clusters.h): what they hold, and that
// the search that skips them keeps every point and counter of the search that does not.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "glint/highlight/search_clusters.h"
#include "glint/highlight/specular_points.h"
#include "support.h"

using namespace glint;
using namespace glint::highlight;
using namespace glint::highlight::test;

namespace {

mesh::ProceduralMesh torus() {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kTorus;
  p.resolution_u = 96;
  p.resolution_v = 48;
  return mesh::make_procedural(p);
}

// The 64 x 32 unit sphere moved 600 units from the origin: coordinates far larger than a
// cluster, so that the balls' rounding is the coordinates' size.
const glm::dvec3 kFarOffset(300.0, -200.0, 500.0);
mesh::ProceduralMesh far_sphere() {
  mesh::ProceduralMesh pm = sphere(1.0, 64, 32);
  for (glm::dvec3& p : pm.mesh.positions) p += kFarOffset;
  return pm;
}

// A light and an eye per config: directional (even) or point (odd) light, orthographic
// (config % 4 < 2) or perspective eye, both turning with the config; the point light and the
// eye at `distance` from the origin (near: the clusters' position balls matter).
std::pair<ObjectLight, ObjectEye> light_and_eye(int config, double distance) {
  const double a = 0.7 * config, b = 0.45 * config;
  const glm::dvec3 dir = glm::normalize(glm::dvec3(std::cos(a), std::sin(b), 0.5 + std::sin(a)));
  ObjectLight l = directional(dir);
  if (config % 2) l.kind = LightKind::kPoint, l.position = distance * dir;
  const glm::dvec3 to_eye =
      glm::normalize(glm::dvec3(std::sin(1.1 * config), 0.3, std::cos(0.9 * config)));
  ObjectEye e = orthographic(to_eye);
  if (config % 4 >= 2) e.orthographic = false, e.position = distance * to_eye;
  return {l, e};
}

}  // namespace

TEST_CASE("search clusters hold every triangle once, inside balls that hold their vertices") {
  for (const mesh::ProceduralMesh& pm :
       {sphere(1.0, 64, 32), ellipsoid({1, 0.7, 0.5}, 96, 48), torus(), far_sphere()}) {
    const mesh::TriangleMesh& m = pm.mesh;
    const SearchClusters sc = build_search_clusters(m);
    REQUIRE(!sc.clusters.empty());
    CHECK(sc.fits(m));
    CHECK(sc.clusters.size() * 20 <= size_t(m.triangle_count()));  // tens of triangles each
    std::vector<int> seen(size_t(m.triangle_count()), 0);
    int32_t next_triangle = 0, next_vertex = 0;
    for (const SearchCluster& c : sc.clusters) {
      CHECK(c.first_triangle == next_triangle);
      CHECK(c.first_vertex == next_vertex);
      next_triangle += c.triangle_count, next_vertex += c.vertex_count;
      std::set<int32_t> corners, listed;
      for (int32_t i = c.first_triangle; i < c.first_triangle + c.triangle_count; ++i) {
        const int32_t t = sc.triangles[size_t(i)];
        if (i > c.first_triangle) CHECK(sc.triangles[size_t(i - 1)] < t);  // ascending
        ++seen[size_t(t)];
        CHECK(sc.corners[size_t(i)] == m.triangles[size_t(t)]);
        corners.insert(m.triangles[size_t(t)].begin(), m.triangles[size_t(t)].end());
      }
      for (int32_t k = c.first_vertex; k < c.first_vertex + c.vertex_count; ++k) {
        const int32_t v = sc.vertices[size_t(k)];
        CHECK(listed.insert(v).second);  // once each
        CHECK(glm::distance(m.normals[size_t(v)], c.normal_centre) <= c.normal_radius);
        CHECK(glm::distance(m.positions[size_t(v)], c.centre) <= c.radius);
      }
      CHECK(listed == corners);
    }
    CHECK(next_triangle == m.triangle_count());
    CHECK(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
  }
}

TEST_CASE("the search that skips clusters keeps every point and every counter") {
  // Smooth surfaces, a sphere of radius 50 (the bound's margins are relative, not absolute)
  // and one 600 units from the origin (the balls' rounding is the coordinates' size),
  // directional and point lights, orthographic and perspective eyes near and far, residual
  // thresholds down to 0.02 (kept points' residuals near the threshold, where a bound that is
  // not a true one would drop them), and 1 and 3 threads: the points are bit-identical and the
  // counters equal, residual_cluster (the skipped, counted in residual_bound) aside.
  const mesh::ProceduralMesh meshes[] = {
      sphere(1.0, 64, 32),  sphere(1.0, 160, 80), ellipsoid({1, 0.7, 0.5}, 96, 48), torus(),
      sphere(50.0, 64, 32), far_sphere()};
  const double scale[] = {1, 1, 1, 1, 50, 1};
  const glm::dvec3 offset[] = {{}, {}, {}, {}, {}, kFarOffset};
  ThreadPool one(1), three(3);
  int64_t triangles = 0, skipped = 0, points = 0, every_vertex = 0, fewer_vertices = 0;
  for (size_t s = 0; s < std::size(meshes); ++s) {
    const mesh::ProceduralMesh& pm = meshes[s];
    const SearchClusters sc = build_search_clusters(pm.mesh);
    REQUIRE(!sc.clusters.empty());
    const PrincipalFrames frames = frames_from_truth(pm);
    for (int config = 0; config < 32; ++config) {
      auto [l, e] = light_and_eye(config, scale[s] * (config < 16 ? 4.0 : 1.6));
      l.position += offset[s], e.position += offset[s];
      SpecularPointOptions o;
      o.max_relative_residual = config % 3 == 0 ? 0.25 : config % 3 == 1 ? 0.05 : 0.02;
      o.ridges = config % 8 >= 4;
      ThreadPool& pool = config % 2 ? three : one;
      SpecularPointStats st_all, st_skip;
      const auto a = find_specular_points(pm.mesh, frames, l, e, o, pool, &st_all);
      const auto b =
          find_specular_points(pm.mesh, frames, l, e, o, pool, &st_skip, FramesCheck::kFull, &sc);
      check_same_points(a, b);
      CHECK(st_all.residual_cluster == 0);
      CHECK(st_all.halfway_vertices == pm.mesh.vertex_count());
      CHECK(st_skip.halfway_vertices <= pm.mesh.vertex_count());
      check_same_outcomes(st_skip, st_all);
      triangles += st_skip.triangles;
      skipped += st_skip.residual_cluster;
      every_vertex += st_skip.halfway_vertices == pm.mesh.vertex_count();
      fewer_vertices += st_skip.halfway_vertices < pm.mesh.vertex_count();
      points += int64_t(b.size());
    }
  }
  MESSAGE("skipped " << skipped << " of " << triangles << " triangles; H at every vertex in "
                     << every_vertex << " searches, at fewer in " << fewer_vertices);
  CHECK(points >= 100);            // the comparison saw points
  CHECK(skipped > triangles / 2);  // and the clusters do their job
  CHECK(every_vertex > 0);         // some kept more than a quarter: H at every vertex
  CHECK(fewer_vertices > 0);       // the others at the kept clusters' vertices only
}

TEST_CASE("no search clusters where they would not pay, and none used for another mesh") {
  // Normals that are noise (a scan's, at its worst): a cell's triangles spread over every
  // cube-map cell, too few a cluster.
  mesh::ProceduralMesh noisy = sphere(1.0, 64, 32);
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  for (glm::dvec3& n : noisy.mesh.normals) n = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
  CHECK(build_search_clusters(noisy.mesh).clusters.empty());
  // Beyond 2^18 triangles: none (their making would cost the first image more than it saves).
  CHECK(build_search_clusters(sphere(1.0, 400, 400).mesh).clusters.empty());
  CHECK(!build_search_clusters(sphere(1.0, 360, 360).mesh).clusters.empty());
  // Clusters made for another mesh (other counts) are not used: the counters say so.
  const mesh::ProceduralMesh a = sphere(1.0, 64, 32), b = sphere(1.0, 80, 40);
  const SearchClusters for_b = build_search_clusters(b.mesh);
  REQUIRE(!for_b.clusters.empty());
  CHECK(!for_b.fits(a.mesh));
  ThreadPool pool(1);
  SpecularPointStats st;
  find_specular_points(a.mesh, frames_from_truth(a), directional({0, 0, 1}),
                       orthographic({0, 0, 1}), SpecularPointOptions{}, pool, &st,
                       FramesCheck::kFull, &for_b);
  CHECK(st.residual_cluster == 0);
  CHECK(st.residual_bound > 0);
}
