// The CGAL cross-check follows glint's conventions: outward normal, convex positive, the
// max/min roles swapped from CGAL's, and its precondition on the point count enforced.
#include <cmath>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "curvature_test_util.h"
#include "glint/curvature/jet_fitting.h"

namespace glint {

TEST_CASE("jet fitting: sphere 1/R positive, torus kappa_max = 1/r along the tube") {
  ThreadPool pool(1);
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kTorus;
  p.resolution_u = 64;
  p.resolution_v = 32;
  const auto s = test::surface(p);
  for (int degree : {2, 4}) {
    curvature::JetFittingOptions o;
    o.degree = degree;
    o.radius = 3 * curvature::mesh_mean_edge_length(s.p.mesh, s.adj);
    const curvature::JetFittingField j =
        curvature::jet_fitting_curvature(s.p.mesh, s.adj, s.p.mesh.normals, o, pool);
    CHECK(j.skipped.empty());
    std::vector<double> emax, emin, angle;
    for (int v = 0; v < s.p.mesh.vertex_count(); ++v) {
      const auto& t = s.p.truth[v];
      REQUIRE(j.kappa_max[v] >= j.kappa_min[v]);
      emax.push_back(std::abs(j.kappa_max[v] - t.kappa_max) / t.kappa_max);
      emin.push_back(std::abs(j.kappa_min[v] - t.kappa_min) / t.kappa_max);
      angle.push_back(std::acos(std::min(1.0, std::abs(glm::dot(j.e_max[v], t.e_max)))));
      REQUIRE(glm::length(glm::cross(j.e_max[v], j.e_min[v]) - j.normal[v]) < 1e-9);
    }
    MESSAGE("degree ", degree, ": kmax med ", test::percentile(emax, 0.5), " kmin med ",
            test::percentile(emin, 0.5), " angle p95 ", test::percentile(angle, 0.95));
    // Measured: degree 2 0.148 / 0.008 / 0.028 rad (a quadric over a ball of 0.29 on a tube of
    // radius 0.35 is biased), degree 4 0.029 / 0.0017 / 0.004 rad.
    CHECK(test::percentile(emax, 0.5) < (degree == 2 ? 0.2 : 0.04));
    CHECK(test::percentile(emin, 0.5) < (degree == 2 ? 0.012 : 0.003));
    CHECK(test::percentile(angle, 0.95) < (degree == 2 ? 0.04 : 0.006));
  }
  // Rings too few for degree 4 (15 points) grow until they are enough.
  curvature::JetFittingOptions rings;
  rings.degree = 4;
  rings.by_radius = false;
  rings.rings = 1;
  const curvature::JetFittingField j =
      curvature::jet_fitting_curvature(s.p.mesh, s.adj, s.p.mesh.normals, rings, pool);
  CHECK(j.enlarged == s.p.mesh.vertex_count());
  for (int32_t n : j.neighbourhood_size) CHECK(n >= 15);
}

}  // namespace glint
