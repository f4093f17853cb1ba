// glint/curvature/line_field.h -- principal directions are line fields: d and -d are the
// same direction (docs/method.md §1). Before averaging or interpolating directions from several
// vertices, flip each to agree with a reference (the first one, by default); otherwise two
// nearly equal directions of opposite sign cancel.
//
// All vectors are 3D, object space. A zero result (all inputs cancel or are zero) is returned
// as the reference rather than as NaN.
#pragma once

#include <span>

#include <glm/vec3.hpp>

namespace glint::curvature {

// d or -d, whichever has a non-negative dot product with reference.
glm::dvec3 align_direction(const glm::dvec3& d, const glm::dvec3& reference);

// Weighted mean of directions, each aligned with directions[0] (or `reference` when given
// non-zero), normalised. weights may be empty (all 1) or #directions.
glm::dvec3 average_directions(std::span<const glm::dvec3> directions,
                              std::span<const double> weights = {},
                              const glm::dvec3& reference = glm::dvec3(0));

// Barycentric interpolation of three directions, aligned with d0, normalised.
glm::dvec3 interpolate_directions(const glm::dvec3& d0, const glm::dvec3& d1, const glm::dvec3& d2,
                                  const glm::dvec3& barycentric);

// The weighted mean of line-field directions in the plane normal to `normal` (unit): each
// direction is projected on the plane and normalised, then averaged as a doubled angle
// (a direction at angle theta in the plane adds weight * (cos 2 theta, sin 2 theta)), and the
// mean angle is halved back. Unlike aligning 3D directions with a reference and summing, this
// has no sign choice to get wrong: two inputs 90 degrees from the reference, but close to
// each other, can no longer be aligned in opposite senses and cancel (vertex frames of a
// coarse mesh can differ by that much within one triangle). Continuous in the weights and
// the directions wherever the doubled-angle sum does not vanish.
//
// Angles are measured from the projection of the first direction that has one (so the
// result's sign follows that input's: it lies within 90 degrees of it). Weights may be
// negative (barycentrics slightly outside a triangle). Returns a unit vector in the plane,
// or the zero vector when no direction has a projection longer than 1e-12 or when the
// doubled-angle sum is below 1e-12 of the total |weight| (undefined: the caller chooses).
glm::dvec3 average_tangent_directions(std::span<const glm::dvec3> directions,
                                      std::span<const double> weights, const glm::dvec3& normal);

}  // namespace glint::curvature
