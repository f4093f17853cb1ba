// port::make_projector and port::clip_from_object, the port's own eqs. 7-9, against glint's
// highlight::make_projector and projector_clip_from_object: two derivations of the same
// projector, over the paper's controls; and the traced footprint's ellipse (docs/porting.md,
// "The traced footprint", steps 4 and 5) from the same walks' extents.
#include <doctest/doctest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "glint/highlight/projector.h"
#include "glint/highlight/traced_footprint.h"
#include "glint/mesh/adjacency.h"
#include "glint/mesh/procedural.h"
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

// Every control of section 3.4 away from its default, the scales unequal.
highlight::ProjectorParams controls(double threshold, double radius_bound, highlight::UpAxis up,
                                    double rotation, double translate) {
  highlight::ProjectorParams params;
  params.threshold = threshold;
  params.radius_bound = radius_bound;
  params.up = up;
  params.rotation = rotation;
  params.translate_right = translate;
  params.translate_up = -translate;
  params.scale_max = 1.3;
  params.scale_min = 0.7;
  params.depth_scale = 2.0;
  return params;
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
          const highlight::ProjectorParams params = controls(0.8, 1.5, up, rotation, translate);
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

TEST_CASE("port projector: the traced footprint's ellipse from glint's walks agrees with glint's") {
  // An ellipsoid's off-centre region (the flatter side larger): glint walks the rays once, then
  // glint's projector from its fitted footprint and the port's from the extents alone.
  mesh::SurfaceParams surface;
  surface.kind = mesh::SurfaceKind::kEllipsoid;
  surface.radii = {1.3, 0.9, 0.7};
  surface.resolution_u = 64;
  surface.resolution_v = 32;
  const mesh::ProceduralMesh pm = mesh::make_procedural(surface);
  const mesh::MeshAdjacency adjacency = mesh::build_adjacency(pm.mesh);
  highlight::ObjectLight light;
  light.direction = glm::normalize(glm::dvec3(0.5, 0.6, 1.0));
  highlight::ObjectEye eye;
  eye.orthographic = true;
  eye.direction = {0, 0, 1};
  // The point: the vertex whose normal is nearest H (the walks start from any point of the
  // region; the test compares two fits of the same extents, not the point).
  const glm::dvec3 h = glm::normalize(light.direction + eye.direction);
  size_t best = 0;
  for (size_t i = 0; i < pm.mesh.normals.size(); ++i)
    if (glm::dot(pm.mesh.normals[i], h) > glm::dot(pm.mesh.normals[best], h)) best = i;
  highlight::SpecularPoint p;
  for (size_t t = 0; t < pm.mesh.triangles.size() && p.triangle < 0; ++t)
    for (int k = 0; k < 3; ++k)
      if (size_t(pm.mesh.triangles[t][size_t(k)]) == best) {
        p.triangle = int32_t(t);
        p.alpha = k == 0, p.beta = k == 1, p.gamma = k == 2;
      }
  REQUIRE(p.triangle >= 0);
  p.position = pm.mesh.positions[best];
  p.normal = pm.mesh.normals[best];
  p.e_max = glm::normalize(glm::cross(p.normal, glm::dvec3(0, 1, 0)));
  p.e_min = glm::cross(p.normal, p.e_max);
  p.kappa_max = 1.6;
  p.kappa_min = 0.9;
  int cases = 0;
  for (highlight::UpAxis up : {highlight::UpAxis::kEMin, highlight::UpAxis::kEMax})
    for (double rotation : {0.0, 0.7})
      for (double translate : {0.0, 0.5}) {
        highlight::ProjectorParams params = controls(0.9, 3, up, rotation, translate);
        params.footprint = highlight::FootprintKind::kTraced;
        const highlight::TracedFootprint traced =
            highlight::trace_footprint(pm.mesh, adjacency, p, light, eye, params);
        REQUIRE(traced.trace.fitted);
        REQUIRE(std::hypot(traced.footprint.offset_max, traced.footprint.offset_min) > 0.01);
        const highlight::Projector ours = port::make_projector(p, params, traced.trace);
        const highlight::Projector glints = highlight::make_projector(p, params, traced.footprint);
        CHECK(glm::distance(ours.centre, glints.centre) < 1e-12);
        CHECK(glm::distance(ours.right, glints.right) < 1e-12);
        CHECK(glm::distance(ours.up, glints.up) < 1e-12);
        // The same objective's arithmetic in the same order (glint's two rays to an SSE2
        // register, the kit's one by one) and the one search: the same bits.
        CHECK(ours.half_right == glints.half_right);
        CHECK(ours.half_up == glints.half_up);
        CHECK(ours.half_depth == doctest::Approx(glints.half_depth).epsilon(1e-12));
        // Not eq. 8's: the traced box is off p and of other half-sizes.
        const highlight::Projector paper = port::make_projector(p, params);
        CHECK(glm::distance(ours.centre, paper.centre) > 0.01);
        ++cases;
      }
  CHECK(cases == 8);
}

TEST_CASE("port projector: traced rays that find no region give the empty box, as glint's") {
  // Every ray ended at p (the point outside its own region): no ellipse, so the box is empty,
  // half-sizes 0 at p whatever the controls (docs/porting.md, step 4), as glint's
  // trace_footprint and make_projector give it; the paper's footprint still draws eq. 8's.
  highlight::SpecularPoint p;
  p.position = {0.1, 0.2, 0.3};
  p.normal = {0, 0, 1};
  p.e_max = {1, 0, 0};
  p.e_min = {0, 1, 0};
  p.kappa_max = 2.5;
  p.kappa_min = 1.0;
  highlight::ProjectorParams params = controls(0.9, 3, highlight::UpAxis::kEMax, 0.7, 0.5);
  params.footprint = highlight::FootprintKind::kTraced;
  highlight::FootprintTrace trace;
  trace.rays = 16;  // extents all 0, as the walks leave them at p
  const highlight::Projector ours = port::make_projector(p, params, trace);
  CHECK_FALSE(highlight::draws(ours));
  CHECK(ours.half_right == 0);
  CHECK(ours.half_up == 0);
  CHECK(ours.half_depth == 0);
  CHECK(ours.centre == p.position);
  const highlight::Footprint empty{.offset_max = 0, .offset_min = 0, .half_max = 0, .half_min = 0};
  const highlight::Projector glints = highlight::make_projector(p, params, empty);
  CHECK(ours.half_right == glints.half_right);
  CHECK(ours.half_depth == glints.half_depth);
  CHECK(glm::distance(ours.centre, glints.centre) < 1e-12);
  CHECK(glm::distance(ours.right, glints.right) < 1e-12);
  CHECK(highlight::draws(port::make_projector(p, params)));
}
