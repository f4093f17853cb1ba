#include "glint/mesh/vertex_normals.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "glint/core/error.h"

namespace glint::mesh {

namespace {

bool finite_nonzero(const glm::dvec3& v) {
  const double l = glm::length(v);
  return std::isfinite(l) && l > 0.0;
}

}  // namespace

namespace {

// The interior angle of triangle p at corner k. atan2 of |a x b| and a.b is accurate for
// angles near 0 and pi, unlike acos.
double corner_angle(const glm::dvec3 p[3], int k) {
  const glm::dvec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// The sums and the normals. angles: 3 per triangle computed beforehand (the same expression,
// so the same bits), or null to compute each here.
std::vector<glm::dvec3> normals_from(const TriangleMesh& mesh, const std::vector<double>* angles,
                                     std::vector<int32_t>* fallback_vertices) {
  const size_t nv = mesh.positions.size();
  std::vector<glm::dvec3> angle_sum(nv, glm::dvec3(0.0));
  std::vector<glm::dvec3> area_sum(nv, glm::dvec3(0.0));
  // One sequential pass in face order: the sums are bit-identical run to run.
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) GLINT_CHECK(t[k] >= 0 && static_cast<size_t>(t[k]) < nv);
    const glm::dvec3 p[3] = {mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]};
    const glm::dvec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double len = glm::length(cross);
    for (int k = 0; k < 3; ++k) area_sum[t[k]] += cross;
    if (!(len > 0.0) || !std::isfinite(len)) continue;  // zero-area face: no direction
    const glm::dvec3 n = cross / len;
    for (int k = 0; k < 3; ++k) {
      const double angle = angles ? (*angles)[3 * f + k] : corner_angle(p, k);
      angle_sum[t[k]] += angle * n;
    }
  }
  if (fallback_vertices) fallback_vertices->clear();
  std::vector<glm::dvec3> normals(nv);
  for (size_t v = 0; v < nv; ++v) {
    // Relative threshold: faces that (nearly) cancel leave only rounding noise behind.
    if (finite_nonzero(angle_sum[v]) && glm::length(angle_sum[v]) > 1e-12) {
      normals[v] = glm::normalize(angle_sum[v]);
      continue;
    }
    normals[v] = finite_nonzero(area_sum[v]) ? glm::normalize(area_sum[v]) : glm::dvec3(0, 0, 1);
    if (fallback_vertices) fallback_vertices->push_back(static_cast<int32_t>(v));
  }
  return normals;
}

}  // namespace

std::vector<glm::dvec3> angle_weighted_normals(const TriangleMesh& mesh,
                                               std::vector<int32_t>* fallback_vertices) {
  return normals_from(mesh, nullptr, fallback_vertices);
}

std::vector<glm::dvec3> angle_weighted_normals(const TriangleMesh& mesh, ThreadPool& pool,
                                               std::vector<int32_t>* fallback_vertices) {
  const size_t nf = mesh.triangles.size(), nv = mesh.positions.size();
  std::vector<double> angles(3 * nf);
  // Chunks of a fixed size: each triangle's angles are its own, whatever thread takes them.
  parallel_for(pool, static_cast<int64_t>(nf), 16384, [&](int64_t begin, int64_t end) {
    for (int64_t f = begin; f < end; ++f) {
      const auto& t = mesh.triangles[f];
      bool in_range = true;  // out of range: the sums' pass throws for it
      for (int k = 0; k < 3; ++k) in_range &= t[k] >= 0 && static_cast<size_t>(t[k]) < nv;
      if (!in_range) continue;
      const glm::dvec3 p[3] = {mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]};
      for (int k = 0; k < 3; ++k) angles[3 * f + k] = corner_angle(p, k);
    }
  });
  return normals_from(mesh, &angles, fallback_vertices);
}

}  // namespace glint::mesh
