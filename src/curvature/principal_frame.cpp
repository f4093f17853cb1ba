#include "glint/curvature/principal_frame.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <glm/geometric.hpp>

#include "glint/core/finite.h"
#include "glint/curvature/line_field.h"

namespace glint::curvature {
namespace {

// A unit vector perpendicular to n, chosen by n's smallest component (deterministic).
glm::dvec3 any_perpendicular(const glm::dvec3& n) {
  const glm::dvec3 a =
      std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z)
          ? glm::dvec3(1, 0, 0)
          : (std::abs(n.y) <= std::abs(n.z) ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
  return glm::normalize(glm::cross(n, a));
}

double smoothstep(double lo, double hi, double x) {
  if (!(hi > lo)) return x >= hi ? 1.0 : 0.0;
  const double t = std::clamp((x - lo) / (hi - lo), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

glm::dvec3 safe_unit(const glm::dvec3& v, const glm::dvec3& fallback) {
  const double len = glm::length(v);
  return len > 0 && std::isfinite(len) ? v / len : fallback;
}

// The normal eigenvalue counts as tied with another below kGapLow of the largest eigenvalue
// and as separated above kGapHigh (the normal eigenvalue is ~0, the others are curvatures, so
// this is "the smaller principal curvature is below 10-30 % of the larger").
constexpr double kGapLow = 0.1, kGapHigh = 0.3;

}  // namespace

glm::dvec3 fallback_direction(const glm::dvec3& normal, const glm::dvec3& reference) {
  const glm::dvec3 ref = safe_unit(reference, glm::dvec3(0, 1, 0));
  const glm::dvec3 f = ref - glm::dot(ref, normal) * normal;
  // Away from the two points where the normal is parallel to the reference, f is continuous.
  // A continuous tangent field on a closed surface must vanish somewhere (hairy ball), so the
  // singular points cannot be removed; with the camera's up as reference they lie on the
  // silhouette, where no highlight is seen. There a second axis, perpendicular to the
  // reference, decides.
  if (glm::length(f) > 1e-9) return glm::normalize(f);
  const glm::dvec3 g = any_perpendicular(ref);
  return safe_unit(g - glm::dot(g, normal) * normal, any_perpendicular(normal));
}

PrincipalFrame principal_frame(const std::array<double, 9>& tensor, const glm::dvec3& vertex_normal,
                               const FrameOptions& options) {
  PrincipalFrame out;
  glm::dvec3 N = all_finite(vertex_normal) ? safe_unit(vertex_normal, glm::dvec3(0, 0, 1))
                                           : glm::dvec3(0, 0, 1);
  double scale = 0;
  for (double t : tensor) {
    if (!std::isfinite(t)) out.finite = false;
    scale = std::max(scale, std::abs(t));
  }
  glm::dvec3 n = N;
  double kappa_a = 0, kappa_b = 0;  // tangent eigenvalues, a >= b
  glm::dvec3 a(0);
  if (out.finite && scale > 0) {
    // Scale first so the solver works on entries of order 1 whatever the mesh's units.
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = 0.5 * (tensor[3 * i + j] + tensor[3 * j + i]) / scale;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    if (options.solver == EigenSolver::kDirect)
      solver.computeDirect(m);
    else
      solver.compute(m);
    if (solver.info() == Eigen::Success) {
      const Eigen::Vector3d lambda = solver.eigenvalues();
      glm::dvec3 v[3];
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d e = solver.eigenvectors().col(i);
        v[i] = glm::dvec3(e(0), e(1), e(2));
      }
      int k = 0;
      for (int i = 1; i < 3; ++i)
        if (std::abs(glm::dot(v[i], N)) > std::abs(glm::dot(v[k], N))) k = i;
      // Where another eigenvalue is close to the normal's, the solver's basis of that near-
      // eigenspace is arbitrary (a plane, a cylinder's axis, the parabolic circles of a torus,
      // a cube's edge): there the vertex normal's projection into the near-eigenspace is
      // taken instead, blended smoothly by the gap relative to the largest eigenvalue, so the
      // normal is continuous in the tensor. A well-separated normal is the eigenvector itself.
      const double lambda_scale =
          std::max({std::abs(lambda(0)), std::abs(lambda(1)), std::abs(lambda(2))});
      glm::dvec3 span_n = v[k] * glm::dot(v[k], N);
      for (int i = 0; i < 3; ++i) {
        if (i == k) continue;
        const double gap = std::abs(lambda(i) - lambda(k)) / lambda_scale;
        const double g = 1 - smoothstep(kGapLow, kGapHigh, gap);
        span_n += g * v[i] * glm::dot(v[i], N);
      }
      n = safe_unit(span_n, N);
      if (glm::dot(n, N) < 0) n = -n;
      // Tangent eigenpairs of T restricted to the plane of n (closed form 2x2).
      const glm::dvec3 u = any_perpendicular(n), w = glm::cross(n, u);
      auto quad = [&](const glm::dvec3& x, const glm::dvec3& y) {
        const Eigen::Vector3d ex(x.x, x.y, x.z), ey(y.x, y.y, y.z);
        return ex.dot(m * ey);
      };
      const double tuu = quad(u, u), tuw = quad(u, w), tww = quad(w, w);
      const double mean = 0.5 * (tuu + tww), half = 0.5 * (tuu - tww);
      const double radius = std::hypot(half, tuw);
      const double theta = 0.5 * std::atan2(tuw, half);
      a = std::cos(theta) * u + std::sin(theta) * w;
      kappa_a = (mean + radius) * scale;
      kappa_b = (mean - radius) * scale;
    } else {
      out.finite = false;
    }
  }
  out.normal = n;
  const glm::dvec3 f = fallback_direction(n, options.fallback_reference);
  if (!out.finite) {
    out.e_max = f;
    out.e_min = glm::cross(n, f);
    return out;
  }
  // The swap rule (docs/method.md §1): the tensor's eigenvalue of a tangent direction is the
  // curvature across it.
  out.kappa_max = kappa_a;
  out.kappa_min = kappa_b;
  const glm::dvec3 e_curv = scale > 0 ? glm::cross(n, a) : f;
  const double flat = options.flat_scale / options.radius;
  const double q = (kappa_a - kappa_b) / (0.5 * (std::abs(kappa_a) + std::abs(kappa_b)) + flat);
  out.anisotropy_weight = scale > 0 ? smoothstep(options.umbilic_low, options.umbilic_high, q) : 0;
  const double wgt = out.anisotropy_weight;
  // e_curv aligned with f, so the blend never passes through zero: |sum| >= 1/sqrt(2).
  const glm::dvec3 blend = wgt * align_direction(e_curv, f) + (1 - wgt) * f;
  glm::dvec3 e_max = blend - glm::dot(blend, n) * n;
  e_max = safe_unit(e_max, f);
  out.e_max = e_max;
  out.e_min = glm::cross(n, e_max);
  return out;
}

}  // namespace glint::curvature
