// glint_gl/port_projector.cpp -- eqs. 7-9's projector from the point's data (see the header).
#include "glint_gl/port_projector.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace glint_gl {
namespace {

// Eq. 8: the half-width of the thresholded region N.H >= s_t on a sphere of radius rho is
// rho sin(acos s_t) = rho sqrt(1 - s_t^2); rho = min(1/|kappa|, r) keeps it finite.
double half_size(double s_t, double kappa, double r, double scale) {
  const double rho = std::abs(kappa) > 0 ? std::min(1.0 / std::abs(kappa), r) : r;
#ifdef GLINT_GL_FAULT_HALF_WIDTH
  return (1.0 - s_t) * rho / scale;
#else
  return std::sqrt(std::max(0.0, 1.0 - s_t * s_t)) * rho / scale;
#endif
}

// The traced footprint's ellipse from its rays' extents (glint/highlight/traced_footprint.h,
// step 3, re-derived): the rays' directions from eq. 8's semi-axes a0, b0 at scale 1, the
// moments of the star-shaped region by the trapezoid rule, the ellipse of the same centroid
// and variances. False where that makes no ellipse (then eq. 8, as glint does).
bool traced_ellipse(const glint::highlight::SpecularPoint& point,
                    const glint::highlight::ProjectorParams& params,
                    const glint::highlight::FootprintTrace& trace, double* offset_max,
                    double* offset_min, double* half_max, double* half_min) {
  const double a0 = half_size(params.threshold, point.kappa_max, params.radius_bound, 1.0);
  const double b0 = half_size(params.threshold, point.kappa_min, params.radius_bound, 1.0);
  double area = 0, mu = 0, mv = 0, muu = 0, mvv = 0;
  for (int k = 0; k < trace.rays; ++k) {
    const double theta = 2.0 * M_PI * k / trace.rays, c = std::cos(theta), n = std::sin(theta);
    const double r = trace.extent[size_t(k)] / std::hypot(a0 * c, b0 * n);
    area += 0.5 * r * r;
    mu += r * r * r / 3 * c;
    mv += r * r * r / 3 * n;
    muu += r * r * r * r / 4 * c * c;
    mvv += r * r * r * r / 4 * n * n;
  }
  if (!(area > 0)) return false;
  const double uc = mu / area, vc = mv / area;
  *offset_max = a0 * uc / params.scale_max;
  *offset_min = b0 * vc / params.scale_min;
  *half_max = 2 * a0 * std::sqrt(std::max(0.0, muu / area - uc * uc)) / params.scale_max;
  *half_min = 2 * b0 * std::sqrt(std::max(0.0, mvv / area - vc * vc)) / params.scale_min;
  const double lo = std::min(*half_max * params.scale_max, *half_min * params.scale_min),
               hi = std::max(*half_max * params.scale_max, *half_min * params.scale_min);
  return std::isfinite(*offset_max + *offset_min + *half_max + *half_min) && lo >= 1e-3 * hi;
}

}  // namespace

glm::dmat4 projector_clip_from_object(const glint::highlight::SpecularPoint& point,
                                      const glint::highlight::ProjectorParams& params,
                                      const glint::highlight::FootprintTrace& trace) {
  using glint::highlight::UpAxis;
  // e_min is not read: up = axis x right keeps the frame orthonormal (it is e_min up to
  // rounding).
#ifdef GLINT_GL_FAULT_SWAP_FRAME
  const glm::dvec3 e_max = point.e_min;  // fault: the principal directions swapped
#else
  const glm::dvec3 e_max = point.e_max;
#endif
  const double kappa_max = point.kappa_max, kappa_min = point.kappa_min;
  const glm::dvec3 axis = point.normal;
  double along_max = half_size(params.threshold, kappa_max, params.radius_bound, params.scale_max);
  double along_min = half_size(params.threshold, kappa_min, params.radius_bound, params.scale_min);
  // The traced footprint: its ellipse may be off-centre (glint/highlight/projector.h).
  double offset_max = 0, offset_min = 0, om, on, hm, hn;
  if (trace.rays > 0 && traced_ellipse(point, params, trace, &om, &on, &hm, &hn)) {
    offset_max = om;
    offset_min = on;
    along_max = hm;
    along_min = hn;
  }
  glm::dvec3 right, up;
  double half_right, half_up;
  if (params.up == UpAxis::kEMin) {
    right = e_max;
    half_right = along_max;
    half_up = along_min;
  } else {
    right = glm::cross(e_max, axis);  // up = e_max, right x up = axis
    half_right = along_min;
    half_up = along_max;
  }
  right = glm::normalize(right - glm::dot(right, axis) * axis);
  up = glm::cross(axis, right);
  // Section 3.4's controls: rotation about the axis, then translation in half-sizes.
  const double c = std::cos(params.rotation), s = std::sin(params.rotation);
  const glm::dvec3 r = c * right + s * up, u = -s * right + c * up;
  const glm::dvec3 along_e_max = params.up == UpAxis::kEMin ? right : up;
  const glm::dvec3 base =
      point.position + offset_max * along_e_max + offset_min * glm::cross(axis, along_e_max);
  const double half_depth =
      params.depth_scale * (std::max(half_right, half_up) + std::hypot(offset_max, offset_min));
  const glm::dvec3 centre =
      base + params.translate_right * half_right * r + params.translate_up * half_up * u;
  // Eq. 7: view (rows r, u, axis about the centre); eq. 9's projection: orthographic box.
  glm::dmat4 view(1.0);
  const glm::dvec3 rows[3] = {r, u, axis};
  for (int k = 0; k < 3; ++k) {
    view[0][k] = rows[k].x;
    view[1][k] = rows[k].y;
    view[2][k] = rows[k].z;
    view[3][k] = -glm::dot(rows[k], centre);
  }
  glm::dmat4 projection(0.0);
  projection[0][0] = 1.0 / half_right;
  projection[1][1] = 1.0 / half_up;
  projection[2][2] = -0.5 / half_depth;
  projection[3][2] = 0.5;
  projection[3][3] = 1.0;
  return projection * view;
}

}  // namespace glint_gl
