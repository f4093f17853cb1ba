// The paper ball's compact walk (per-edge weighted tensors, one atan2 per edge, signs flipped
// for inconsistently oriented faces) against the general per-half-edge walk: bit for bit, on
// meshes that reach every branch (boundaries, degenerate and inconsistently oriented faces,
// isolated vertices, a NaN position, unsigned angles, thread counts).
#include <cmath>
#include <cstring>
#include <limits>

#include <doctest/doctest.h>

#include "../../src/curvature/curvature_walk.h"
#include "curvature_test_util.h"
#include "glint/curvature/orientation.h"

namespace glint {
namespace {

using test::params;
using test::surface;

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// Every output of the two walks, compared as bits. Always the paper ball (o's other settings
// kept): with the default ball both calls would run the same walk, and compare nothing.
void check_identical(const mesh::TriangleMesh& m, curvature::CurvatureOptions o = {},
                     int threads = 1) {
  o.ball = curvature::Ball::kPaper;
  const mesh::MeshAdjacency a = mesh::build_adjacency(m);
  ThreadPool pool(threads);
  const curvature::CurvatureField f = curvature::compute_curvature(m, a, o, pool);
  const curvature::CurvatureField g =
      curvature::detail::compute_curvature_general_walk(m, a, o, pool);
  CHECK(same_bits(f.normal, g.normal));
  CHECK(same_bits(f.e_max, g.e_max));
  CHECK(same_bits(f.e_min, g.e_min));
  CHECK(same_bits(f.kappa_max, g.kappa_max));
  CHECK(same_bits(f.kappa_min, g.kappa_min));
  CHECK(same_bits(f.anisotropy_weight, g.anisotropy_weight));
  CHECK(f.skipped == g.skipped);
  CHECK(f.skip_reasons == g.skip_reasons);
  CHECK(f.degenerate_faces == g.degenerate_faces);
  CHECK(f.inconsistent_edges == g.inconsistent_edges);
  CHECK(f.boundary_vertices == g.boundary_vertices);
}

}  // namespace

TEST_CASE("paper ball walk: bit-identical to the general walk on closed surfaces") {
  for (mesh::SurfaceKind k :
       {mesh::SurfaceKind::kTorus, mesh::SurfaceKind::kEllipsoid, mesh::SurfaceKind::kTorusKnot}) {
    const mesh::TriangleMesh m = surface(params(k)).p.mesh;
    check_identical(m);
    curvature::CurvatureOptions unsigned_angle;
    unsigned_angle.unsigned_dihedral = true;
    check_identical(m, unsigned_angle);
    curvature::CurvatureOptions wide;
    wide.default_radius_factor = 5.5;
    check_identical(m, wide, 2);
  }
}

TEST_CASE("paper ball walk: bit-identical with boundaries, slivers and isolated vertices") {
  // Open cylinder and saddle: boundary edges on the balls' rims.
  check_identical(surface(params(mesh::SurfaceKind::kCylinder)).p.mesh);
  check_identical(surface(params(mesh::SurfaceKind::kSaddle)).p.mesh);
  // An icosphere with a zero-area, a collinear and a lone triangle, a duplicate vertex.
  mesh::TriangleMesh m = surface(params(mesh::SurfaceKind::kIcosphere)).p.mesh;
  m.triangles.push_back({0, 0, 1});
  const int32_t c = m.vertex_count();
  m.positions.push_back(0.5 * (m.positions[0] + m.positions[1]));
  m.triangles.push_back({0, 1, c});
  m.positions.push_back(m.positions[5]);
  const int32_t b = m.vertex_count();
  for (int i = 0; i < 3; ++i) m.positions.push_back(glm::dvec3(5 + i, 5 + (i == 2), 5));
  m.triangles.push_back({b, b + 1, b + 2});
  m.normals.clear();  // angle-weighted normals, from the faces
  check_identical(m);
  // A NaN position: its faces are degenerate, their neighbours see a degenerate face across.
  mesh::TriangleMesh n = surface(params(mesh::SurfaceKind::kTorus, 32, 16)).p.mesh;
  n.positions[40].y = std::numeric_limits<double>::quiet_NaN();
  check_identical(n);
}

TEST_CASE("paper ball walk: bit-identical with inconsistently oriented faces (signs flipped)") {
  // Flipped faces, left as they are: across their edges beta has opposite signs on the two
  // sides, and a ball whose rim cuts such an edge counts it from the face of higher index.
  mesh::TriangleMesh m = surface(params(mesh::SurfaceKind::kTorus, 32, 16)).p.mesh;
  for (int32_t t : {7, 100, 101, 333, 600}) std::swap(m.triangles[t][1], m.triangles[t][2]);
  const mesh::MeshAdjacency a = mesh::build_adjacency(m);
  ThreadPool pool(1);
  // 5 faces, 3 edges each, less the edge that the neighbours 100 and 101 still agree on.
  CHECK(curvature::count_inconsistent_edges(m, a) == 13);
  CHECK(curvature::compute_curvature(m, a, {}, pool).inconsistent_edges == 13);
  check_identical(m);
  curvature::CurvatureOptions unsigned_angle;
  unsigned_angle.unsigned_dihedral = true;
  check_identical(m, unsigned_angle);
  mesh::TriangleMesh open = surface(params(mesh::SurfaceKind::kPlane)).p.mesh;
  for (int32_t t : {3, 40, 41}) std::swap(open.triangles[t][1], open.triangles[t][2]);
  check_identical(open);
}

}  // namespace glint
