// glint/mesh/write_ply.h -- writing a triangle mesh with per-vertex scalar fields to PLY.
//
// For outputs that other tools read back (the curvature CLI's fields, golden meshes): vertex
// element with x y z, nx ny nz when the mesh has normals, then one property per named field,
// all float64 so that ground-truth values survive the round trip; face element with
// `property list uchar int vertex_indices`. The file is written through
// glint::write_atomically, so a failed write never leaves a partial file behind.
// Not done here: colours, texture coordinates, other element types.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "glint/mesh/triangle_mesh.h"

namespace glint::mesh {

enum class PlyEncoding { kBinaryLittleEndian, kAscii };

// Inputs: path; mesh (#V positions, #V normals or none, #F triangles); vertex_properties,
// a list of (name, #V values). Names must be non-empty, without whitespace, distinct and not
// one of x y z nx ny nz; every value finite. Violations throw std::invalid_argument (they are
// the caller's bug, not bad user input); I/O failure throws std::runtime_error. ASCII output
// prints doubles with 17 significant digits (round-trips exactly).
void write_ply(const std::filesystem::path& path, const TriangleMesh& mesh,
               const std::vector<std::pair<std::string, std::vector<double>>>& vertex_properties,
               PlyEncoding encoding = PlyEncoding::kBinaryLittleEndian);

}  // namespace glint::mesh
