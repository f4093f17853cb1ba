// src/mesh/polygon_soup.h -- private to the mesh module: the boundary between CGAL's readers
// (cgal_io.cpp, the only translation unit that includes CGAL) and glint's validation
// (load_mesh.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/vec3.hpp>

namespace glint::mesh::detail {

enum class MeshFormat { kOff, kObj, kPly };

struct PolygonSoup {
  std::vector<glm::dvec3> positions;  // #V as read, unchecked
  // Polygon f's 0-based indices as read, unchecked: corners[starts[f]] to
  // corners[starts[f + 1] - 1]. One flat array: a million faces are not a million vectors.
  std::vector<int64_t> corners;
  std::vector<std::size_t> starts;  // #F + 1 entries (none when there are no polygons)
  std::vector<glm::dvec3> normals;  // #V when the file gave per-vertex normals

  std::size_t polygon_count() const { return starts.empty() ? 0 : starts.size() - 1; }
};

// Reads `path` with CGAL's reader for `format` (CGAL::IO::read_OFF / read_OBJ / read_PLY,
// and for PLY normals read_PLY_with_properties). Returns false when CGAL refuses the file.
// OFF normals come from NOFF files; PLY normals from nx/ny/nz vertex properties; OBJ `vn`
// lines are per corner, not per vertex, and are not read.
bool cgal_read_soup(const std::filesystem::path& path, MeshFormat format, PolygonSoup* soup);

// Triangulates one simple polygon loop (#n >= 4 points, possibly non-planar and non-convex)
// with CGAL::Polygon_mesh_processing::triangulate_hole_polyline. Returns n - 2 index
// triples into the loop, or an empty vector when CGAL finds no triangulation.
std::vector<std::array<int32_t, 3>> cgal_triangulate_loop(const std::vector<glm::dvec3>& loop);

}  // namespace glint::mesh::detail
