// Accuracy and invariants of compute_curvature on the procedural surfaces (docs/method.md §1).
// Bounds are the measured values of docs/curvature.md with a margin of about 1.5x.
#include <cmath>
#include <cstring>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "curvature_test_util.h"
#include "glint/core/error.h"

namespace glint {
namespace {

using test::errors;
using test::interior;
using test::surface;

// The paper's ball at 3 mean edges unless a test says otherwise: the bounds below
// (docs/curvature.md, "Bounds asserted by the tests") are the paper ball's; the library's
// default is the balanced ball at 1.5 (docs/error-vs-time.md), tested by "the default".
curvature::CurvatureOptions paper_ball() {
  curvature::CurvatureOptions o;
  o.ball = curvature::Ball::kPaper;
  o.default_radius_factor = 3;
  return o;
}

curvature::CurvatureField run(const test::Surface& s, curvature::CurvatureOptions o = paper_ball(),
                              int threads = 1) {
  ThreadPool pool(threads);
  return curvature::compute_curvature(s.p.mesh, s.adj, o, pool);
}

void check_frames(const curvature::CurvatureField& f) {
  for (size_t v = 0; v < f.normal.size(); ++v) {
    REQUIRE(std::isfinite(f.kappa_max[v]));
    REQUIRE(std::isfinite(f.kappa_min[v]));
    REQUIRE(f.kappa_max[v] >= f.kappa_min[v]);
    REQUIRE(glm::length(f.normal[v]) == doctest::Approx(1).epsilon(1e-12));
    REQUIRE(glm::length(f.e_max[v]) == doctest::Approx(1).epsilon(1e-12));
    REQUIRE(std::abs(glm::dot(f.e_max[v], f.normal[v])) < 1e-12);
    // Right-handed: e_max x e_min = normal.
    REQUIRE(glm::length(glm::cross(f.e_max[v], f.e_min[v]) - f.normal[v]) < 1e-12);
    REQUIRE(f.anisotropy_weight[v] >= 0);
    REQUIRE(f.anisotropy_weight[v] <= 1);
  }
}

}  // namespace

TEST_CASE("sphere: 1/R, umbilic everywhere, fallback directions") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kIcosphere;
  p.radius = 2.5;
  p.subdivisions = 4;
  const auto s = surface(p);
  const curvature::CurvatureField f = run(s);
  check_frames(f);
  CHECK(f.skipped.empty());
  const double rel = 1.0 / p.radius;
  std::vector<double> e;
  for (int v = 0; v < s.p.mesh.vertex_count(); ++v) {
    e.push_back(std::abs(f.kappa_max[v] - rel) / rel);
    e.push_back(std::abs(f.kappa_min[v] - rel) / rel);
    // Umbilic: the frame is the fallback (camera up projected), not the noise of the tensor.
    CHECK(f.anisotropy_weight[v] == 0);
  }
  // Paper variant at 3 edge lengths: +7.5 % median, +8.9 % p95 measured (docs/curvature.md).
  CHECK(test::percentile(e, 0.5) < 0.10);
  CHECK(test::percentile(e, 0.95) < 0.12);
  // The exact ball removes the rim bias: 1 % measured.
  curvature::CurvatureOptions exact;
  exact.ball = curvature::Ball::kExact;
  exact.default_radius_factor = 3;
  const curvature::CurvatureField fx = run(s, exact);
  std::vector<double> ex;
  for (int v = 0; v < s.p.mesh.vertex_count(); ++v)
    ex.push_back(std::abs(0.5 * (fx.kappa_max[v] + fx.kappa_min[v]) - rel) / rel);
  CHECK(test::percentile(ex, 0.5) < 0.02);
  CHECK(test::percentile(ex, 0.95) < 0.03);
}

