// Scene preparation: the one-time work of a scene (see scene_preparation.h).
#include "glint/render/scene_preparation.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "glint/core/error.h"
#include "glint/core/stopwatch.h"
#include "glint/highlight/principal_frames.h"
#include "glint/image/load_texture.h"
#include "glint/mesh/procedural.h"
#include "glint/render/camera.h"
#include "glint/render/precision.h"
#include "glint/shading/highlight_textures.h"

namespace glint::render {

namespace {

using Clock = std::chrono::steady_clock;

// The fallback reference for umbilic and flat points (curvature_tensor.h): unless the scene
// names one, the camera's right in object space at frame 0. The fallback sets e_max, and the
// projector's up is e_min = normal x e_max, so on a sphere the highlight's up is the camera's
// up: a directional texture stands upright where curvature cannot orient it.
glm::dvec3 default_fallback_reference(const scene::Scene& scene) {
  const glm::dmat3 object_from_world =
      glm::inverse(glm::dmat3(world_from_object(scene.transform, scene.animation, 0)));
  return glm::normalize(object_from_world * camera_right(scene.camera));
}

HighlightResources prepare_highlights(const scene::Scene& scene, const mesh::TriangleMesh& mesh,
                                      ThreadPool& pool) {
  const scene::HighlightDesc& desc = *scene.highlights;
  HighlightResources h;
  auto t0 = Clock::now();
  h.adjacency = mesh::build_adjacency(mesh, pool);
  h.adjacency_ms = ms_since(t0);
  t0 = Clock::now();
  h.search_clusters = highlight::build_search_clusters(mesh);
  h.clusters_ms = ms_since(t0);
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (const glm::dvec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  for (const glm::dvec3& p : mesh.positions)
    h.mesh_radius = std::max(h.mesh_radius, glm::length(p - 0.5 * (lo + hi)));

  t0 = Clock::now();
  curvature::CurvatureOptions options = desc.curvature;
  if (!desc.fallback_reference_given)
    options.fallback_reference = default_fallback_reference(scene);
  h.curvature = curvature::compute_curvature(mesh, h.adjacency, options, pool);
  // Once here rather than in every frame's search (frame_projectors passes the frames as
  // validated): a non-finite value is named by its vertex before the first frame.
  highlight::validate_principal_frames(h.curvature, mesh.vertex_count(), mesh.source);
  h.curvature_ms = ms_since(t0);

  t0 = Clock::now();
  switch (desc.texture.kind) {
    case scene::HighlightTextureDesc::Kind::kCircle:
      h.texture =
          shading::make_builtin_texture(shading::BuiltinTexture::kCircle, desc.texture.size);
      break;
    case scene::HighlightTextureDesc::Kind::kExclamation:
      h.texture =
          shading::make_builtin_texture(shading::BuiltinTexture::kExclamation, desc.texture.size);
      break;
    case scene::HighlightTextureDesc::Kind::kFile:
      h.texture = image::load_texture(desc.texture.file);
      break;
  }
  h.texture_ms = ms_since(t0);
  return h;
}

}  // namespace

PreparedScene prepare_scene(const scene::Scene& scene, ThreadPool& pool) {
  PreparedScene prepared;
  const auto t0 = Clock::now();
  if (scene.mesh.procedural) {
    try {
      prepared.mesh = mesh::make_procedural_mesh(*scene.mesh.procedural, pool);
    } catch (const InputError& e) {  // name the scene, not only the surface
      throw InputError(scene.path.string(), "/mesh", e.what());
    }
  } else {
    prepared.mesh = mesh::load_mesh(scene.mesh.file, &prepared.load_report, pool);
  }
  prepared.load_ms = ms_since(t0);
  check_float_precision(scene, prepared.mesh);  // far from the origin: refuse, not garbage
  if (scene.highlights) prepared.highlights = prepare_highlights(scene, prepared.mesh, pool);
  if (prepared.highlights) {
    const auto& h = *prepared.highlights;
    prepared.preprocess_ms = h.adjacency_ms + h.clusters_ms + h.curvature_ms + h.texture_ms;
  }
  return prepared;
}

}  // namespace glint::render
