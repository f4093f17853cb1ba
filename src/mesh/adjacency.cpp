#include "glint/mesh/adjacency.h"

#include <string>

#include "glint/core/error.h"

namespace glint::mesh {

MeshAdjacency build_adjacency(const TriangleMesh& mesh, ThreadPool& pool) {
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

  // triangle -> neighbours. Edge k of t joins a and b. Every triangle holding both a and b is
  // in a's row, so the half-edges with the same two ends are found there: the edge is a
  // manifold interior edge when there are exactly two, of two different triangles (a
  // non-manifold edge has more; a triangle listing a vertex twice can hold both). Each
  // triangle writes only its own entry.
  adj.triangle_neighbors.resize(size_t(nf));
  const auto* tris = mesh.triangles.data();
  const int32_t* offsets = adj.vertex_triangle_offsets.data();
  const int32_t* incident = adj.vertex_triangles.data();
  parallel_for(pool, nf, 4096, [&](int64_t begin, int64_t end) {
    for (int64_t t = begin; t < end; ++t) {
      const std::array<int32_t, 3> tri = tris[t];
      std::array<int32_t, 3>& across = adj.triangle_neighbors[size_t(t)];
      for (int k = 0; k < 3; ++k) {
        const int32_t a = tri[k], b = tri[(k + 1) % 3];
        across[k] = -1;
        if (a == b) continue;  // collapsed edge of a degenerate triangle: crosses to nothing
        int sides = 0;
        int32_t other = -1;
        for (int32_t i = offsets[a]; i < offsets[a + 1]; ++i) {
          const int32_t u = incident[i];
          const std::array<int32_t, 3> ut = tris[u];
          for (int m = 0; m < 3; ++m) {
            const int32_t x = ut[m], y = ut[(m + 1) % 3];
            if ((x == a && y == b) || (x == b && y == a)) {
              ++sides;
              if (u != t) other = u;
            }
          }
        }
        if (sides == 2 && other >= 0) across[k] = other;
      }
    }
  });
  return adj;
}

MeshAdjacency build_adjacency(const TriangleMesh& mesh) {
  ThreadPool pool(1);
  return build_adjacency(mesh, pool);
}

}  // namespace glint::mesh