TEST_CASE("torus and ellipsoid: error bounds at the default radius") {
  mesh::SurfaceParams torus;
  torus.kind = mesh::SurfaceKind::kTorus;
  torus.resolution_u = 64;
  torus.resolution_v = 32;
  const auto st = surface(torus);
  const curvature::CurvatureField ft = run(st);
  check_frames(ft);
  const auto et = errors(ft, st.p.truth);
  MESSAGE("torus 64x32: kmax med ", et.median_max, " p95 ", et.p95_max, " kmin med ", et.median_min,
          " p95 ", et.p95_min, " angle med ", et.median_angle_deg, " p95 ", et.p95_angle_deg);
  CHECK(et.median_max < 0.06);
  CHECK(et.p95_max < 0.07);
  CHECK(et.median_min < 0.035);
  CHECK(et.p95_min < 0.17);
  CHECK(et.median_angle_deg < 2.0);
  CHECK(et.p95_angle_deg < 21.0);

  mesh::SurfaceParams ell;
  ell.kind = mesh::SurfaceKind::kEllipsoid;
  ell.radii = glm::dvec3(1.0, 0.6, 0.8);
  ell.resolution_u = 64;
  ell.resolution_v = 32;
  const auto se = surface(ell);
  const curvature::CurvatureField fe = run(se);
  check_frames(fe);
  const auto ee = errors(fe, se.p.truth);
  MESSAGE("ellipsoid 64x32: kmax med ", ee.median_max, " p95 ", ee.p95_max, " kmin med ",
          ee.median_min, " p95 ", ee.p95_min, " angle med ", ee.median_angle_deg, " p95 ",
          ee.p95_angle_deg);
  CHECK(ee.median_max < 0.075);
  CHECK(ee.p95_max < 0.10);
  CHECK(ee.median_min < 0.035);
  CHECK(ee.p95_min < 0.065);
  CHECK(ee.p95_angle_deg < 3.3);
}

TEST_CASE("deterministic: bit-identical for 1, 2 and 3 threads") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kTorus;
  p.resolution_u = 48;
  p.resolution_v = 24;
  const auto s = surface(p);
  for (curvature::Ball ball :
       {curvature::Ball::kPaper, curvature::Ball::kExact, curvature::Ball::kBalanced}) {
    curvature::CurvatureOptions o;
    o.ball = ball;
    const curvature::CurvatureField a = run(s, o, 1), b = run(s, o, 2), c = run(s, o, 3);
    const size_t n = a.normal.size();
    for (const curvature::CurvatureField* x : {&b, &c}) {
      CHECK(std::memcmp(a.normal.data(), x->normal.data(), n * sizeof(glm::dvec3)) == 0);
      CHECK(std::memcmp(a.e_max.data(), x->e_max.data(), n * sizeof(glm::dvec3)) == 0);
      CHECK(std::memcmp(a.e_min.data(), x->e_min.data(), n * sizeof(glm::dvec3)) == 0);
      CHECK(std::memcmp(a.kappa_max.data(), x->kappa_max.data(), n * sizeof(double)) == 0);
      CHECK(std::memcmp(a.kappa_min.data(), x->kappa_min.data(), n * sizeof(double)) == 0);
      CHECK(std::memcmp(a.anisotropy_weight.data(), x->anisotropy_weight.data(),
                        n * sizeof(double)) == 0);
    }
  }
}

TEST_CASE("bad radius is an InputError") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kIcosphere;
  p.subdivisions = 1;
  const auto s = surface(p);
  curvature::CurvatureOptions o;
  o.radius = -1;
  CHECK_THROWS_AS(run(s, o), InputError);
  o.radius = std::nan("");
  CHECK_THROWS_AS(run(s, o), InputError);
}

TEST_CASE("the default: the balanced ball at 1.5 mean edges (docs/error-vs-time.md, section 1)") {
  CHECK(curvature::CurvatureOptions{}.ball == curvature::Ball::kBalanced);
  CHECK(curvature::CurvatureOptions{}.default_radius_factor == 1.5);
  // And it is the more accurate one where the paper ball's bounds above are measured: 0.67 %
  // (the exact ball at its former default of 3 edges: 0.65 %; the paper ball 4.6 %).
  mesh::SurfaceParams torus;
  torus.kind = mesh::SurfaceKind::kTorus;
  torus.resolution_u = 64;
  torus.resolution_v = 32;
  const auto st = surface(torus);
  const auto paper = errors(run(st), st.p.truth);
  const auto balanced = errors(run(st, curvature::CurvatureOptions{}), st.p.truth);
  curvature::CurvatureOptions exact;
  exact.ball = curvature::Ball::kExact;
  exact.default_radius_factor = 3;
  const auto exact3 = errors(run(st, exact), st.p.truth);
  MESSAGE("torus 64x32 kmax median: paper ", paper.median_max, ", exact at 3 ", exact3.median_max,
          ", default (balanced at 1.5) ", balanced.median_max);
  CHECK(balanced.median_max < 0.2 * paper.median_max);
  CHECK(balanced.median_max < 0.01);
  CHECK(balanced.median_max < 1.5 * exact3.median_max);
}

}  // namespace glint
