// glint/curvature/curvature_tensor.h -- principal curvatures and directions at every vertex,
// from the normal-cycle tensor of Cohen-Steiner and Morvan (2003) as the paper uses it
// (docs/method.md §1).
//
// For vertex v and radius r the ball B is gathered by a walk over the mesh (a triangle joins
// when one of its vertices lies within r of v and it touches a vertex already reached), and
//     T(v) = 1/|B| * sum over edges e of B: beta(e) * |e ∩ B| * ê êᵀ.
// Eigen-analysis of the 3x3 T (double precision, scaled first): the normal is the eigenvector
// most aligned with the mesh's vertex normal; of the tangent eigenpairs (lambda_a >= lambda_b)
// e_min = a, kappa_max = lambda_a and e_max = b, kappa_min = lambda_b (the swap rule).
//
// Conventions
//  - Object space of the mesh; curvature in 1/length; normals outward; a convex surface has
//    positive curvature (sphere of radius R: kappa = 1/R, measured factor 1, docs/curvature.md).
//  - kappa_max >= kappa_min. (e_max, e_min, normal) is a right-handed orthonormal frame.
//  - e_max/e_min are line fields; their sign is fixed so that e_max · fallback >= 0, where
//    fallback is the reference vector projected on the tangent plane. Neighbouring vertices
//    therefore agree in sign wherever e_max is not perpendicular to the reference.
//  - Umbilic/flat points blend smoothly into the fallback frame (principal_frame.h).
//  - Deterministic: the result is bit-identical for any thread count.
// It does not orient meshes (orientation.h does), load them, or decide when curvature is
// needed: the caller computes it only for scenes that need it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/core/parallel.h"
#include "glint/curvature/principal_frame.h"
#include "glint/mesh/adjacency.h"
#include "glint/mesh/triangle_mesh.h"

namespace glint::curvature {

struct CurvatureOptions {
  // Ball radius in object units; 0 = default_radius_factor * mean edge length.
  double radius = 0;
  // 3 mean edge lengths (docs/curvature.md, error-versus-radius table; docs/error-vs-time.md
  // for both balls and their times): with the paper's
  // whole-triangle ball the values carry a bias of roughly +(rim edges)/(all edges), 12 % at 2
  // edge lengths and 5-7 % at 3 on the torus, ellipsoid and sphere; above 3 the ball starts to
  // smooth features (torus tube: minor radius 0.35 = 4 edge lengths at 64x32) and the e_max
  // error grows; the run time grows as r^2.
  // The exact ball (edges clipped by the sphere, partial triangle areas) by default: on the
  // error-against-time study's curvature front (docs/error-vs-time.md, section 1) it is the
  // fastest configuration as accurate as CGAL's degree-2 jet on kappa_max (about 2 % against
  // the paper's ball's 9 % at 12k triangles, at ~8x the paper ball's time, once per scene).
  // false = the paper's ball (whole triangles in, by their distance; scene `"ball": "paper"`).
  double default_radius_factor = 3.0;
  bool exact_ball = true;
  bool unsigned_dihedral = false;  // the paper's |beta| (saddles then come out isotropic)
  // Fallback direction at umbilic/flat points (their e_max), object space, projected on each
  // tangent plane (principal_frame.h). render::prepare_scene sets the camera's right at frame
  // 0 unless the scene names one, so that the projector's up, e_min = N x e_max, is the
  // camera's up; {0, 1, 0} is the default of other callers.
  glm::dvec3 fallback_reference{0, 1, 0};
  // Anisotropy q = |kappa_max - kappa_min| / (0.5 (|kappa_max| + |kappa_min|) + flat_scale / r)
  // blends from the fallback frame (q <= umbilic_low) to the curvature frame (q >= umbilic_high).
  double umbilic_low = 0.05, umbilic_high = 0.25;
  double flat_scale = 0.05;  // curvature below flat_scale / r counts as flat (noise level)
  // Eigen's closed-form 3x3 solver, or its iterative QR (the reference; principal_frame.h).
  EigenSolver solver = EigenSolver::kDirect;
};

enum class SkipReason : int32_t {
  kIsolated = 1,   // no incident (non-degenerate) triangle
  kSmallBall = 2,  // fewer than 3 interior edges with two faces in the ball
  kZeroArea = 3,   // the ball has zero area
  kNonFinite = 4,  // a NaN/Inf position or tensor
};
const char* skip_reason_name(SkipReason reason);

struct CurvatureField {
  std::vector<glm::dvec3> normal;  // #V unit, outward (tensor eigenvector, sign of vertex normal)
  std::vector<glm::dvec3> e_max;   // #V unit tangent, direction of curvature kappa_max
  std::vector<glm::dvec3> e_min;   // #V unit tangent, = normal x e_max
  std::vector<double> kappa_max;   // #V 1/length
  std::vector<double> kappa_min;   // #V 1/length, <= kappa_max
  std::vector<double> anisotropy_weight;  // #V in [0,1]: 0 fallback frame, 1 curvature frame
  std::vector<int32_t> skipped;           // vertices not computed (their outputs: vertex
  std::vector<SkipReason> skip_reasons;   // normal, zero curvature, fallback frame), ascending
  double radius_used = 0;
  double mean_edge_length = 0;
  int64_t degenerate_faces = 0;    // zero-area faces, skipped
  int64_t inconsistent_edges = 0;  // interior edges whose two faces disagree in orientation
  int64_t boundary_vertices = 0;   // vertices whose ball met a boundary edge (biased there)
};

// mesh: #V positions (normals used when present, else angle-weighted normals are computed);
// adjacency: build_adjacency(mesh). Throws InputError on a non-positive or non-finite radius.
CurvatureField compute_curvature(const mesh::TriangleMesh& mesh,
                                 const mesh::MeshAdjacency& adjacency,
                                 const CurvatureOptions& options, ThreadPool& pool);

// Mean length of the mesh's distinct edges (each interior edge once), in a fixed order: the
// mesh's scale (CurvatureField::mean_edge_length; the default ball radius is a multiple).
double mesh_mean_edge_length(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adjacency);

}  // namespace glint::curvature
