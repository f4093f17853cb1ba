// src/port/projector.cpp -- eqs. 7-9's projector from the point's data (see the header).
#include "glint/port/projector.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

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
// radius from p along the ray), by Nelder-Mead over (ln A, ln B): start at the moments'
// ellipse with steps of 0.1, at most 40 steps, stop when the three values agree to 1e-7, keep
// the start unless a vertex beats it. The arithmetic follows the definition's order, so that
// a port lands on glint's simplex step for step.
double negative_iou(int rays, const double* r, double uc, double vc, double log_a, double log_b) {
  constexpr double kPi = 3.14159265358979323846;
  const double ia = std::exp(-2 * log_a), ib = std::exp(-2 * log_b);
  const double c0 = uc * uc * ia + vc * vc * ib - 1;
  if (!(c0 < 0)) return 1.0;  // p outside the ellipse: worse than any IoU
  double inter = 0, uni = 0;
  for (int k = 0; k < rays; ++k) {
    const double theta = 2.0 * kPi * k / rays, c = std::cos(theta), n = std::sin(theta);
    const double qa = c * c * ia + n * n * ib, qb = c * uc * ia + n * vc * ib;
    const double rho = (qb + std::sqrt(qb * qb - qa * c0)) / qa;
    inter += std::min(r[k], rho) * std::min(r[k], rho);
    uni += std::max(r[k], rho) * std::max(r[k], rho);
  }
  return uni > 0 ? -inter / uni : 1.0;
}

void polish(int rays, const double* r, double uc, double vc, double* a, double* b) {
  struct Vertex {
    double x, y, f;
  };
  auto at = [&](double x, double y) { return Vertex{x, y, negative_iou(rays, r, uc, vc, x, y)}; };
  Vertex v[3] = {at(std::log(*a), std::log(*b)), at(std::log(*a) + 0.1, std::log(*b)),
                 at(std::log(*a), std::log(*b) + 0.1)};
  const double start = v[0].f;
  for (int step = 0; step < 40; ++step) {
    if (v[1].f < v[0].f) std::swap(v[0], v[1]);
    if (v[2].f < v[1].f) std::swap(v[1], v[2]);
    if (v[1].f < v[0].f) std::swap(v[0], v[1]);
    if (v[2].f - v[0].f <= 1e-7) break;
    const double mx = 0.5 * (v[0].x + v[1].x), my = 0.5 * (v[0].y + v[1].y);
    const Vertex reflected = at(2 * mx - v[2].x, 2 * my - v[2].y);
    if (reflected.f < v[0].f) {
      const Vertex expanded = at(3 * mx - 2 * v[2].x, 3 * my - 2 * v[2].y);
      v[2] = expanded.f < reflected.f ? expanded : reflected;
    } else if (reflected.f < v[1].f) {
      v[2] = reflected;
    } else {
      const Vertex contracted = at(0.5 * (mx + v[2].x), 0.5 * (my + v[2].y));
      if (contracted.f < v[2].f) {
        v[2] = contracted;
      } else {
        v[1] = at(0.5 * (v[0].x + v[1].x), 0.5 * (v[0].y + v[1].y));
        v[2] = at(0.5 * (v[0].x + v[2].x), 0.5 * (v[0].y + v[2].y));
      }
    }
  }
  int best = 0;
  for (int i = 1; i < 3; ++i)
    if (v[i].f < v[best].f) best = i;
  if (v[best].f < start) {
    *a = std::exp(v[best].x);
    *b = std::exp(v[best].y);
  }
}

// The traced footprint's ellipse from its rays' extents (docs/porting.md, "The traced
// footprint", step 4, re-derived): the rays' directions from eq. 8's semi-axes a0, b0 at
// scale 1, the moments of the star-shaped region by the trapezoid rule in the coordinates
// (u / a0, v / b0), the ellipse of the same centroid and variances, its semi-axes polished
// (above); the scale controls divide offsets and semi-axes. False where that makes no ellipse
// (then eq. 8, as glint does).
struct Ellipse {
  double offset_max = 0, offset_min = 0, half_max = 0, half_min = 0;
};
bool traced_ellipse(const highlight::SpecularPoint& point, const highlight::ProjectorParams& params,
                    const highlight::FootprintTrace& trace, Ellipse* e) {
  const double a0 = half_size(params.threshold, point.kappa_max, params.radius_bound, 1.0);
  const double b0 = half_size(params.threshold, point.kappa_min, params.radius_bound, 1.0);
  constexpr double kPi = 3.14159265358979323846;
  double r[highlight::kMaxFootprintRays] = {};
  double area = 0, mu = 0, mv = 0, muu = 0, mvv = 0;
  for (int k = 0; k < trace.rays; ++k) {
    const double theta = 2.0 * kPi * k / trace.rays, c = std::cos(theta), n = std::sin(theta);
    r[k] = trace.extent[size_t(k)] / std::hypot(a0 * c, b0 * n);
    const double r2 = r[k] * r[k];
    area += 0.5 * r2;
    mu += r2 * r[k] / 3 * c;
    mv += r2 * r[k] / 3 * n;
    muu += r2 * r2 / 4 * c * c;
    mvv += r2 * r2 / 4 * n * n;
  }
  if (!(area > 0)) return false;
  const double uc = mu / area, vc = mv / area;
  double a = 2 * std::sqrt(std::max(0.0, muu / area - uc * uc));
  double b = 2 * std::sqrt(std::max(0.0, mvv / area - vc * vc));
  if (a > 0 && b > 0) polish(trace.rays, r, uc, vc, &a, &b);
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
  if (off_centre) {
    along_max = traced.half_max;
    along_min = traced.half_min;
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
