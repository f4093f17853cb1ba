#include "glint/mesh/adjacency.h"

#include <algorithm>
#include <string>

#include "glint/core/error.h"

namespace glint::mesh {

MeshAdjacency build_adjacency(const TriangleMesh& mesh) {
  const int32_t nv = mesh.vertex_count();
  const int32_t nf = mesh.triangle_count();
  MeshAdjacency adj;

  // vertex -> triangles: counting sort, so each row lists triangles in increasing index.
  adj.vertex_triangle_offsets.assign(static_cast<size_t>(nv) + 1, 0);
  for (int32_t t = 0; t < nf; ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] < 0 || tri[k] >= nv)
        throw InputError(mesh.source, "triangle " + std::to_string(t),
                         "vertex index " + std::to_string(tri[k]) + " out of range (mesh has " +
                             std::to_string(nv) + " vertices)");
      // A triangle listing a vertex twice is incident to it once.
      if (k > 0 && tri[k] == tri[0]) continue;
      if (k > 1 && tri[k] == tri[1]) continue;
      ++adj.vertex_triangle_offsets[tri[k] + 1];
    }
  }
  for (int32_t v = 0; v < nv; ++v)
    adj.vertex_triangle_offsets[v + 1] += adj.vertex_triangle_offsets[v];
  adj.vertex_triangles.resize(adj.vertex_triangle_offsets[nv]);
  std::vector<int32_t> fill(adj.vertex_triangle_offsets.begin(),
                            adj.vertex_triangle_offsets.end() - 1);
  for (int32_t t = 0; t < nf; ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      if (k > 0 && tri[k] == tri[0]) continue;
      if (k > 1 && tri[k] == tri[1]) continue;
      adj.vertex_triangles[fill[tri[k]]++] = t;
    }
  }

  // triangle -> neighbours: sort the undirected edges, then every run of exactly two
  // entries from two different triangles is a manifold interior edge. O(F log F), and the
  // order (key, triangle, slot) is total, so the result does not depend on the sort.
  struct HalfEdge {
    int32_t lo, hi, tri, slot;
  };
  std::vector<HalfEdge> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (int32_t t = 0; t < nf; ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int32_t a = tri[k], b = tri[(k + 1) % 3];
      if (a == b) continue;  // collapsed edge of a degenerate triangle: crosses to nothing
      edges.push_back({std::min(a, b), std::max(a, b), t, k});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    if (x.lo != y.lo) return x.lo < y.lo;
    if (x.hi != y.hi) return x.hi < y.hi;
    if (x.tri != y.tri) return x.tri < y.tri;
    return x.slot < y.slot;
  });
  adj.triangle_neighbors.assign(nf, {-1, -1, -1});
  for (size_t i = 0; i < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    if (j - i == 2 && edges[i].tri != edges[i + 1].tri) {
      adj.triangle_neighbors[edges[i].tri][edges[i].slot] = edges[i + 1].tri;
      adj.triangle_neighbors[edges[i + 1].tri][edges[i + 1].slot] = edges[i].tri;
    }
    i = j;
  }
  return adj;
}

}  // namespace glint::mesh
