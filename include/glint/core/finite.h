// glint/core/finite.h -- finite checks on vectors: the test every stage applies before a
// value may travel on (no NaN or infinity reaches an output).
//
// Conventions
//  - "Finite" is std::isfinite on every component: false for NaN and for +-infinity.
//  - Works for any glm vector of floating-point components (dvec3, vec3, vec4, ...).
#pragma once

#include <cmath>

#include <glm/vector_relational.hpp>

namespace glint {

template <glm::length_t L, typename T, glm::qualifier Q>
bool all_finite(const glm::vec<L, T, Q>& v) {
  for (glm::length_t i = 0; i < L; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

}  // namespace glint
