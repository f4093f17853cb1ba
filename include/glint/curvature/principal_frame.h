// glint/curvature/principal_frame.h -- from one vertex's curvature tensor to its principal
// frame, with the umbilic fallback (docs/method.md §1).
//
// The tensor is scaled by its largest entry before Eigen's symmetric 3x3 eigensolver: the
// closed form (computeDirect) by default, the iterative QR (compute) selectable; the closed
// form is checked against the iterative one (tests/curvature/principal_frame_solver_test.cpp).
// The solver only picks the normal and measures the eigenvalue gaps: the tangent eigenpairs,
// where an ill-conditioned direction would show, never come from it. Normal: the eigenvector most
// aligned with the vertex normal, signed like it; when its eigenvalue is not separated from another
// one (a plane, a cube's edge) the vertex normal is projected into that eigenspace instead. Tangent
// eigenpairs come from the tensor restricted to the tangent plane (exact when the normal is an
// eigenvector), then the swap rule.
//
// Umbilic fallback: q = |kappa_max - kappa_min| / (0.5 (|kappa_max| + |kappa_min|) + flat/r)
// is mapped by a smoothstep between umbilic_low and umbilic_high to the anisotropy weight w;
// e_max = normalize(w * e_curv + (1 - w) * f) with e_curv aligned to f, f = the reference
// projected on the tangent plane (where the reference is nearly parallel to the normal, f
// blends to normal x a second axis). Continuous in the tensor and in the reference, so a
// small rotation moves the frame a little and never flips it.
#pragma once

#include <array>

#include <glm/vec3.hpp>

namespace glint::curvature {

struct PrincipalFrame {
  glm::dvec3 normal{0, 0, 1}, e_max{1, 0, 0}, e_min{0, 1, 0};
  double kappa_max = 0, kappa_min = 0;
  double anisotropy_weight = 0;
  bool finite = true;  // false when the tensor held a NaN/Inf (outputs are then the fallback)
};

// Which of Eigen's symmetric 3x3 eigensolvers principal_frame uses. kDirect is the
// characteristic polynomial's trigonometric roots and kernel vectors: on the 51k-face torus
// the whole curvature stage ran 18 % faster with it (0.042 -> 0.035 s, one thread), and its
// results agreed with kIterative's within 1.2e-15 relative in kappa on every mesh of
// docs/curvature.md, with identical images for every scene.
enum class EigenSolver { kDirect, kIterative };

struct FrameOptions {
  EigenSolver solver = EigenSolver::kDirect;
  glm::dvec3 fallback_reference{0, 1, 0};
  double umbilic_low = 0.05, umbilic_high = 0.25, flat_scale = 0.05;
  double radius = 1;  // the ball radius, for the flat level flat_scale / radius
};

// tensor: symmetric 3x3, row-major, 1/length; vertex_normal: unit outward.
PrincipalFrame principal_frame(const std::array<double, 9>& tensor, const glm::dvec3& vertex_normal,
                               const FrameOptions& options);

// The reference projected on the tangent plane of `normal`, unit, continuous in both.
glm::dvec3 fallback_direction(const glm::dvec3& normal, const glm::dvec3& reference);

}  // namespace glint::curvature
