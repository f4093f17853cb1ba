#include <doctest/doctest.h>

#include "glint/core/error.h"
#include "glint/mesh/adjacency.h"
#include "glint/mesh/procedural.h"

using namespace glint;

namespace {

// The edge k of triangle t joins triangles[t][k] and triangles[t][(k + 1) % 3].
bool shares_edge(const mesh::TriangleMesh& m, int32_t t, int k, int32_t other) {
  const int32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
  for (int j = 0; j < 3; ++j) {
    const int32_t c = m.triangles[other][j], d = m.triangles[other][(j + 1) % 3];
    if ((a == c && b == d) || (a == d && b == c)) return true;
  }
  return false;
}

// Two triangles forming a unit square in the xy plane: 0-1-2 and 0-2-3.
mesh::TriangleMesh square() {
  mesh::TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.source = "square";
  return m;
}

}  // namespace

TEST_CASE("adjacency: closed icosphere, every edge has a symmetric neighbour") {
  mesh::SurfaceParams p = mesh::default_surface_params(mesh::SurfaceKind::kIcosphere);
  p.subdivisions = 2;
  const mesh::TriangleMesh m = mesh::make_procedural(p).mesh;
  const mesh::MeshAdjacency adj = mesh::build_adjacency(m);
  REQUIRE(adj.triangle_neighbors.size() == m.triangles.size());
  for (int32_t t = 0; t < m.triangle_count(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int32_t n = adj.triangle_neighbors[t][k];
      REQUIRE(n >= 0);
      CHECK(n != t);
      CHECK(shares_edge(m, t, k, n));
      // symmetric: n lists t across the same edge
      int back = 0;
      for (int j = 0; j < 3; ++j) back += adj.triangle_neighbors[n][j] == t;
      CHECK(back == 1);
    }
  }
}

TEST_CASE("adjacency: vertex rows list exactly the incident triangles, increasing") {
  mesh::SurfaceParams p = mesh::default_surface_params(mesh::SurfaceKind::kTorus);
  p.resolution_u = 7;
  p.resolution_v = 5;
  const mesh::TriangleMesh m = mesh::make_procedural(p).mesh;
  const mesh::MeshAdjacency adj = mesh::build_adjacency(m);
  REQUIRE(adj.vertex_triangle_offsets.size() == m.positions.size() + 1);
  CHECK(adj.vertex_triangle_offsets.back() == 3 * m.triangle_count());
  for (int32_t v = 0; v < m.vertex_count(); ++v) {
    const int32_t b = adj.vertex_triangle_offsets[v], e = adj.vertex_triangle_offsets[v + 1];
    CHECK(e - b == 6);  // a regular torus grid: six triangles at every vertex
    for (int32_t i = b; i < e; ++i) {
      const auto& t = m.triangles[adj.vertex_triangles[i]];
      CHECK((t[0] == v || t[1] == v || t[2] == v));
      if (i > b) CHECK(adj.vertex_triangles[i - 1] < adj.vertex_triangles[i]);
    }
  }
}

TEST_CASE("adjacency: boundary edges of an open square are -1") {
  const mesh::MeshAdjacency adj = mesh::build_adjacency(square());
  // Triangle 0 = (0,1,2): edge 2 (2-0) is the diagonal, shared with triangle 1.
  CHECK(adj.triangle_neighbors[0] == std::array<int32_t, 3>{-1, -1, 1});
  // Triangle 1 = (0,2,3): edge 0 (0-2) is the diagonal.
  CHECK(adj.triangle_neighbors[1] == std::array<int32_t, 3>{0, -1, -1});
  CHECK(adj.vertex_triangle_offsets == std::vector<int32_t>{0, 2, 3, 5, 6});
  CHECK(adj.vertex_triangles == std::vector<int32_t>{0, 1, 0, 0, 1, 1});
}

TEST_CASE("adjacency: a non-manifold edge (three triangles) is crossed by no one") {
  mesh::TriangleMesh m = square();
  m.positions.push_back({0.5, 0.5, 1});
  m.triangles.push_back({0, 2, 4});  // a fin on the diagonal 0-2
  const mesh::MeshAdjacency adj = mesh::build_adjacency(m);
  CHECK(adj.triangle_neighbors[0][2] == -1);
  CHECK(adj.triangle_neighbors[1][0] == -1);
  CHECK(adj.triangle_neighbors[2][0] == -1);
}

TEST_CASE("adjacency: a degenerate triangle with a repeated index does not pair with itself") {
  mesh::TriangleMesh m = square();
  m.triangles.push_back({1, 2, 1});  // edges 1-2, 2-1 (itself), 1-1
  const mesh::MeshAdjacency adj = mesh::build_adjacency(m);
  CHECK(adj.triangle_neighbors[2] == std::array<int32_t, 3>{-1, -1, -1});
  // 1-2 now has two entries from triangles 0 and 2 (twice): not a manifold pair.
  CHECK(adj.triangle_neighbors[0][1] == -1);
  // vertex 1 lists triangle 2 once
  CHECK(adj.vertex_triangle_offsets[2] - adj.vertex_triangle_offsets[1] == 2);
}

TEST_CASE("adjacency: an out-of-range index throws InputError naming the triangle") {
  mesh::TriangleMesh m = square();
  m.triangles[1][2] = 9;
  try {
    mesh::build_adjacency(m);
    FAIL("no throw");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "square: triangle 1: vertex index 9 out of range (mesh has 4 vertices)");
  }
}
