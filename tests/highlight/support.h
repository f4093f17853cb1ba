// Helpers shared by the highlight tests: principal frames from a procedural surface's truth,
// mean edge length, small hand-made meshes.
#pragma once

#include <cmath>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "glint/highlight/principal_frames.h"
#include "glint/highlight/projector_set.h"
#include "glint/mesh/procedural.h"

namespace glint::highlight::test {

inline PrincipalFrames frames_from_truth(const mesh::ProceduralMesh& pm) {
  PrincipalFrames f;
  for (const mesh::SurfaceFrame& s : pm.truth) {
    f.normal.push_back(s.normal);
    f.e_max.push_back(s.e_max);
    f.e_min.push_back(s.e_min);
    f.kappa_max.push_back(s.kappa_max);
    f.kappa_min.push_back(s.kappa_min);
  }
  return f;
}

// Frames of a flat surface with normal n everywhere (kappa = 0).
inline PrincipalFrames flat_frames(const mesh::TriangleMesh& mesh, glm::dvec3 n) {
  PrincipalFrames f;
  n = glm::normalize(n);
  const glm::dvec3 a = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 e_max = glm::normalize(a - glm::dot(a, n) * n);
  for (int32_t i = 0; i < mesh.vertex_count(); ++i) {
    f.normal.push_back(n);
    f.e_max.push_back(e_max);
    f.e_min.push_back(glm::cross(n, e_max));
    f.kappa_max.push_back(0);
    f.kappa_min.push_back(0);
  }
  return f;
}

// frame_projectors for `lights` (indices 0, 1, ...), all with the same settings, no camera
// orientation and no region filter.
inline std::vector<HighlightProjector> all_projectors(
    const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adjacency,
    const PrincipalFrames& frames, const std::vector<ObjectLight>& lights, const ObjectEye& eye,
    const HighlightSettings& settings, ThreadPool& pool, RestrictionWorkspaces& workspaces) {
  std::vector<FrameLight> frame_lights;
  for (size_t i = 0; i < lights.size(); ++i)
    frame_lights.push_back({int32_t(i), lights[i], settings});
  FrameProjectorInput input;
  input.mesh = &mesh;
  input.adjacency = &adjacency;
  input.frames = &frames;
  input.lights = frame_lights;
  input.eye = eye;
  std::vector<HighlightProjector> out;
  frame_projectors(input, pool, workspaces, &out);
  return out;
}

inline double mean_edge(const mesh::TriangleMesh& m) {
  double sum = 0;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      sum += glm::distance(m.positions[t[k]], m.positions[t[(k + 1) % 3]]);
  return sum / (3.0 * m.triangle_count());
}

inline mesh::ProceduralMesh sphere(double radius, int u, int v) {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kSphereUV;
  p.radius = radius;
  p.resolution_u = u;
  p.resolution_v = v;
  return mesh::make_procedural(p);
}

inline mesh::ProceduralMesh ellipsoid(glm::dvec3 radii, int u, int v) {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kEllipsoid;
  p.radii = radii;
  p.resolution_u = u;
  p.resolution_v = v;
  return mesh::make_procedural(p);
}

inline mesh::ProceduralMesh plane(double size, int res) {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kPlane;
  p.size = size;
  p.resolution_u = res;
  p.resolution_v = res;
  return mesh::make_procedural(p);
}

// A directional light towards d, an orthographic eye towards d (object space, need not be unit).
inline ObjectLight directional(glm::dvec3 d) {
  ObjectLight l;
  l.kind = LightKind::kDirectional;
  l.direction = d;
  return l;
}

inline ObjectEye orthographic(glm::dvec3 d) {
  ObjectEye e;
  e.orthographic = true;
  e.direction = d;
  return e;
}

inline bool finite3(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Two searches' points, bit for bit: the same count and every field of each (the searches
// compared give the same points by construction: the bound, the lanes, the clusters).
inline void check_same_points(const std::vector<SpecularPoint>& a,
                              const std::vector<SpecularPoint>& b) {
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].triangle == b[i].triangle);
    CHECK(a[i].alpha == b[i].alpha);
    CHECK(a[i].beta == b[i].beta);
    CHECK(a[i].gamma == b[i].gamma);
    CHECK(a[i].position == b[i].position);
    CHECK(a[i].normal == b[i].normal);
    CHECK(a[i].e_max == b[i].e_max);
    CHECK(a[i].e_min == b[i].e_min);
    CHECK(a[i].kappa_max == b[i].kappa_max);
    CHECK(a[i].kappa_min == b[i].kappa_min);
    CHECK(a[i].halfway == b[i].halfway);
    CHECK(a[i].n_dot_h == b[i].n_dot_h);
    CHECK(a[i].relative_residual == b[i].relative_residual);
    CHECK(a[i].merged == b[i].merged);
  }
}

// Two searches' counters, each of the triangles' outcomes and of the merge, equal; the
// counters of how the search got there (residual_cluster, halfway_vertices, the times) aside.
inline void check_same_outcomes(const SpecularPointStats& a, const SpecularPointStats& b) {
  CHECK(a.triangles == b.triangles);
  CHECK(a.degenerate_halfway == b.degenerate_halfway);
  CHECK(a.rank_deficient == b.rank_deficient);
  CHECK(a.outside == b.outside);
  CHECK(a.residual_rejected == b.residual_rejected);
  CHECK(a.residual_bound == b.residual_bound);
  CHECK(a.candidates == b.candidates);
  CHECK(a.ridge_candidates == b.ridge_candidates);
  CHECK(a.merged_away == b.merged_away);
  CHECK(a.facing_rejected == b.facing_rejected);
  CHECK(a.points == b.points);
}

}  // namespace glint::highlight::test
