// port::make_projector and port::clip_from_object, the port's own eqs. 7-9, against glint's
// highlight::make_projector and projector_clip_from_object: two derivations of the same
// projector, over the paper's controls.
#include <doctest/doctest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "glint/highlight/projector.h"
#include "glint/port/projector.h"

using namespace glint;

namespace {

highlight::SpecularPoint point_at(double angle) {
  highlight::SpecularPoint p;
  p.position = {0.3, -0.2, 1.1};
  p.normal = glm::normalize(glm::dvec3(std::sin(angle), 0.4, std::cos(angle)));
  const glm::dvec3 t = glm::normalize(glm::cross(p.normal, glm::dvec3(0.2, 1, 0.1)));
  p.e_max = t;
  p.e_min = glm::cross(p.normal, t);
  p.kappa_max = 2.5;
  p.kappa_min = 0.4;
  return p;
}

double distance(const glm::dmat4& a, const glm::dmat4& b) {
  double d = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}

}  // namespace

TEST_CASE("port projector: eqs. 7-9 re-derived agree with glint's, every control") {
  int cases = 0;
  for (highlight::UpAxis up : {highlight::UpAxis::kEMin, highlight::UpAxis::kEMax})
    for (double rotation : {0.0, 0.7, -2.1})
      for (double translate : {0.0, 0.5})
        for (double angle : {0.1, 1.3}) {
          highlight::ProjectorParams params;
          params.threshold = 0.8;
          params.radius_bound = 1.5;
          params.up = up;
          params.rotation = rotation;
          params.translate_right = translate;
          params.translate_up = -translate;
          params.scale_max = 1.3;
          params.scale_min = 0.7;
          params.depth_scale = 2.0;
          const highlight::SpecularPoint p = point_at(angle);
          const highlight::Projector ours = port::make_projector(p, params);
          const highlight::Projector glints = highlight::make_projector(p, params);
          CHECK(glm::distance(ours.centre, glints.centre) < 1e-12);
          CHECK(glm::distance(ours.right, glints.right) < 1e-12);
          CHECK(glm::distance(ours.up, glints.up) < 1e-12);
          CHECK(glm::distance(ours.axis, glints.axis) < 1e-12);
          CHECK(ours.half_right == doctest::Approx(glints.half_right).epsilon(1e-12));
          CHECK(ours.half_up == doctest::Approx(glints.half_up).epsilon(1e-12));
          CHECK(ours.half_depth == doctest::Approx(glints.half_depth).epsilon(1e-12));
          CHECK(distance(port::clip_from_object(ours),
                         highlight::projector_clip_from_object(glints)) < 1e-9);
          ++cases;
        }
  CHECK(cases == 24);
}

TEST_CASE("port projector: the box's faces in clip space, the texture's top row at +up") {
  highlight::ProjectorParams params;
  const highlight::SpecularPoint p = point_at(0.4);
  const highlight::Projector pr = port::make_projector(p, params);
  const glm::dmat4 m = port::clip_from_object(pr);
  const auto clip = [&](const glm::dvec3& x) { return glm::dvec3(m * glm::dvec4(x, 1.0)); };
  const glm::dvec3 c = clip(pr.centre + pr.half_right * pr.right + pr.half_up * pr.up);
  CHECK(c.x == doctest::Approx(1.0));
  CHECK(c.y == doctest::Approx(1.0));  // eq. 9: v = 0.5 - 0.5 y = 0, the top row
  CHECK(clip(pr.centre + pr.half_depth * pr.axis).z == doctest::Approx(0.0));  // near face
  CHECK(clip(pr.centre - pr.half_depth * pr.axis).z == doctest::Approx(1.0));
  // Eq. 8: sqrt(1 - s_t^2) / kappa, the curvature radius under the bound.
  CHECK(pr.half_right == doctest::Approx(std::sqrt(1 - 0.81) / 2.5));
}
