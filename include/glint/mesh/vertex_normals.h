// glint/mesh/vertex_normals.h -- per-vertex normals from the faces around each vertex.
//
// Angle-weighted normals (Thürmer & Wüthrich 1998, "Computing vertex normals from polygonal
// facets"): each incident triangle's unit normal weighted by the triangle's interior angle at
// the vertex. Unlike area or uniform weights, the result does not change when a face around
// the vertex is split, so it depends on the surface rather than on the tessellation.
//
// Conventions: triangles counter-clockwise from outside (triangle_mesh.h), so the normals
// point outward. Output is always unit length and finite. This header does not check or fix
// orientation consistency (the curvature module does).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/core/parallel.h"
#include "glint/mesh/triangle_mesh.h"

namespace glint::mesh {

// Inputs: mesh positions (#V) and triangles (#F); indices must be in range (else
// std::logic_error via GLINT_CHECK: a mesh that reached here was validated when built).
// Returns #V unit normals.
//
// Fallbacks, never NaN: a vertex whose angle-weighted sum vanishes or is not finite (no
// incident triangle, only zero-area triangles, or faces that cancel) gets the area-weighted
// sum of its incident faces' cross products if that is non-zero, else (0, 0, 1). Every such
// vertex index is appended, in increasing order, to *fallback_vertices when it is non-null
// (the vector is cleared first).
std::vector<glm::dvec3> angle_weighted_normals(const TriangleMesh& mesh,
                                               std::vector<int32_t>* fallback_vertices = nullptr);

// The same normals, bit for bit, with the corners' angles (three atan2 a triangle, most of
// the cost) computed on the pool's threads beforehand (24 bytes a triangle while it runs); the
// sums stay one pass in face order.
std::vector<glm::dvec3> angle_weighted_normals(const TriangleMesh& mesh, ThreadPool& pool,
                                               std::vector<int32_t>* fallback_vertices = nullptr);

}  // namespace glint::mesh
