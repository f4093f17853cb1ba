#include <doctest/doctest.h>

#include <algorithm>
#include <random>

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

// The definition, as the sort it used to be built by: every undirected edge's half-edges
// sorted by (ends, triangle, slot); a run of exactly two from two different triangles is a
// manifold interior edge.
std::vector<std::array<int32_t, 3>> neighbours_by_sorting(const mesh::TriangleMesh& m) {
  struct HalfEdge {
    int32_t lo, hi, tri, slot;
  };
  std::vector<HalfEdge> edges;
  for (int32_t t = 0; t < m.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
      if (a != b) edges.push_back({std::min(a, b), std::max(a, b), t, k});
    }
  std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return std::tie(x.lo, x.hi, x.tri, x.slot) < std::tie(y.lo, y.hi, y.tri, y.slot);
  });
  std::vector<std::array<int32_t, 3>> out(m.triangles.size(), {-1, -1, -1});
  for (size_t i = 0; i < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    if (j - i == 2 && edges[i].tri != edges[i + 1].tri) {
      out[edges[i].tri][edges[i].slot] = edges[i + 1].tri;
      out[edges[i + 1].tri][edges[i + 1].slot] = edges[i].tri;
    }
    i = j;
  }
  return out;
}

}  // namespace

TEST_CASE("adjacency: the triangle across each edge is the sorted edges' pair, any pool") {
  // A torus with random damage: flipped faces (neighbours all the same), fins on edges
  // (non-manifold: three or four faces), faces listing a vertex twice, duplicated faces.
  mesh::SurfaceParams p = mesh::default_surface_params(mesh::SurfaceKind::kTorus);
  p.resolution_u = 40;
  p.resolution_v = 20;
  p.jitter = 0.3;
  mesh::TriangleMesh m = mesh::make_procedural(p).mesh;
  std::mt19937 rng(7);
  const int32_t nf = m.triangle_count(), nv = m.vertex_count();
  for (int i = 0; i < 60; ++i) {
    const int32_t t = int32_t(rng() % uint32_t(nf));
    switch (i % 4) {
      case 0:
        std::swap(m.triangles[t][0], m.triangles[t][1]);
        break;
      case 1:
        m.triangles.push_back({m.triangles[t][0], m.triangles[t][1], int32_t(rng() % nv)});
        break;
      case 2:
        m.triangles.push_back({m.triangles[t][1], m.triangles[t][2], m.triangles[t][1]});
        break;
      case 3:
        m.triangles.push_back(m.triangles[t]);
        break;
    }
  }
  const auto expected = neighbours_by_sorting(m);
  int crossed = 0;
  for (const auto& n : expected) crossed += (n[0] >= 0) + (n[1] >= 0) + (n[2] >= 0);
  CHECK(crossed > 2 * nf);  // most edges still pair
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    CHECK(mesh::build_adjacency(m, pool).triangle_neighbors == expected);
  }
  CHECK(mesh::build_adjacency(m).triangle_neighbors == expected);
}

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
