// glint/curvature/jet_fitting.h -- the independent cross-check of compute_curvature:
// CGAL::Monge_via_jet_fitting (Cazals and Pouget 2005) at every vertex.
//
// Conventions: the same as curvature_tensor.h (outward normals, convex = positive,
// kappa_max >= kappa_min, (e_max, e_min, normal) right-handed). CGAL's Monge form is
// z = 1/2 (k1 x^2 + k2 y^2) along the normal given to comply_wrt_given_normal; with the
// outward normal a sphere gives k = -1/R, so kappa_max = -k2 along CGAL's minimal direction
// and kappa_min = -k1 along its maximal one.
// Neighbourhoods: the vertices of the same ball walk as the tensor (by_radius) or k rings;
// either grows by rings until it holds at least (d+1)(d+2)/2 points (CGAL's precondition,
// which NDEBUG removes, so it is checked here). Only used by `glint curvature --compare`.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/core/parallel.h"
#include "glint/mesh/adjacency.h"
#include "glint/mesh/triangle_mesh.h"

namespace glint::curvature {

struct JetFittingOptions {
  int degree = 2;         // jet degree d, 2..4 (the Monge form is taken to degree 2)
  bool by_radius = true;  // neighbourhood: vertices within radius (walk) or `rings` rings
  double radius = 0;      // object units, > 0 when by_radius
  int rings = 2;
};

enum class JetSkipReason : int32_t {
  kTooFewPoints = 1,    // fewer than (d+1)(d+2)/2 points even after 8 extra rings
  kIllConditioned = 2,  // the fit's condition number is not finite or above 1e12
};

struct JetFittingField {
  std::vector<glm::dvec3> normal, e_max, e_min;  // #V, as in CurvatureField
  std::vector<double> kappa_max, kappa_min;      // #V
  std::vector<int32_t> neighbourhood_size;       // #V points given to the fit
  std::vector<int32_t> skipped;                  // ascending; outputs there are zero / normal
  std::vector<JetSkipReason> skip_reasons;
  int64_t enlarged = 0;  // neighbourhoods that needed extra rings to reach the minimum
};

// vertex_normals: #V unit outward normals (the orientation given to CGAL).
JetFittingField jet_fitting_curvature(const mesh::TriangleMesh& mesh,
                                      const mesh::MeshAdjacency& adjacency,
                                      const std::vector<glm::dvec3>& vertex_normals,
                                      const JetFittingOptions& options, ThreadPool& pool);

}  // namespace glint::curvature
