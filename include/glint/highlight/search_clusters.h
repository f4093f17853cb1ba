// glint/highlight/search_clusters.h -- groups of nearby triangles with similar render
// normals, made once per mesh, that let the maximum-specular-point search skip a whole group
// per frame (find_specular_points, specular_points.h).
//
// Far from the highlight every triangle fails the search's residual bound
// (SpecularPointOptions::cull_by_bound): there D_i = N_i - H_i are long and nearly agree. A
// cluster keeps a ball around its render normals and one around its vertices; from the balls,
// the light and the eye, the search bounds every D_i of the cluster by one ball (centre
// normal_centre - H at the centre, radius normal_radius plus H's spread over the position
// ball) and, where that ball is far enough from the origin, knows that the bound culls every
// triangle of the cluster, without computing H at its vertices or testing its triangles
// (specular_points.cpp, ClusterBound::culled, says how, with its rounding margins). The kept
// triangles are those of the triangle-by-triangle search: the points and their bits are the
// same, and so are the counters (a skipped triangle counts as residual_rejected and
// residual_bound, which is what the bound would have said of it).
//
// Conventions
//  - Object space (the mesh's), as the search: positions and render normals as the mesh has
//    them (TriangleMesh::positions, ::normals); lengths in scene units.
//  - Each cluster's triangles are ascending triangle indices; its vertices are every corner of
//    its triangles once each, in the order its triangles meet them. Every triangle is in exactly
//    one cluster; a vertex is in each cluster one of its triangles is in.
//  - Clusters are the cells of a grid over the triangles' centroids (12 mean edge lengths a
//    side) crossed with the cells of a cube map over the triangles' mean normals (4 x 4 a
//    face), in the order of (cell, cube-map cell): a function of the mesh alone.
//  - No clusters (an empty SearchClusters, which the search ignores) for a mesh of more than
//    2^18 triangles, or whose clusters would hold fewer than 20 triangles on average (a scan's
//    noisy normals spread a cell's triangles over many cube-map cells: each cluster's test
//    would then cost about what it saves).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/mesh/triangle_mesh.h"

namespace glint::highlight {

struct SearchCluster {
  int32_t first_triangle = 0, triangle_count = 0;  // into SearchClusters::triangles, ::corners
  int32_t first_vertex = 0, vertex_count = 0;      // into SearchClusters::vertices
  // Every render normal of the cluster's vertices is within normal_radius of normal_centre,
  // and every position within radius of centre (both radii rounded up: see the .cpp).
  glm::dvec3 normal_centre{0.0};
  double normal_radius = 0;
  glm::dvec3 centre{0.0};
  double radius = 0;
};

struct SearchClusters {
  std::vector<SearchCluster> clusters;
  std::vector<int32_t> triangles;                // triangle indices, cluster after cluster
  std::vector<std::array<int32_t, 3>> corners;   // corners[i] = mesh.triangles[triangles[i]]
  std::vector<int32_t> vertices;                 // each cluster's vertices, cluster after cluster
  int64_t vertex_count = 0, triangle_count = 0;  // of the mesh they were made for

  // Whether these clusters were made for a mesh of this many vertices and triangles (the
  // search uses them only then; a mesh changed since would need new ones).
  bool fits(const mesh::TriangleMesh& mesh) const {
    return vertex_count == mesh.vertex_count() && triangle_count == mesh.triangle_count();
  }
  // Heap bytes held.
  size_t bytes() const {
    return clusters.capacity() * sizeof(SearchCluster) + triangles.capacity() * sizeof(int32_t) +
           corners.capacity() * sizeof(std::array<int32_t, 3>) +
           vertices.capacity() * sizeof(int32_t);
  }
};

// The clusters of `mesh` (its positions, render normals and triangles; indices already
// checked: TriangleMesh's invariant). Empty for a mesh without triangles, whose normals are
// not one a vertex, or as above; a non-finite position or normal leaves its clusters
// unskippable (infinite radii), never wrong. O(#F) time and memory.
SearchClusters build_search_clusters(const mesh::TriangleMesh& mesh);

// Bytes build_search_clusters' result holds for a mesh of this many triangles, at most (for
// memory estimates before loading; 0 where it makes none): 32 a triangle. While made it
// needs 13 a triangle and 4 a vertex more.
size_t search_clusters_bytes(int64_t triangle_count);

}  // namespace glint::highlight
