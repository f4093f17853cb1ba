// tests/stability/support.h -- helpers of the stability suite (docs/stability.md): the
// geometry chain on a hand-made or procedural mesh (adjacency, curvature, frames, specular
// points, projectors), scenes from JSON text rendered whole, finiteness and image distances.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "glint/curvature/curvature_tensor.h"
#include "glint/highlight/projector_set.h"
#include "glint/highlight/specular_points.h"
#include "glint/image/image.h"
#include "glint/mesh/adjacency.h"
#include "glint/mesh/procedural.h"
#include "glint/mesh/vertex_normals.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

namespace glint::stability {

inline bool finite3(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The figure a case measured, one line, so that docs/stability.md can quote it.
#define STABILITY_FIGURE(...)            \
  do {                                   \
    std::printf("figure: " __VA_ARGS__); \
    std::printf("\n");                   \
  } while (0)

// Every output of a curvature field is finite and kappa_max >= kappa_min.
inline bool field_finite(const curvature::CurvatureField& f) {
  for (size_t v = 0; v < f.normal.size(); ++v) {
    if (!finite3(f.normal[v]) || !finite3(f.e_max[v]) || !finite3(f.e_min[v])) return false;
    if (!std::isfinite(f.kappa_max[v]) || !std::isfinite(f.kappa_min[v])) return false;
    if (!std::isfinite(f.anisotropy_weight[v]) || !(f.kappa_max[v] >= f.kappa_min[v])) return false;
  }
  return true;
}

inline highlight::PrincipalFrames frames_of(const curvature::CurvatureField& c) {
  highlight::PrincipalFrames f;
  f.normal = c.normal;
  f.e_max = c.e_max;
  f.e_min = c.e_min;
  f.kappa_max = c.kappa_max;
  f.kappa_min = c.kappa_min;
  return f;
}

inline highlight::PrincipalFrames frames_of(const mesh::ProceduralMesh& pm) {
  highlight::PrincipalFrames f;
  for (const mesh::SurfaceFrame& s : pm.truth) {
    f.normal.push_back(s.normal);
    f.e_max.push_back(s.e_max);
    f.e_min.push_back(s.e_min);
    f.kappa_max.push_back(s.kappa_max);
    f.kappa_min.push_back(s.kappa_min);
  }
  return f;
}

// A mesh taken through the whole geometry chain, as prepare_scene and a frame do it.
struct Chain {
  mesh::TriangleMesh mesh;
  mesh::MeshAdjacency adjacency;
  curvature::CurvatureField curvature;
  highlight::PrincipalFrames frames;
};

inline Chain analyse(mesh::TriangleMesh mesh, const curvature::CurvatureOptions& options = {}) {
  Chain c;
  if (mesh.normals.size() != mesh.positions.size())
    mesh.normals = mesh::angle_weighted_normals(mesh);
  c.mesh = std::move(mesh);
  c.adjacency = mesh::build_adjacency(c.mesh);
  ThreadPool pool(1);
  c.curvature = curvature::compute_curvature(c.mesh, c.adjacency, options, pool);
  c.frames = frames_of(c.curvature);
  return c;
}

inline highlight::ObjectLight directional(glm::dvec3 towards) {
  highlight::ObjectLight l;
  l.kind = highlight::LightKind::kDirectional;
  l.direction = towards;
  return l;
}

inline highlight::ObjectEye orthographic(glm::dvec3 towards) {
  highlight::ObjectEye e;
  e.orthographic = true;
  e.direction = towards;
  return e;
}

inline std::vector<highlight::SpecularPoint> points_of(
    const mesh::TriangleMesh& mesh, const highlight::PrincipalFrames& frames,
    const highlight::ObjectLight& light, const highlight::ObjectEye& eye,
    const highlight::SpecularPointOptions& options = {},
    highlight::SpecularPointStats* stats = nullptr) {
  ThreadPool pool(1);
  return highlight::find_specular_points(mesh, frames, light, eye, options, pool, stats);
}

inline bool point_finite(const highlight::SpecularPoint& p) {
  return finite3(p.position) && finite3(p.normal) && finite3(p.e_max) && finite3(p.e_min) &&
         finite3(p.halfway) && std::isfinite(p.kappa_max) && std::isfinite(p.kappa_min) &&
         std::isfinite(p.alpha) && std::isfinite(p.beta) && std::isfinite(p.gamma) &&
         std::isfinite(p.n_dot_h) && std::isfinite(p.relative_residual);
}

inline bool projector_finite(const highlight::Projector& p) {
  return finite3(p.point) && finite3(p.centre) && finite3(p.right) && finite3(p.up) &&
         finite3(p.axis) && std::isfinite(p.half_right) && std::isfinite(p.half_up) &&
         std::isfinite(p.half_depth) && p.half_right > 0 && p.half_up > 0 && p.half_depth > 0;
}

// A scene from JSON text, prepared and rendered (frame 0, the given AOVs).
struct Rendered {
  scene::Scene scene;
  render::FrameResult result;
};

inline Rendered render_text(const std::string& text, const std::vector<std::string>& aovs = {},
                            int threads = 2) {
  Rendered r{scene::parse_scene(text, "stability.json"), {}};
  ThreadPool pool(threads);
  const render::PreparedScene prepared = render::prepare_scene(r.scene, pool);
  render::FrameRequest request;
  request.aovs = render::parse_aovs(aovs);
  r.result = render::render_frame(r.scene, prepared, request, pool);
  return r;
}

inline bool image_finite(const image::Image& image) {
  return std::all_of(image.pixels.begin(), image.pixels.end(),
                     [](float v) { return std::isfinite(v); });
}

// Largest absolute difference over every channel of two images of the same shape.
inline double max_abs_difference(const image::Image& a, const image::Image& b) {
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size())
    return INFINITY;
  double m = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    m = std::max(m, std::abs(double(a.pixels[i]) - double(b.pixels[i])));
  return m;
}

// A small triangle mesh from positions and triangles (normals computed).
inline mesh::TriangleMesh mesh_of(std::vector<glm::dvec3> positions,
                                  std::vector<std::array<int32_t, 3>> triangles,
                                  const std::string& source) {
  mesh::TriangleMesh m;
  m.positions = std::move(positions);
  m.triangles = std::move(triangles);
  m.source = source;
  m.normals = mesh::angle_weighted_normals(m);
  return m;
}

inline mesh::ProceduralMesh uv_sphere(double radius, int u, int v) {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kSphereUV;
  p.radius = radius;
  p.resolution_u = u;
  p.resolution_v = v;
  return mesh::make_procedural(p);
}

}  // namespace glint::stability
