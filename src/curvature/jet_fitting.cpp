// CGAL's jet fitting as a cross-check of the curvature tensor (see jet_fitting.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>
#include <glm/geometric.hpp>

#include "glint/core/error.h"
#include "glint/curvature/jet_fitting.h"

namespace glint::curvature {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Fitting = CGAL::Monge_via_jet_fitting<Kernel>;

// Vertices reached by the tensor's ball walk (within radius, over triangle fans), or by
// `rings` rings; then more rings until `needed` points. Returns the number of extra rings.
int gather(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj, int32_t v,
           bool by_radius, double radius, int rings, size_t needed, std::vector<int32_t>& stamp,
           int32_t epoch, std::vector<int32_t>& out) {
  out.clear();
  out.push_back(v);
  stamp[v] = epoch;
  const glm::dvec3 c = mesh.positions[v];
  const double r2 = radius * radius;
  // One ring step from the vertices out[begin, end).
  auto ring = [&](size_t begin, size_t end, bool radius_test) {
    for (size_t i = begin; i < end; ++i) {
      const int32_t u = out[i];
      for (int32_t j = adj.vertex_triangle_offsets[u]; j < adj.vertex_triangle_offsets[u + 1]; ++j)
        for (int32_t w : mesh.triangles[adj.vertex_triangles[j]]) {
          if (stamp[w] == epoch) continue;
          const glm::dvec3 d = mesh.positions[w] - c;
          if (radius_test && glm::dot(d, d) > r2) continue;
          stamp[w] = epoch;
          out.push_back(w);
        }
    }
  };
  size_t begin = 0;
  if (by_radius) {
    ring(0, 1, true);  // grows as it goes: a breadth-first walk inside the sphere
    for (size_t i = 1; i < out.size(); ++i) ring(i, i + 1, true);
    begin = 0;
  } else {
    for (int k = 0; k < rings; ++k) {
      const size_t end = out.size();
      ring(begin, end, false);
      begin = end;
    }
  }
  int extra = 0;
  begin = 0;
  while (out.size() < needed && extra < 8) {
    const size_t end = out.size();
    ring(begin, end, false);
    begin = end;
    ++extra;
  }
  return extra;
}

glm::dvec3 to_glm(const Kernel::Vector_3& v) { return glm::dvec3(v.x(), v.y(), v.z()); }

}  // namespace

JetFittingField jet_fitting_curvature(const mesh::TriangleMesh& mesh,
                                      const mesh::MeshAdjacency& adj,
                                      const std::vector<glm::dvec3>& vertex_normals,
                                      const JetFittingOptions& options, ThreadPool& pool) {
  GLINT_CHECK(options.degree >= 2 && options.degree <= 4);
  GLINT_CHECK(!options.by_radius || options.radius > 0);
  GLINT_CHECK(vertex_normals.size() == mesh.positions.size());
  const int32_t nv = mesh.vertex_count();
  const size_t needed = static_cast<size_t>((options.degree + 1) * (options.degree + 2) / 2);
  JetFittingField f;
  f.normal.assign(nv, glm::dvec3(0, 0, 1));
  f.e_max.assign(nv, glm::dvec3(1, 0, 0));
  f.e_min.assign(nv, glm::dvec3(0, 1, 0));
  f.kappa_max.assign(nv, 0);
  f.kappa_min.assign(nv, 0);
  f.neighbourhood_size.assign(nv, 0);
  std::vector<uint8_t> skip(nv, 0), enlarged(nv, 0);
  const int64_t grain = std::max<int64_t>(256, (int64_t{nv} + 63) / 64);
  parallel_for(pool, nv, grain, [&](int64_t begin, int64_t end) {
    std::vector<int32_t> stamp(nv, 0), hood;
    std::vector<Kernel::Point_3> points;
    int32_t epoch = 0;
    for (int64_t v = begin; v < end; ++v) {
      f.normal[v] = vertex_normals[v];
      const int extra = gather(mesh, adj, static_cast<int32_t>(v), options.by_radius,
                               options.radius, options.rings, needed, stamp, ++epoch, hood);
      enlarged[v] = extra > 0;
      f.neighbourhood_size[v] = static_cast<int32_t>(hood.size());
      if (hood.size() < needed) {
        skip[v] = static_cast<uint8_t>(JetSkipReason::kTooFewPoints);
        continue;
      }
      // Relative to the vertex: the fit's least squares see lengths of order r, not 1e7.
      points.clear();
      const glm::dvec3 c = mesh.positions[v];
      for (int32_t w : hood) {
        const glm::dvec3 p = mesh.positions[w] - c;
        points.emplace_back(p.x, p.y, p.z);
      }
      Fitting fitting;
      const Fitting::Monge_form monge = fitting(points.begin(), points.end(), options.degree, 2);
      const double cond = fitting.condition_number();
      if (!std::isfinite(cond) || cond > 1e12) {
        skip[v] = static_cast<uint8_t>(JetSkipReason::kIllConditioned);
        continue;
      }
      Fitting::Monge_form m = monge;
      const glm::dvec3 n = vertex_normals[v];
      m.comply_wrt_given_normal(Kernel::Vector_3(n.x, n.y, n.z));
      const double k1 = m.principal_curvatures(0), k2 = m.principal_curvatures(1);
      if (!std::isfinite(k1) || !std::isfinite(k2)) {
        skip[v] = static_cast<uint8_t>(JetSkipReason::kIllConditioned);
        continue;
      }
      // CGAL: z = 1/2 (k1 x^2 + k2 y^2) along the outward normal, k1 >= k2, so the convex
      // curvature is -k and the roles swap.
      f.kappa_max[v] = -k2;
      f.kappa_min[v] = -k1;
      f.normal[v] = glm::normalize(to_glm(m.normal_direction()));
      f.e_max[v] = glm::normalize(to_glm(m.minimal_principal_direction()));
      f.e_min[v] = glm::cross(f.normal[v], f.e_max[v]);
    }
  });
  for (int32_t v = 0; v < nv; ++v) {
    f.enlarged += enlarged[v];
    if (!skip[v]) continue;
    f.skipped.push_back(v);
    f.skip_reasons.push_back(static_cast<JetSkipReason>(skip[v]));
  }
  return f;
}

}  // namespace glint::curvature
