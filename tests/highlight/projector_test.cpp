// The projector (method.md §3-§6): frame, frustum size, controls, matrices, texture
// coordinates, parameter validation, and the JSON form of a projector set.
#include <doctest/doctest.h>

#include <cmath>

#include "glint/core/error.h"
#include "glint/highlight/projector.h"
#include "glint/highlight/projector_set.h"
#include "glint/mesh/adjacency.h"
#include "support.h"

using namespace glint;
using namespace glint::highlight;
using namespace glint::highlight::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A point at p with normal +z, e_max = +x, e_min = +y.
SpecularPoint point_at(glm::dvec3 p, double kappa_max, double kappa_min) {
  SpecularPoint s;
  s.position = p;
  s.normal = {0, 0, 1};
  s.e_max = {1, 0, 0};
  s.e_min = {0, 1, 0};
  s.kappa_max = kappa_max;
  s.kappa_min = kappa_min;
  return s;
}

void check_frame(const Projector& pr) {
  CHECK(std::abs(glm::length(pr.right) - 1) < 1e-12);
  CHECK(std::abs(glm::length(pr.up) - 1) < 1e-12);
  CHECK(std::abs(glm::dot(pr.right, pr.up)) < 1e-12);
  CHECK(glm::distance(glm::cross(pr.right, pr.up), pr.axis) < 1e-12);
}

bool near(glm::dvec3 a, glm::dvec3 b, double tol = 1e-12) { return glm::distance(a, b) < tol; }

}  // namespace

TEST_CASE("frame: right = e_max, up = e_min, right-handed, up = e_max selectable") {
  const SpecularPoint s = point_at({1, 2, 3}, 2.0, 0.5);
  ProjectorParams p;
  Projector pr = make_projector(s, p);
  check_frame(pr);
  CHECK(near(pr.right, s.e_max));
  CHECK(near(pr.up, s.e_min));
  CHECK(near(pr.axis, s.normal));
  p.up = UpAxis::kEMax;
  pr = make_projector(s, p);
  check_frame(pr);
  CHECK(near(pr.up, s.e_max));
  CHECK(near(pr.right, -s.e_min));
  // The extent along e_max still comes from kappa_max, now on the up axis.
  const double k = std::sqrt(1 - p.threshold * p.threshold);
  CHECK(pr.half_up == doctest::Approx(k * 0.5));
  CHECK(pr.half_right == doctest::Approx(k * 1.0));
}

TEST_CASE("frustum size: sqrt(1 - s^2) min(1/|kappa|, r)") {
  ProjectorParams p;
  p.threshold = 0.8;  // sqrt(1 - s^2) = 0.6
  p.radius_bound = 3.0;
  SUBCASE("sphere of radius R < r: w = 0.6 R on both axes") {
    const double R = 1.7;
    const Projector pr = make_projector(point_at({0, 0, R}, 1 / R, 1 / R), p);
    CHECK(pr.half_right == doctest::Approx(0.6 * R));
    CHECK(pr.half_up == doctest::Approx(0.6 * R));
    CHECK(pr.half_depth == doctest::Approx(0.6 * R));
  }
  SUBCASE("plane (kappa = 0): bounded by r") {
    const Projector pr = make_projector(point_at({0, 0, 0}, 0, 0), p);
    CHECK(pr.half_right == doctest::Approx(0.6 * 3.0));
    CHECK(pr.half_up == doctest::Approx(0.6 * 3.0));
    CHECK(std::isfinite(pr.half_right));
  }
  SUBCASE("cylinder and saddle: each axis its own curvature, |kappa|") {
    Projector pr = make_projector(point_at({0, 0, 0}, 2.0, 0.0), p);
    CHECK(pr.half_right == doctest::Approx(0.6 * 0.5));
    CHECK(pr.half_up == doctest::Approx(0.6 * 3.0));
    pr = make_projector(point_at({0, 0, 0}, 1.0, -4.0), p);
    CHECK(pr.half_right == doctest::Approx(0.6 * 1.0));
    CHECK(pr.half_up == doctest::Approx(0.6 * 0.25));
  }
  SUBCASE("tiny curvature: 1/kappa larger than r is bounded") {
    const Projector pr = make_projector(point_at({0, 0, 0}, 1e-300, 1e-300), p);
    CHECK(pr.half_right == doctest::Approx(0.6 * 3.0));
  }
}

