// glint/mesh/adjacency.h -- who touches whom, computed once per mesh.
//
// Both the curvature ball walk (docs/method.md §1) and the projector restriction walk (§7) run
// over this; it is built once when a mesh is loaded and never per frame.
//  - vertex -> incident triangles, compressed rows (CSR), triangles in increasing index.
//  - triangle -> the triangle across each edge. Edge k of triangle t joins
//    triangles[t][k] and triangles[t][(k + 1) % 3]. -1 marks a boundary edge, and also a
//    non-manifold edge (shared by more than two triangles): neither walk crosses those.
//    A collapsed edge of a degenerate triangle (both ends the same vertex) is -1 too, and a
//    triangle never neighbours itself. Two triangles sharing an edge are neighbours whether
//    or not their windings agree (orientation checks belong to the curvature module).
//  - Deterministic: the result depends on the mesh only, never on the pool. The vertex rows
//    by a counting sort; the triangle across an edge by a search of the edge's first
//    vertex's row (each triangle that holds both ends of the edge is in it), one triangle
//    after another in fixed chunks on the pool: O(F * valence), no global sort.
// Throws InputError (file = mesh.source, place = "triangle t") on an out-of-range index (the
// first such triangle).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "glint/core/parallel.h"
#include "glint/mesh/triangle_mesh.h"

namespace glint::mesh {

struct MeshAdjacency {
  std::vector<int32_t> vertex_triangle_offsets;  // #V + 1
  std::vector<int32_t> vertex_triangles;  // incident triangles of v at [offsets[v], offsets[v+1])
  std::vector<std::array<int32_t, 3>> triangle_neighbors;  // #F, -1 across boundary/non-manifold
};

MeshAdjacency build_adjacency(const TriangleMesh& mesh, ThreadPool& pool);
MeshAdjacency build_adjacency(const TriangleMesh& mesh);  // on the calling thread

}  // namespace glint::mesh
