// glint/curvature/orientation.h -- consistent face orientation, which the signed dihedral
// angle needs (a flipped face turns a convex edge into a concave one).
//
// Detection is plain: an interior edge whose two faces run it in the same direction.
// Repair goes through CGAL's Polygon Mesh Processing (orient_polygon_soup), and only for a
// closed mesh, where "outward" is defined: each connected component is then flipped whole if
// its signed volume is negative. Open meshes are reported, never changed: which side is out
// is the author's choice there.
#pragma once

#include <cstdint>
#include <string>

#include "glint/mesh/adjacency.h"
#include "glint/mesh/triangle_mesh.h"

namespace glint::curvature {

// Interior edges whose two faces disagree in orientation (each edge counted once).
int64_t count_inconsistent_edges(const mesh::TriangleMesh& mesh,
                                 const mesh::MeshAdjacency& adjacency);

// Whether every edge has exactly two faces (no boundary, no non-manifold edge).
bool is_closed(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adjacency);

struct OrientationRepair {
  bool changed = false;  // triangles were re-wound (positions and their order unchanged)
  int64_t flipped_faces = 0;
  std::string message;  // one line for the user, empty when nothing to say
};

// Orients `mesh` consistently and outward when it is closed and inconsistent; otherwise leaves
// it unchanged and says so in the message. Normals are not recomputed (the caller does).
// Vertices are never duplicated: if CGAL would have to split a non-orientable surface the mesh
// is left as it was and the message says so.
OrientationRepair orient_consistently(mesh::TriangleMesh& mesh,
                                      const mesh::MeshAdjacency& adjacency);

}  // namespace glint::curvature
