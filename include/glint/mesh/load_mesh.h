// glint/mesh/load_mesh.h -- reading OFF, OBJ and PLY files (through CGAL's IO).
//
// The format is chosen by the extension (.off, .obj, .ply, any case). CGAL reads the polygon
// soup (CGAL::IO::read_OFF / read_OBJ / read_PLY, ASCII or binary PLY); glint validates it.
// Vertices keep the file's order and indices (unreferenced vertices stay, with a fallback
// normal), so per-vertex outputs line up with the input file.
//  - Polygons are triangulated: a fan for convex ones, CGAL's
//    Polygon_mesh_processing::triangulate_hole_polyline otherwise, keeping the polygon's
//    winding (Newell normal).
//  - Vertex normals come from the file when it has them for every vertex (OFF: NOFF; PLY:
//    nx ny nz vertex properties), normalised; else angle-weighted (mesh/vertex_normals.h).
//    OBJ `vn` normals belong to face corners, not vertices, and are not read.
//  - Validation: a missing file, an unknown extension, a file CGAL rejects (for ASCII OFF and
//    OBJ the offending element and line are found and named), NaN/Inf coordinates
//    ("vertex 12: coordinate is NaN"), out-of-range indices ("face 7: vertex index 900 out of
//    range (mesh has 40 vertices)"; OBJ indices are quoted as written, from 1), non-finite
//    file normals and a mesh with no faces throw InputError naming the file and the element.
//    Degenerate triangles (a repeated index, or area below 1e-12 of the longest edge
//    squared) and polygons of fewer than 3 vertices are dropped and counted.
// Not done here: orientation consistency, manifoldness, merging duplicate vertices (the
// curvature module and the scene decide what to do with those).
#pragma once

#include <filesystem>
#include <string>

#include "glint/core/parallel.h"
#include "glint/mesh/triangle_mesh.h"

namespace glint::mesh {

struct MeshLoadReport {
  int64_t polygons_read = 0;
  int64_t degenerate_faces_dropped = 0;  // triangles (after triangulation) and short polygons
  bool normals_from_file = false;
  // Which reader read the file: "plain OFF" (the fast path for plain ASCII OFF) or "CGAL"
  // (every other file, after glint's structural scan).
  std::string reader;
  std::string warning;  // one line, empty when nothing to say ("dropped 3 degenerate faces")
};

// Returns the mesh with #V unit normals. Throws InputError on a missing or malformed file;
// *report, when given, says what was read and dropped.
TriangleMesh load_mesh(const std::filesystem::path& path, MeshLoadReport* report = nullptr);
// The same mesh, bit for bit, with the computed normals' per-corner angles on the pool's
// threads (vertex_normals.h).
TriangleMesh load_mesh(const std::filesystem::path& path, MeshLoadReport* report, ThreadPool& pool);

// How big the mesh in `path` is, read before the mesh is (for the memory estimate a run is
// refused by): OFF and PLY from their headers (a face counted as one triangle: a k-gon's
// corners are not read here), OBJ from one streaming pass (a k-gon as k - 2 triangles).
// Refuses, as load_mesh would, what is not a regular file, an unknown extension, a header
// that cannot be read or declares more than the file can hold, and a line of more than
// 16 MiB (a sparse file of zeros is refused after reading that much of it).
MeshCounts declared_mesh_counts(const std::filesystem::path& path);

}  // namespace glint::mesh
