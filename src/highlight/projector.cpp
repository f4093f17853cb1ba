// The projector's frame, size, controls and matrices (method.md §3-§6).
#include "glint/highlight/projector.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "glint/core/error.h"

namespace glint::highlight {

void validate_projector_params(const ProjectorParams& p, const std::string& file,
                               const std::string& place) {
  auto bad = [&](const char* field, const std::string& what) {
    throw InputError(file, place + "/" + field, what);
  };
  if (!(p.threshold >= 0.0 && p.threshold < 1.0)) bad("threshold", "must be in [0, 1)");
  if (!(p.radius_bound > 0.0) || !std::isfinite(p.radius_bound))
    bad("radius_bound", "must be a positive length");
  if (!std::isfinite(p.rotation)) bad("rotation", "must be finite");
  if (!std::isfinite(p.translate_right)) bad("translate_right", "must be finite");
  if (!std::isfinite(p.translate_up)) bad("translate_up", "must be finite");
  if (!(p.scale_max > 0.0) || !std::isfinite(p.scale_max)) bad("scale_max", "must be positive");
  if (!(p.scale_min > 0.0) || !std::isfinite(p.scale_min)) bad("scale_min", "must be positive");
  if (!(p.depth_scale > 0.0) || !std::isfinite(p.depth_scale))
    bad("depth_scale", "must be positive");
  if (p.footprint_rays < 4 || p.footprint_rays > kMaxFootprintRays || p.footprint_rays % 4 != 0)
    bad("footprint_rays",
        "must be a multiple of 4 in [4, " + std::to_string(kMaxFootprintRays) + "]");
}

namespace {

// sqrt(1 - s_t^2) * min(1/|kappa|, r) / scale; 1/|0| is taken as +inf.
double half_size(double threshold, double kappa, double radius_bound, double scale) {
  const double rho =
      std::abs(kappa) > 0 ? std::min(1.0 / std::abs(kappa), radius_bound) : radius_bound;
  return std::sqrt(std::max(0.0, 1.0 - threshold * threshold)) * rho / scale;
}

}  // namespace

Footprint paper_footprint(const SpecularPoint& point, const ProjectorParams& params) {
  Footprint f;
  f.half_max = half_size(params.threshold, point.kappa_max, params.radius_bound, params.scale_max);
  f.half_min = half_size(params.threshold, point.kappa_min, params.radius_bound, params.scale_min);
  return f;
}

Projector make_projector(const SpecularPoint& point, const ProjectorParams& params) {
  return make_projector(point, params, paper_footprint(point, params));
}

Projector make_projector(const SpecularPoint& point, const ProjectorParams& params,
                         const Footprint& footprint) {
  Projector pr;
  pr.point = point.position;
  pr.axis = point.normal;
  glm::dvec3 right, up;
  if (params.up == UpAxis::kEMin) {
    right = point.e_max;
    up = point.e_min;
    pr.half_right = footprint.half_max;
    pr.half_up = footprint.half_min;
  } else {
    up = point.e_max;
    right = glm::cross(up, point.normal);  // right x up = axis
    pr.half_right = footprint.half_min;
    pr.half_up = footprint.half_max;
  }
  // Re-orthonormalise (the point's frame is unit to rounding; keep the matrices exact-ish).
  right = glm::normalize(right - glm::dot(right, pr.axis) * pr.axis);
  up = glm::cross(pr.axis, right);
  // The footprint's centre. The paper's has no offset, and adding zero vectors would still
  // change a -0.0 to 0.0 in the dump: p stays p there.
  glm::dvec3 base = pr.point;
  double offset = 0;
  if (footprint.offset_max != 0 || footprint.offset_min != 0) {
    const glm::dvec3 e_max = params.up == UpAxis::kEMin ? right : up;
    const glm::dvec3 e_min = glm::cross(pr.axis, e_max);
    base += footprint.offset_max * e_max + footprint.offset_min * e_min;
    offset = std::hypot(footprint.offset_max, footprint.offset_min);
  }
  const double c = std::cos(params.rotation), s = std::sin(params.rotation);
  pr.right = c * right + s * up;
  pr.up = -s * right + c * up;
  pr.half_depth = params.depth_scale * std::max(pr.half_right, pr.half_up);
  if (offset != 0)
    pr.half_depth = params.depth_scale * (std::max(pr.half_right, pr.half_up) + offset);
  pr.centre = base + params.translate_right * pr.half_right * pr.right +
              params.translate_up * pr.half_up * pr.up;
  return pr;
}

glm::dmat4 projector_view(const Projector& p) {
  glm::dmat4 m(1.0);
  const glm::dvec3 rows[3] = {p.right, p.up, p.axis};
  for (int r = 0; r < 3; ++r) {
    m[0][r] = rows[r].x;
    m[1][r] = rows[r].y;
    m[2][r] = rows[r].z;
    m[3][r] = -glm::dot(rows[r], p.centre);
  }
  return m;
}

glm::dmat4 projector_projection(const Projector& p) {
  glm::dmat4 m(0.0);
  m[0][0] = 1.0 / p.half_right;
  m[1][1] = 1.0 / p.half_up;
  // z_clip = 0.5 - z / (2 half_depth): near face (+half_depth) at 0, far face at 1.
  m[2][2] = -0.5 / p.half_depth;
  m[3][2] = 0.5;
  m[3][3] = 1.0;
  return m;
}

glm::dmat4 projector_clip_from_object(const Projector& p) {
  return projector_projection(p) * projector_view(p);
}

glm::dvec2 projector_texcoord(const glm::dmat4& clip_from_object, const glm::dvec3& x) {
  const glm::dvec4 q = clip_from_object * glm::dvec4(x, 1.0);
  return {0.5 + 0.5 * q.x / q.w, 0.5 - 0.5 * q.y / q.w};
}

}  // namespace glint::highlight
