// src/curvature/ball_geometry.h -- exact pieces of a triangle and an edge inside a sphere, for
// the exact-ball variant of the curvature tensor (docs/method.md §1). Private to the module.
#pragma once

#include <glm/vec3.hpp>

namespace glint::curvature::detail {

// Length of the part of segment [p0, p1] inside the closed ball (center, radius).
double segment_length_in_ball(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& center,
                              double radius);

// Area of the part of triangle (p0, p1, p2) inside the ball (center, radius).
double triangle_area_in_ball(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                             const glm::dvec3& center, double radius);

// Whether the triangle and the closed ball intersect in more than a point: a corner inside,
// an edge through the sphere, or the ball's centre projecting inside the triangle within r.
// Decided by comparisons, not by the sign of a computed area (which rounds to +-1e-17 for far
// triangles and would let a walk run over the whole mesh).
bool triangle_meets_ball(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                         const glm::dvec3& center, double radius);

}  // namespace glint::curvature::detail
