// The error-versus-radius study behind docs/curvature.md (skipped in the default run):
//   build/tests/test_curvature --no-skip -tc='study*'
#include <chrono>
#include <cstdio>

#include <doctest/doctest.h>

#include "curvature_test_util.h"

namespace glint {
namespace {

using test::errors;
using test::interior;
using test::surface;

mesh::SurfaceParams params(mesh::SurfaceKind kind, int u, int v) {
  mesh::SurfaceParams p;
  p.kind = kind;
  p.resolution_u = u;
  p.resolution_v = v;
  if (kind == mesh::SurfaceKind::kEllipsoid) p.radii = glm::dvec3(1.0, 0.6, 0.8);
  if (kind == mesh::SurfaceKind::kSaddle) p.saddle_scale = 0.5;
  return p;
}

}  // namespace

TEST_CASE("study: error versus radius and resolution" * doctest::skip()) {
  struct Case {
    mesh::SurfaceKind kind;
    int u, v;
  };
  const Case cases[] = {
      {mesh::SurfaceKind::kTorus, 32, 16},     {mesh::SurfaceKind::kTorus, 64, 32},
      {mesh::SurfaceKind::kTorus, 128, 64},    {mesh::SurfaceKind::kEllipsoid, 32, 16},
      {mesh::SurfaceKind::kEllipsoid, 64, 32}, {mesh::SurfaceKind::kEllipsoid, 128, 64},
      {mesh::SurfaceKind::kSphereUV, 64, 32},  {mesh::SurfaceKind::kIcosphere, 0, 0},
      {mesh::SurfaceKind::kCylinder, 64, 16},  {mesh::SurfaceKind::kSaddle, 32, 32},
  };
  ThreadPool pool(2);
  std::printf(
      "| surface | res | #V | r/mean edge | variant | kmax med | kmax p95 | kmin med | "
      "kmin p95 | e_max angle med | p95 | ms "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Case& c : cases) {
    mesh::SurfaceParams p = params(c.kind, c.u, c.v);
    if (c.kind == mesh::SurfaceKind::kIcosphere) p.subdivisions = 4;
    auto s = surface(p);
    for (double factor : {1.0, 1.5, 2.0, 3.0, 4.0}) {
      for (int variant = 0; variant < 3; ++variant) {
        if (variant == 2 && c.kind != mesh::SurfaceKind::kSaddle) continue;
        curvature::CurvatureOptions o;
        o.default_radius_factor = factor;
        o.ball = variant == 1 ? curvature::Ball::kExact : curvature::Ball::kPaper;
        o.unsigned_dihedral = variant == 2;
        const auto t0 = std::chrono::steady_clock::now();
        const curvature::CurvatureField f = curvature::compute_curvature(s.p.mesh, s.adj, o, pool);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        const auto e = errors(f, s.p.truth, interior(s.p.mesh, s.adj, 2 * f.radius_used));
        std::printf(
            "| %s | %dx%d | %d | %.1f | %s | %.4f | %.4f | %.4f | %.4f | %.2f | %.2f | %.1f |\n",
            mesh::surface_kind_name(c.kind), c.u, c.v, s.p.mesh.vertex_count(), factor,
            variant == 0 ? "paper" : (variant == 1 ? "exact" : "unsigned"), e.median_max, e.p95_max,
            e.median_min, e.p95_min, e.median_angle_deg, e.p95_angle_deg, ms);
      }
    }
  }
  CHECK(true);
}

}  // namespace glint
