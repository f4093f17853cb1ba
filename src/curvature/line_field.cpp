#include "glint/curvature/line_field.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace glint::curvature {

glm::dvec3 align_direction(const glm::dvec3& d, const glm::dvec3& reference) {
  return glm::dot(d, reference) < 0 ? -d : d;
}

glm::dvec3 average_directions(std::span<const glm::dvec3> directions,
                              std::span<const double> weights, const glm::dvec3& reference) {
  if (directions.empty()) return reference;
  const glm::dvec3 ref = glm::dot(reference, reference) > 0 ? reference : directions[0];
  glm::dvec3 sum(0);
  for (size_t i = 0; i < directions.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    sum += w * align_direction(directions[i], ref);
  }
  const double len = glm::length(sum);
  // All inputs zero (or weights zero): return the reference rather than a NaN.
  if (!(len > 0) || !std::isfinite(len)) return ref;
  return sum / len;
}

glm::dvec3 interpolate_directions(const glm::dvec3& d0, const glm::dvec3& d1, const glm::dvec3& d2,
                                  const glm::dvec3& barycentric) {
  const glm::dvec3 dirs[3] = {d0, d1, d2};
  const double w[3] = {barycentric.x, barycentric.y, barycentric.z};
  return average_directions(dirs, w, d0);
}

glm::dvec3 average_tangent_directions(std::span<const glm::dvec3> directions,
                                      std::span<const double> weights, const glm::dvec3& normal) {
  glm::dvec3 t1(0.0);
  for (const glm::dvec3& d : directions) {
    const glm::dvec3 p = d - glm::dot(d, normal) * normal;
    const double len = glm::length(p);
    if (len > 1e-12) {
      t1 = p / len;
      break;
    }
  }
  if (t1 == glm::dvec3(0.0)) return t1;
  const glm::dvec3 t2 = glm::cross(normal, t1);
  double x = 0, y = 0, total = 0;
  for (size_t i = 0; i < directions.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    const glm::dvec3 p = directions[i] - glm::dot(directions[i], normal) * normal;
    const double len = glm::length(p);
    if (!(len > 1e-12)) continue;
    const double c = glm::dot(p, t1) / len, s = glm::dot(p, t2) / len;
    x += w * (c * c - s * s);  // cos 2 theta
    y += w * (2.0 * c * s);    // sin 2 theta
    total += std::abs(w);
  }
  if (!(std::hypot(x, y) > 1e-12 * total)) return glm::dvec3(0.0);
  const double half = 0.5 * std::atan2(y, x);  // in (-90, 90] degrees from t1
  return glm::normalize(std::cos(half) * t1 + std::sin(half) * t2);
}

}  // namespace glint::curvature
