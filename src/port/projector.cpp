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

highlight::Projector make_projector(const highlight::SpecularPoint& point,
                                    const highlight::ProjectorParams& params) {
  using highlight::UpAxis;
#ifdef GLINT_PORT_FAULT_SWAP_FRAME
  const glm::dvec3 e_max = point.e_min;  // fault: the principal directions swapped
#else
  const glm::dvec3 e_max = point.e_max;
#endif
  const glm::dvec3 axis = point.normal;
  const double along_max =
      half_size(params.threshold, point.kappa_max, params.radius_bound, params.scale_max);
  const double along_min =
      half_size(params.threshold, point.kappa_min, params.radius_bound, params.scale_min);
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
  p.half_depth = params.depth_scale * std::max(p.half_right, p.half_up);
  p.centre = point.position + params.translate_right * p.half_right * p.right +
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
