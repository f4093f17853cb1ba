// glint/mesh/triangle_mesh.h -- the indexed triangle mesh every stage reads.
//
// Conventions
//  - Positions are in the mesh's own object space, double precision (geometry set-up and
//    solvers work in double; the raster stage converts to float at the vertex stage).
//  - Triangles are index triples into `positions`, counter-clockwise when seen from outside
//    (the outward normal is (p1 - p0) x (p2 - p0) normalised).
//  - `normals` are unit length, one per vertex, pointing outward: from the file when it has
//    them, else angle-weighted averages of face normals (mesh/vertex_normals.h).
//  - A mesh holds no renderer or analysis state; adjacency and curvature are computed from it
//    by the modules that need them, only when a scene needs them.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace glint::mesh {

// How big a mesh is, known before it is built or read (procedural.h, load_mesh.h): what the
// memory estimates of a run are made from.
struct MeshCounts {
  int64_t vertices = 0;
  int64_t triangles = 0;
  // An OFF header that the plain-OFF fast path takes: the file will most likely be read by
  // it, at its memory cost rather than CGAL's (load_mesh.h).
  bool plain_off = false;
};

struct TriangleMesh {
  std::vector<glm::dvec3> positions;              // #V, object space
  std::vector<glm::dvec3> normals;                // #V, unit, outward (empty until computed)
  std::vector<std::array<int32_t, 3>> triangles;  // #F, counter-clockwise from outside
  std::string source;  // file path or procedural description, used in messages

  int32_t vertex_count() const { return static_cast<int32_t>(positions.size()); }
  int32_t triangle_count() const { return static_cast<int32_t>(triangles.size()); }
};

}  // namespace glint::mesh
