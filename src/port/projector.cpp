// src/port/projector.cpp -- eqs. 7-9's projector from the point's data (see the header).
#include "glint/port/projector.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "glint/core/nelder_mead.h"

namespace glint::port {
namespace {

// Eq. 8: the half-width of the thresholded region N.H >= s_t on a sphere of radius rho is
// rho sin(acos s_t) = rho sqrt(1 - s_t^2); rho = min(1/|kappa|, r) keeps it finite.
double half_size(double s_t, double kappa, double r, double scale) {
  const double rho = std::abs(kappa) > 0 ? std::min(1.0 / std::abs(kappa), r) : r;
#ifdef GLINT_PORT_FAULT_HALF_WIDTH
  return (1.0 - s_t) * rho / scale;
#else
  return std::sqrt(std::max(0.0, 1.0 - s_t * s_t)) * rho / scale;
#endif
}

// The polish of the traced ellipse's semi-axes (docs/porting.md, "The traced footprint", step
// 4): in the scaled coordinates, with the centre held at the centroid (uc, vc), the semi-axes
// (A, B) of the largest IoU between the ellipse and the rays' star-shaped region, both taken
// ray by ray around p (sum of min(r, rho)^2 over sum of max(r, rho)^2, rho the ellipse's
// radius from p along the ray), by core's Nelder-Mead over (ln A, ln B): start at the moments'
// ellipse with steps of 0.1, at most 40 steps, stop when the three values agree to 1e-7, keep
// the start unless a vertex beats it. The arithmetic follows the definition's order, so that
// a port lands on glint's simplex step for step. c, n: each ray's cos and sin theta.
double negative_iou(int rays, const double* r, const double* c, const double* n, double uc,
                    double vc, double log_a, double log_b) {
  const double ia = std::exp(-2 * log_a), ib = std::exp(-2 * log_b);
  const double c0 = uc * uc * ia + vc * vc * ib - 1;
  if (!(c0 < 0)) return 1.0;  // p outside the ellipse: worse than any IoU
  double inter = 0, uni = 0;
  for (int k = 0; k < rays; ++k) {
    const double qa = c[k] * c[k] * ia + n[k] * n[k] * ib, qb = c[k] * uc * ia + n[k] * vc * ib;
    const double rho = (qb + std::sqrt(qb * qb - qa * c0)) / qa;
    inter += std::min(r[k], rho) * std::min(r[k], rho);
    uni += std::max(r[k], rho) * std::max(r[k], rho);
  }
  return uni > 0 ? -inter / uni : 1.0;
}

// The traced footprint's ellipse from its rays' extents (docs/porting.md, "The traced
// footprint", step 4, re-derived): the rays' directions from eq. 8's semi-axes a0, b0 at
// scale 1, the moments of the star-shaped region by the trapezoid rule in the coordinates
// (u / a0, v / b0), the ellipse of the same centroid and variances, its semi-axes polished
// (above); the scale controls divide offsets and semi-axes. False where that makes no ellipse
// (then the empty box, half-sizes 0 at p, which draws nothing, as glint's).
struct Ellipse {
  double offset_max = 0, offset_min = 0, half_max = 0, half_min = 0;
};
bool traced_ellipse(const highlight::SpecularPoint& point, const highlight::ProjectorParams& params,
                    const highlight::FootprintTrace& trace, Ellipse* e) {
  const double a0 = half_size(params.threshold, point.kappa_max, params.radius_bound, 1.0);
  const double b0 = half_size(params.threshold, point.kappa_min, params.radius_bound, 1.0);
  constexpr double kPi = 3.14159265358979323846;
  double r[highlight::kMaxFootprintRays] = {}, c[highlight::kMaxFootprintRays] = {},
         n[highlight::kMaxFootprintRays] = {};
  double area = 0, mu = 0, mv = 0, muu = 0, mvv = 0;
  for (int k = 0; k < trace.rays; ++k) {
    const double theta = 2.0 * kPi * k / trace.rays;
    c[k] = std::cos(theta);
    n[k] = std::sin(theta);
    r[k] = trace.extent[size_t(k)] / std::hypot(a0 * c[k], b0 * n[k]);
    const double r2 = r[k] * r[k];
    area += 0.5 * r2;
    mu += r2 * r[k] / 3 * c[k];
    mv += r2 * r[k] / 3 * n[k];
    muu += r2 * r2 / 4 * c[k] * c[k];
    mvv += r2 * r2 / 4 * n[k] * n[k];
  }
  if (!(area > 0)) return false;
  const double uc = mu / area, vc = mv / area;
  double a = 2 * std::sqrt(std::max(0.0, muu / area - uc * uc));
  double b = 2 * std::sqrt(std::max(0.0, mvv / area - vc * vc));
  if (a > 0 && b > 0) {
    const NelderMeadResult best = nelder_mead_2d(
        [&](double x, double y) { return negative_iou(trace.rays, r, c, n, uc, vc, x, y); },
        std::log(a), std::log(b), {.step = 0.1, .max_steps = 40, .tolerance = 1e-7});
    if (best.improved()) {
      a = std::exp(best.x);
      b = std::exp(best.y);
    }
  }
  const double half_max = a0 * a, half_min = b0 * b;
  if (!(std::isfinite(a0 * uc + b0 * vc + half_max + half_min) &&
        std::min(half_max, half_min) >= 1e-3 * std::max(half_max, half_min)))
    return false;
  *e = {a0 * uc / params.scale_max, b0 * vc / params.scale_min, half_max / params.scale_max,
        half_min / params.scale_min};
  return true;
}

}  // namespace

highlight::Projector make_projector(const highlight::SpecularPoint& point,
                                    const highlight::ProjectorParams& params,
                                    const highlight::FootprintTrace& trace) {
  using highlight::UpAxis;
#ifdef GLINT_PORT_FAULT_SWAP_FRAME
  const glm::dvec3 e_max = point.e_min;  // fault: the principal directions swapped
#else
  const glm::dvec3 e_max = point.e_max;
#endif
  const glm::dvec3 axis = point.normal;
  double along_max =
      half_size(params.threshold, point.kappa_max, params.radius_bound, params.scale_max);
  double along_min =
      half_size(params.threshold, point.kappa_min, params.radius_bound, params.scale_min);
  // The traced footprint: its ellipse may be off-centre.
  Ellipse traced;
  const bool off_centre = trace.rays > 0 && traced_ellipse(point, params, trace, &traced);
  if (trace.rays > 0) {
    along_max = off_centre ? traced.half_max : 0.0;
    along_min = off_centre ? traced.half_min : 0.0;
  }
  highlight::Projector p;
  glm::dvec3 right;
  switch (params.up) {
    case UpAxis::kEMin:
      right = e_max;
      p.half_right = along_max;
      p.half_up = along_min;
      break;
    case UpAxis::kEMax:
      right = glm::cross(e_max, axis);  // up = e_max, right x up = axis
      p.half_right = along_min;
      p.half_up = along_max;
      break;
  }
  right = glm::normalize(right - glm::dot(right, axis) * axis);
  const glm::dvec3 up = glm::cross(axis, right);
  // The footprint's centre: p, or p moved by the traced ellipse's offset along e_max (right or
  // up, whichever the up choice made it) and axis x e_max.
  const glm::dvec3 along_e_max = params.up == UpAxis::kEMin ? right : up;
  const glm::dvec3 base = off_centre ? point.position + traced.offset_max * along_e_max +
                                           traced.offset_min * glm::cross(axis, along_e_max)
                                     : point.position;
  const double offset = off_centre ? std::hypot(traced.offset_max, traced.offset_min) : 0.0;
  // Section 3.4's controls: rotation about the axis, then translation in half-sizes.
#ifdef GLINT_PORT_FAULT_ROTATION_SIGN
  const double c = std::cos(params.rotation), s = -std::sin(params.rotation);  // fault
#else
  const double c = std::cos(params.rotation), s = std::sin(params.rotation);
#endif
  p.point = point.position;
  p.right = c * right + s * up;
  p.up = -s * right + c * up;
  p.axis = axis;
  p.half_depth = params.depth_scale * (std::max(p.half_right, p.half_up) + offset);
  p.centre = base + params.translate_right * p.half_right * p.right +
             params.translate_up * p.half_up * p.up;
  return p;
}

glm::dmat4 clip_from_object(const highlight::Projector& p) {
  // Eq. 7's view (rows right, up, axis about the centre) and the orthographic box in one:
  // clip_k = s_k . (x - c) + o_k, with s = right / half_right, up / half_up,
  // -axis / (2 half_depth) and o = (0, 0, 0.5), so that z = 0 at the near face.
  const glm::dvec3 s[3] = {p.right / p.half_right, p.up / p.half_up,
                           p.axis * (-0.5 / p.half_depth)};
  const double o[3] = {0.0, 0.0, 0.5};
  glm::dmat4 m(0.0);
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 3; ++j) m[j][k] = s[k][j];
    m[3][k] = o[k] - glm::dot(s[k], p.centre);
  }
  m[3][3] = 1.0;
  return m;
}

}  // namespace glint::port
