// glint/highlight/principal_frames.h -- the per-vertex curvature frames the highlight module reads.
//
// The highlight module takes principal curvatures and directions as plain input so that it
// does not depend on how they were obtained: the render driver fills this from the curvature
// module's estimate (method.md §1), tests fill it from the exact truth of a procedural surface.
//
// Conventions
//  - Object space of the mesh, one entry per vertex (#V each, same order as positions).
//  - normal, e_max, e_min unit length and mutually orthogonal, (e_max, e_min, normal)
//    right-handed. e_max is the direction along which the normal turns at rate kappa_max.
//  - kappa_max >= kappa_min, in 1/length; positive where the surface is convex with respect
//    to the outward normal.
//  - Directions are line fields: e and -e mean the same; consumers align signs themselves.
//  - `normal` is the frame's normal. The specular-point solve uses the mesh's render normals
//    (TriangleMesh::normals) instead, because the highlight that is drawn is the one of those
//    normals; the frames contribute curvature and directions only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace glint::highlight {

struct PrincipalFrames {
  std::vector<glm::dvec3> normal;  // #V unit
  std::vector<glm::dvec3> e_max;   // #V unit tangent, direction of kappa_max
  std::vector<glm::dvec3> e_min;   // #V unit tangent, direction of kappa_min
  std::vector<double> kappa_max;   // #V, 1/length
  std::vector<double> kappa_min;   // #V, 1/length, <= kappa_max

  int32_t size() const { return static_cast<int32_t>(normal.size()); }
};

// Throws InputError(source, "principal frames", ...) unless every array has `vertex_count`
// entries and every value is finite.
void validate_principal_frames(const PrincipalFrames& frames, int32_t vertex_count,
                               const std::string& source);

}  // namespace glint::highlight