TEST_CASE("controls: scale shrinks, rotate rotates, translate moves") {
  const SpecularPoint s = point_at({0.5, -0.25, 2}, 1.0, 0.5);
  ProjectorParams p;
  const Projector base = make_projector(s, p);
  SUBCASE("scale") {
    p.scale_max = 2.0;
    Projector pr = make_projector(s, p);
    CHECK(pr.half_right == doctest::Approx(base.half_right / 2));
    CHECK(pr.half_up == doctest::Approx(base.half_up));
    p.scale_min = 4.0;
    pr = make_projector(s, p);
    CHECK(pr.half_up == doctest::Approx(base.half_up / 4));
    // On a plane too (the bounded curvature is scaled).
    p.scale_max = p.scale_min = 2.0;
    const Projector flat = make_projector(point_at({0, 0, 0}, 0, 0), p);
    CHECK(flat.half_right == doctest::Approx(std::sqrt(1 - 0.81) * p.radius_bound / 2));
  }
  SUBCASE("rotate") {
    p.rotation = kPi / 2;
    Projector pr = make_projector(s, p);
    check_frame(pr);
    CHECK(near(pr.right, base.up));
    CHECK(near(pr.up, -base.right));
    CHECK(near(pr.centre, base.centre));
    p.rotation = 0.3;
    pr = make_projector(s, p);
    check_frame(pr);
    CHECK(glm::dot(pr.right, base.right) == doctest::Approx(std::cos(0.3)));
    CHECK(glm::dot(pr.right, base.up) == doctest::Approx(std::sin(0.3)));
    CHECK(near(pr.axis, base.axis));
    CHECK(pr.half_right == base.half_right);  // the box turns with the frame
  }
  SUBCASE("translate, in half-sizes") {
    p.translate_right = 1.0;
    p.translate_up = -0.5;
    const Projector pr = make_projector(s, p);
    CHECK(
        near(pr.centre, s.position + base.half_right * base.right - 0.5 * base.half_up * base.up));
    CHECK(near(pr.point, s.position));
    // p now sits on the left edge of the texture, halfway from its middle to its top.
    const glm::dvec2 uv = projector_texcoord(projector_clip_from_object(pr), s.position);
    CHECK(uv.x == doctest::Approx(0.0));
    CHECK(uv.y == doctest::Approx(0.25));
  }
}

TEST_CASE("matrices and texture coordinates (eq. 9)") {
  SpecularPoint s = point_at({0.3, 0.2, 1.0}, 1.0, 0.5);
  s.normal = glm::normalize(glm::dvec3(0.3, 0.2, 1.0));
  s.e_max = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), s.normal));
  s.e_min = glm::cross(s.normal, s.e_max);
  ProjectorParams p;
  p.rotation = 0.4;
  const Projector pr = make_projector(s, p);
  const glm::dmat4 view = projector_view(pr);
  const glm::dvec4 c = view * glm::dvec4(pr.centre, 1);
  CHECK(near(glm::dvec3(c), glm::dvec3(0.0)));
  CHECK(near(glm::dvec3(view * glm::dvec4(pr.centre + pr.right, 1)), {1, 0, 0}));
  CHECK(near(glm::dvec3(view * glm::dvec4(pr.centre + pr.up, 1)), {0, 1, 0}));
  CHECK(near(glm::dvec3(view * glm::dvec4(pr.centre + pr.axis, 1)), {0, 0, 1}));

  const glm::dmat4 m = projector_clip_from_object(pr);
  auto uv = [&](glm::dvec3 x) { return projector_texcoord(m, x); };
  CHECK(uv(s.position).x == doctest::Approx(0.5));
  CHECK(uv(s.position).y == doctest::Approx(0.5));
  CHECK(uv(s.position + pr.half_right * pr.right).x == doctest::Approx(1.0));
  CHECK(uv(s.position + pr.half_right * pr.right).y == doctest::Approx(0.5));
  CHECK(uv(s.position - pr.half_right * pr.right).x == doctest::Approx(0.0));
  CHECK(uv(s.position + pr.half_up * pr.up).y == doctest::Approx(0.0));  // top row at +up
  CHECK(uv(s.position - pr.half_up * pr.up).y == doctest::Approx(1.0));
  // Orthographic: moving along the axis changes nothing.
  CHECK(uv(s.position + 0.37 * pr.axis).x == doctest::Approx(0.5));
  // Depth: near face (outside the surface) 0, far face 1.
  const glm::dvec4 q_near = m * glm::dvec4(s.position + pr.half_depth * pr.axis, 1);
  const glm::dvec4 q_far = m * glm::dvec4(s.position - pr.half_depth * pr.axis, 1);
  CHECK(q_near.z == doctest::Approx(0.0));
  CHECK(q_far.z == doctest::Approx(1.0));
  CHECK(q_near.w == 1.0);
}

