#include "ball_geometry.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace glint::curvature::detail {
namespace {

// Parameters t0 <= t1 where |a + t d|^2 = rho^2; false when the line misses the circle/sphere.
template <class V>
bool line_sphere(const V& a, const V& d, double rho, double* t0, double* t1) {
  const double A = glm::dot(d, d);
  if (!(A > 0)) return false;
  const double B = glm::dot(a, d), C = glm::dot(a, a) - rho * rho;
  const double disc = B * B - A * C;
  if (disc <= 0) return false;
  const double s = std::sqrt(disc);
  // Numerically stable pair of roots.
  const double q = B >= 0 ? -(B + s) : -(B - s);
  double r0 = q / A, r1 = q != 0 ? C / q : -r0;
  if (r0 > r1) std::swap(r0, r1);
  *t0 = r0;
  *t1 = r1;
  return true;
}

double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// Signed area of (origin, a, b) intersected with the disk of radius rho at the origin.
double wedge_area_in_disk(const glm::dvec2& a, const glm::dvec2& b, double rho) {
  const glm::dvec2 d = b - a;
  double ts[4] = {0, 0, 0, 1};
  int count = 1;
  double t0, t1;
  if (line_sphere(a, d, rho, &t0, &t1)) {
    if (t0 > 0 && t0 < 1) ts[count++] = t0;
    if (t1 > 0 && t1 < 1) ts[count++] = t1;
  }
  ts[count++] = 1;
  double area = 0;
  for (int i = 0; i + 1 < count; ++i) {
    const glm::dvec2 p = a + ts[i] * d, q = a + ts[i + 1] * d;
    const glm::dvec2 mid = 0.5 * (p + q);
    if (glm::dot(mid, mid) <= rho * rho)
      area += 0.5 * cross2(p, q);  // the piece is inside: a plain triangle
    else
      area += 0.5 * rho * rho * std::atan2(cross2(p, q), glm::dot(p, q));  // a sector
  }
  return area;
}

}  // namespace

double segment_length_in_ball(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& center,
                              double radius) {
  const glm::dvec3 d = p1 - p0;
  double t0, t1;
  if (!line_sphere(p0 - center, d, radius, &t0, &t1)) return 0;
  const double lo = std::max(0.0, t0), hi = std::min(1.0, t1);
  return hi > lo ? (hi - lo) * glm::length(d) : 0;
}

bool triangle_meets_ball(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                         const glm::dvec3& center, double radius) {
  const double r2 = radius * radius;
  for (const glm::dvec3* p : {&p0, &p1, &p2})
    if (glm::dot(*p - center, *p - center) < r2) return true;
  if (segment_length_in_ball(p0, p1, center, radius) > 0 ||
      segment_length_in_ball(p1, p2, center, radius) > 0 ||
      segment_length_in_ball(p2, p0, center, radius) > 0)
    return true;
  const glm::dvec3 c = glm::cross(p1 - p0, p2 - p0);
  const double len = glm::length(c);
  if (!(len > 0)) return false;
  const glm::dvec3 n = c / len;
  const double h = glm::dot(center - p0, n);
  if (std::abs(h) >= radius) return false;
  const glm::dvec3 foot = center - h * n;
  // Inside when the foot is on the inner side of all three edges.
  return glm::dot(glm::cross(p1 - p0, foot - p0), n) > 0 &&
         glm::dot(glm::cross(p2 - p1, foot - p1), n) > 0 &&
         glm::dot(glm::cross(p0 - p2, foot - p2), n) > 0;
}

double triangle_area_in_ball(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                             const glm::dvec3& center, double radius) {
  if (!triangle_meets_ball(p0, p1, p2, center, radius)) return 0;
  const glm::dvec3 c = glm::cross(p1 - p0, p2 - p0);
  const double len = glm::length(c);
  if (!(len > 0)) return 0;
  const glm::dvec3 n = c / len;
  const double h = glm::dot(center - p0, n);
  if (std::abs(h) >= radius) return 0;
  const double rho = std::sqrt((radius - h) * (radius + h));
  const glm::dvec3 foot = center - h * n;
  const glm::dvec3 u = glm::normalize(p1 - p0), w = glm::cross(n, u);
  auto to2 = [&](const glm::dvec3& p) {
    const glm::dvec3 q = p - foot;
    return glm::dvec2(glm::dot(q, u), glm::dot(q, w));
  };
  const glm::dvec2 a = to2(p0), b = to2(p1), e = to2(p2);
  const double area =
      wedge_area_in_disk(a, b, rho) + wedge_area_in_disk(b, e, rho) + wedge_area_in_disk(e, a, rho);
  return std::clamp(std::abs(area), 0.0, 0.5 * len);
}

}  // namespace glint::curvature::detail
