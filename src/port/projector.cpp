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

}  // namespace

glm::dmat4 projector_clip_from_object(const glint::highlight::SpecularPoint& point,
                                      const glint::highlight::ProjectorParams& params) {
  using glint::highlight::UpAxis;
  // e_min is not read: up = axis x right keeps the frame orthonormal (it is e_min up to
  // rounding).
#ifdef GLINT_PORT_FAULT_SWAP_FRAME
  const glm::dvec3 e_max = point.e_min;  // fault: the principal directions swapped
#else
  const glm::dvec3 e_max = point.e_max;
#endif
  const double kappa_max = point.kappa_max, kappa_min = point.kappa_min;
  const glm::dvec3 axis = point.normal;
  const double along_max =
      half_size(params.threshold, kappa_max, params.radius_bound, params.scale_max);
  const double along_min =
      half_size(params.threshold, kappa_min, params.radius_bound, params.scale_min);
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
  const double half_depth = params.depth_scale * std::max(half_right, half_up);
  const glm::dvec3 centre =
      point.position + params.translate_right * half_right * r + params.translate_up * half_up * u;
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

}  // namespace glint::port
