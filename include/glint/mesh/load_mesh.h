// glint/mesh/load_mesh.h -- reading OFF, OBJ and PLY files (through CGAL's IO).
//
// Polygons are triangulated (fan for convex, CGAL's triangulation otherwise); vertex normals
// come from the file when it has them for every vertex, else are computed angle-weighted.
// Validation: NaN/Inf coordinates, out-of-range indices and a mesh with no faces throw
// InputError naming the file and the element; degenerate (zero-area or repeated-index)
// faces are dropped and counted.
#pragma once

#include <filesystem>
#include <string>

#include "glint/mesh/triangle_mesh.h"

namespace glint {

struct MeshLoadReport {
  int64_t polygons_read = 0;
  int64_t degenerate_faces_dropped = 0;
  bool normals_from_file = false;
  std::string warning;  // one line, empty when nothing to say ("dropped 3 degenerate faces")
};

// Throws InputError on a missing or malformed file.
TriangleMesh load_mesh(const std::filesystem::path& path, MeshLoadReport* report = nullptr);

}  // namespace glint
