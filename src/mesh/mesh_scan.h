// src/mesh/mesh_scan.h -- private to the mesh module: structural checks of a mesh file made
// before CGAL reads it.
//
// CGAL's readers trust the counts a file declares (an OFF header's #V, a face's corner
// count, a PLY list length) and allocate for them, and they accept what glint must refuse
// (an OFF index "2.9", junk after the last face, OBJ index 0 or 2147483648). These scanners
// read the file once, streaming, with memory bounded by its longest line, and check every
// declared count against what the rest of the file can hold before anything is allocated
// for it. A file they pass holds exactly what it declares, so CGAL's allocations are bounded
// by the file's size. Indices are 0-based for OFF and PLY, as written (1-based) for OBJ.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "glint/mesh/triangle_mesh.h"

namespace glint::mesh::detail {

struct ScanProblem {
  std::string place;    // "header", "vertex 3", "face 7", "" (the whole file)
  std::string message;  // "vertex index 9 out of range (mesh has 3 vertices) (line 8)"
};

// Lines of OFF, OBJ and a PLY header are read up to kMaxLineBytes (a polygon of two million
// corners fits), ASCII PLY values up to kMaxTokenBytes: a longer one is a problem, found
// after reading that much, so that a file of one endless line or token (a sparse file of
// zeros) costs bounded memory and time.
constexpr std::size_t kMaxLineBytes = std::size_t(16) << 20;
constexpr std::size_t kMaxTokenBytes = 1024;

// Each returns the first problem found, or nothing when the file is well formed.
// file_size: the file's size in bytes (checked by the caller to be a regular file).
std::optional<ScanProblem> scan_off(const std::filesystem::path& path, std::uintmax_t file_size);
std::optional<ScanProblem> scan_obj(const std::filesystem::path& path);
std::optional<ScanProblem> scan_ply(const std::filesystem::path& path, std::uintmax_t file_size);

// The counts a file declares, read before the file is (load_mesh.h's declared_mesh_counts):
// an OFF header (checked as scan_off checks it), a PLY header's vertex and face elements (a
// face counted as one triangle), an OBJ file's v lines and f lines' corners (a k-gon as k - 2
// triangles) in one streaming pass. A problem in what was read is returned.
std::optional<ScanProblem> declared_off(const std::filesystem::path& path, std::uintmax_t file_size,
                                        MeshCounts* counts);
std::optional<ScanProblem> declared_ply(const std::filesystem::path& path, MeshCounts* counts);
std::optional<ScanProblem> declared_obj(const std::filesystem::path& path, MeshCounts* counts);

}  // namespace glint::mesh::detail
