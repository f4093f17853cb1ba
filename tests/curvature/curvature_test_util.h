// tests/curvature/curvature_test_util.h -- shared helpers of the curvature tests: procedural
// surfaces with adjacency, error statistics against the exact SurfaceFrame truth.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "glint/curvature/curvature_tensor.h"
#include "glint/mesh/adjacency.h"
#include "glint/mesh/procedural.h"

namespace glint::test {

struct Surface {
  mesh::ProceduralMesh p;
  mesh::MeshAdjacency adj;
};

inline Surface surface(const mesh::SurfaceParams& params) {
  Surface s{mesh::make_procedural(params), {}};
  s.adj = mesh::build_adjacency(s.p.mesh);
  return s;
}

// A kind's default parameters (default_surface_params) at resolution u x v (0: the default).
inline mesh::SurfaceParams params(mesh::SurfaceKind kind, int u = 0, int v = 0) {
  mesh::SurfaceParams p = mesh::default_surface_params(kind);
  if (u) p.resolution_u = u;
  if (v) p.resolution_v = v;
  return p;
}

inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  return v[i];
}

struct ErrorStats {
  double median_max = 0, p95_max = 0, median_min = 0, p95_min = 0;  // |dk| / curvature scale
  double median_angle_deg = 0, p95_angle_deg = 0;  // e_max, anisotropic vertices only
  int counted = 0;
};

// Errors at vertices whose ball stays away from the boundary (distance > 2 r from it is not
// known here, so: vertices not skipped whose truth is finite; callers exclude boundaries by
// `include`). The curvature scale is max over the mesh of max(|kappa_max|, |kappa_min|).
inline ErrorStats errors(const curvature::CurvatureField& f,
                         const std::vector<mesh::SurfaceFrame>& truth,
                         const std::vector<bool>& include = {}) {
  double scale = 0;
  for (const auto& t : truth)
    scale = std::max({scale, std::abs(t.kappa_max), std::abs(t.kappa_min)});
  if (scale == 0) scale = 1;
  std::vector<double> emax, emin, angle;
  for (size_t v = 0; v < truth.size(); ++v) {
    if (!include.empty() && !include[v]) continue;
    emax.push_back(std::abs(f.kappa_max[v] - truth[v].kappa_max) / scale);
    emin.push_back(std::abs(f.kappa_min[v] - truth[v].kappa_min) / scale);
    if (truth[v].kappa_max - truth[v].kappa_min > 0.2 * scale) {
      const double c = std::min(1.0, std::abs(glm::dot(f.e_max[v], truth[v].e_max)));
      angle.push_back(std::acos(c) * 180 / M_PI);
    }
  }
  ErrorStats s;
  s.median_max = percentile(emax, 0.5);
  s.p95_max = percentile(emax, 0.95);
  s.median_min = percentile(emin, 0.5);
  s.p95_min = percentile(emin, 0.95);
  s.median_angle_deg = percentile(angle, 0.5);
  s.p95_angle_deg = percentile(angle, 0.95);
  s.counted = static_cast<int>(emax.size());
  return s;
}

// Vertices farther than `margin` from every boundary vertex (the cylinder, plane, saddle).
inline std::vector<bool> interior(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj,
                                  double margin) {
  std::vector<bool> boundary_vertex(mesh.positions.size(), false);
  for (int32_t t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k)
      if (adj.triangle_neighbors[t][k] < 0) {
        boundary_vertex[mesh.triangles[t][k]] = true;
        boundary_vertex[mesh.triangles[t][(k + 1) % 3]] = true;
      }
  std::vector<glm::dvec3> b;
  for (size_t v = 0; v < boundary_vertex.size(); ++v)
    if (boundary_vertex[v]) b.push_back(mesh.positions[v]);
  std::vector<bool> out(mesh.positions.size(), true);
  for (size_t v = 0; v < out.size(); ++v)
    for (const auto& p : b)
      if (glm::length(p - mesh.positions[v]) <= margin) {
        out[v] = false;
        break;
      }
  return out;
}

}  // namespace glint::test
