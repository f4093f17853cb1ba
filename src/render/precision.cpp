#include "glint/render/precision.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/geometric.hpp>

#include "glint/core/error.h"

namespace glint::render {

FloatPrecision float_precision(const scene::Scene& scene, const mesh::TriangleMesh& mesh) {
  FloatPrecision f;
  if (mesh.positions.empty()) return f;
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  double far = 0;
  for (const glm::dvec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
    far = std::max(far, glm::length(p));
  }
  const glm::dvec3 centre = 0.5 * (lo + hi);
  double radius = 0;
  for (const glm::dvec3& p : mesh.positions) radius = std::max(radius, glm::distance(p, centre));
  const double scale = std::abs(scene.transform.scale);
  const glm::dvec3 t = glm::abs(scene.transform.translate);
  f.size = scale * radius;
  f.reach = std::max({t.x, t.y, t.z}) + scale * far;
  const float r = float(f.reach);
  f.spacing = double(std::nextafter(r, std::numeric_limits<float>::infinity())) - double(r);
  f.relative = f.size > 0 ? f.spacing / f.size : 0.0;
  return f;
}

void check_float_precision(const scene::Scene& scene, const mesh::TriangleMesh& mesh) {
  const FloatPrecision f = float_precision(scene, mesh);
  if (!(f.relative > kMaxRelativeSpacing)) return;  // NaN reach: the mesh reader's to refuse
  char message[320];
  std::snprintf(message, sizeof message,
                "the object reaches %.3g from the origin, where float world positions are %.3g "
                "apart: %.2g of its size %.3g (at most %.0e is drawn); move the scene nearer "
                "the origin",
                f.reach, f.spacing, f.relative, f.size, kMaxRelativeSpacing);
  throw InputError(scene.path.string(), "/transform/translate", message);
}

}  // namespace glint::render