TEST_CASE("parameter validation names the field") {
  ProjectorParams p;
  CHECK_NOTHROW(validate_projector_params(p, "s.json", "/materials/0/highlight"));
  p.threshold = 1.0;
  try {
    validate_projector_params(p, "s.json", "/materials/0/highlight");
    FAIL("no throw");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "s.json: /materials/0/highlight/threshold: must be in [0, 1)");
  }
  p = {};
  p.radius_bound = 0;
  CHECK_THROWS_AS(validate_projector_params(p, "f", "p"), InputError);
  p = {};
  p.scale_min = -1;
  CHECK_THROWS_AS(validate_projector_params(p, "f", "p"), InputError);
  p = {};
  p.rotation = std::nan("");
  CHECK_THROWS_AS(validate_projector_params(p, "f", "p"), InputError);
  p = {};
  p.depth_scale = 0;
  CHECK_THROWS_AS(validate_projector_params(p, "f", "p"), InputError);
}

TEST_CASE("projector set on a sphere, two lights, and its JSON") {
  const mesh::ProceduralMesh pm = sphere(1.0, 32, 16);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  ThreadPool pool(1);
  RestrictionWorkspaces ws;
  std::vector<ObjectLight> lights(2);
  lights[0].direction = {0, 0.3, 1};
  lights[1].direction = {1, 0.2, 0.4};
  ObjectEye eye;
  eye.orthographic = true;
  eye.direction = {0, 0, 1};
  HighlightSettings settings;
  const auto set =
      all_projectors(pm.mesh, adj, frames_from_truth(pm), lights, eye, settings, pool, ws);
  REQUIRE(set.size() == 2);
  CHECK(set[0].light == 0);
  CHECK(set[1].light == 1);
  for (const auto& hp : set) {
    CHECK(!hp.triangles.empty());
    CHECK(std::is_sorted(hp.triangles.begin(), hp.triangles.end()));
    CHECK(std::binary_search(hp.triangles.begin(), hp.triangles.end(), hp.point.triangle));
    CHECK(hp.visited >= static_cast<int64_t>(hp.triangles.size()));
  }
  const nlohmann::json j = projectors_to_json(set);
  CHECK(j["version"] == 1);
  REQUIRE(j["projectors"].size() == 2);
  const auto& j1 = j["projectors"][1];
  CHECK(j1["light"] == 1);
  CHECK(j1["triangle"] == set[1].point.triangle);
  CHECK(j1["position"][2].get<double>() == set[1].point.position.z);
  CHECK(j1["barycentric"][1].get<double>() == set[1].point.beta);
  CHECK(j1["half_sizes"][0].get<double>() == set[1].projector.half_right);
  CHECK(j1["up"][0].get<double>() == set[1].projector.up.x);
  CHECK(j1["triangles"].get<std::vector<int32_t>>() == set[1].triangles);
  CHECK(j1["visited"] == set[1].visited);
  // Round trip through text keeps every double.
  const nlohmann::json back = nlohmann::json::parse(j.dump());
  CHECK(back == j);
}

TEST_CASE("projector set JSON does not depend on the thread count") {
  mesh::SurfaceParams sp;
  sp.kind = mesh::SurfaceKind::kTorusKnot;
  sp.resolution_u = 256;
  sp.resolution_v = 32;
  const mesh::ProceduralMesh pm = mesh::make_procedural(sp);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  std::vector<ObjectLight> lights(2);
  lights[0].direction = {0.3, 0.5, 1};
  lights[1].kind = LightKind::kPoint;
  lights[1].position = {2, 3, 4};
  ObjectEye eye;
  eye.position = {0, 0, 6};
  HighlightSettings settings;
  settings.projector.radius_bound = 0.3;
  settings.projector.rotation = 0.2;
  settings.projector.translate_up = 0.5;
  ThreadPool one(1), two(2);
  RestrictionWorkspaces ws1, ws2;
  const auto a =
      all_projectors(pm.mesh, adj, frames_from_truth(pm), lights, eye, settings, one, ws1);
  const auto b =
      all_projectors(pm.mesh, adj, frames_from_truth(pm), lights, eye, settings, two, ws2);
  REQUIRE(a.size() >= 2);
  CHECK(projectors_to_json(a).dump() == projectors_to_json(b).dump());
}
