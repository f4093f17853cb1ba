// principal_frame with Eigen's closed-form 3x3 solver (the default) against the iterative QR
// (the reference), on tensors of every kind the curvature stage meets and on the stiff ones:
// anisotropic, umbilic and nearly umbilic, flat, parabolic (a cylinder: the normal's
// eigenvalue tied with a tangent one), a cube's edge, the tie-blend's transition band,
// negative curvatures, exact repeated eigenvalues, diagonal tensors, and scales from 1e-12 to
// 1e12. The two must agree to near rounding: kappa within 1e-10 of the largest, the normal
// within 1e-8 rad, e_max within 1e-7 rad (modulo 180 degrees), never a NaN.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

#include "glint/curvature/principal_frame.h"

using namespace glint;

namespace {

// R diag(eig) R^T, row-major; R's columns: e_max-like, e_min-like, normal.
std::array<double, 9> tensor_from(const glm::dmat3& R, const glm::dvec3& eig) {
  std::array<double, 9> t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += R[k][i] * eig[k] * R[k][j];
      t[3 * i + j] = s;
    }
  return t;
}

glm::dmat3 random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  const glm::dvec3 a = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
  glm::dvec3 b = glm::dvec3(g(rng), g(rng), g(rng));
  b = glm::normalize(b - glm::dot(a, b) * a);
  return glm::dmat3(a, b, glm::cross(a, b));
}

double angle(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

bool finite(const curvature::PrincipalFrame& f) {
  const double v[] = {f.normal.x, f.normal.y,  f.normal.z,  f.e_max.x,
                      f.e_max.y,  f.e_max.z,   f.e_min.x,   f.e_min.y,
                      f.e_min.z,  f.kappa_max, f.kappa_min, f.anisotropy_weight};
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

int compared = 0;

void check_agree(const std::array<double, 9>& t, const glm::dvec3& vertex_normal,
                 const std::string& what) {
  curvature::FrameOptions direct, iterative;
  direct.solver = curvature::EigenSolver::kDirect;
  iterative.solver = curvature::EigenSolver::kIterative;
  const curvature::PrincipalFrame d = curvature::principal_frame(t, vertex_normal, direct);
  const curvature::PrincipalFrame r = curvature::principal_frame(t, vertex_normal, iterative);
  INFO(what);
  REQUIRE(finite(d));
  REQUIRE(finite(r));
  double scale = 0;
  for (double x : t) scale = std::max(scale, std::abs(x));
  const double kappa_tol = 1e-10 * std::max({std::abs(r.kappa_max), std::abs(r.kappa_min), scale});
  CHECK(std::abs(d.kappa_max - r.kappa_max) <= kappa_tol);
  CHECK(std::abs(d.kappa_min - r.kappa_min) <= kappa_tol);
  CHECK(angle(d.normal, r.normal) <= 1e-8);
  const double e = angle(d.e_max, r.e_max);
  CHECK(std::min(e, M_PI - e) <= 1e-7);
  CHECK(std::abs(d.anisotropy_weight - r.anisotropy_weight) <= 1e-9);
  ++compared;
}

}  // namespace

TEST_CASE("principal_frame: the closed-form solver agrees with the iterative one") {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(-1, 1), tilt(-0.05, 0.05);
  const double scales[] = {1e-12, 1e-6, 1, 1e6, 1e12};
  for (int trial = 0; trial < 4000; ++trial) {
    const glm::dmat3 R = random_rotation(rng);
    // The vertex normal: the frame's normal tilted a little (a mesh's normal is never exact).
    const glm::dvec3 N = glm::normalize(R[2] + tilt(rng) * R[0] + tilt(rng) * R[1]);
    const double a = u(rng), b = u(rng), n0 = 1e-3 * u(rng);
    const double s = scales[trial % 5];
    struct Case {
      const char* name;
      glm::dvec3 eig;  // tangent 1, tangent 2, normal
    } cases[] = {
        {"anisotropic", {a, b, n0}},
        {"umbilic", {a, a, n0}},
        {"nearly umbilic (1e-6)", {a, a * (1 + 1e-6), n0}},
        {"nearly umbilic (1e-12)", {a, a * (1 + 1e-12), n0}},
        {"flat (noise only)", {1e-9 * a, 1e-9 * b, 1e-9 * n0}},
        {"parabolic (cylinder)", {a, 1e-4 * b, n0}},
        {"exactly parabolic", {a, 0, 0}},
        {"cube edge", {a, 0, 0}},
        {"tie-blend band", {a, (0.1 + 0.2 * std::abs(b)) * a, 0}},
        {"all equal", {a, a, a}},
        {"negative", {-std::abs(a), -std::abs(b), n0}},
        {"saddle", {std::abs(a), -std::abs(b), n0}},
    };
    for (const Case& c : cases)
      check_agree(tensor_from(R, s * c.eig), N,
                  std::string(c.name) + ", trial " + std::to_string(trial) + ", scale " +
                      std::to_string(s));
  }
  // Axis-aligned and diagonal tensors (the solvers' special cases), exactly.
  const glm::dvec3 axes[] = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  for (const glm::dvec3& n : axes)
    for (const glm::dvec3& eig : {glm::dvec3(2, 1, 0), glm::dvec3(1, 1, 0), glm::dvec3(1, 0, 0),
                                  glm::dvec3(-1, 3, 0), glm::dvec3(1, 1, 1)}) {
      const glm::dvec3 e1 = std::abs(n.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
      const glm::dvec3 e2 = glm::cross(n, e1);
      check_agree(tensor_from(glm::dmat3(e1, e2, n), eig), n, "axis-aligned");
    }
  CHECK(compared == 4000 * 12 + 15);
}
