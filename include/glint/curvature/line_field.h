// glint/curvature/line_field.h -- principal directions are line fields: d and -d are the
// same direction (method.md §1). Before averaging or interpolating directions from several
// vertices, flip each to agree with a reference (the first one, by default); otherwise two
// nearly equal directions of opposite sign cancel.
//
// All vectors are 3D, object space. A zero result (all inputs cancel or are zero) is returned
// as the reference rather than as NaN.
#pragma once

#include <span>

#include <glm/vec3.hpp>

namespace glint {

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

}  // namespace glint
