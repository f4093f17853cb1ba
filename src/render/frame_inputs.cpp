// A frame's inputs resolved from the scene (see frame_inputs.h), and its projectors.
#include "glint/render/frame_inputs.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "glint/core/error.h"

namespace glint::render {

namespace {

highlight::ObjectLight object_light(const shading::Light& l, const glm::dmat4& object_from_world) {
  highlight::ObjectLight o;
  switch (l.kind) {
    case shading::LightKind::kDirectional:
      o.kind = highlight::LightKind::kDirectional;
      o.direction = glm::normalize(glm::dmat3(object_from_world) * l.direction);
      break;
    case shading::LightKind::kPoint:
      o.kind = highlight::LightKind::kPoint;
      o.position = glm::dvec3(object_from_world * glm::dvec4(l.position, 1.0));
      break;
  }
  return o;
}

// The settings of light i (frame_inputs.h, LightInputs::settings).
highlight::HighlightSettings light_settings(const scene::HighlightDesc& desc, size_t light,
                                            const HighlightResources& res) {
  highlight::HighlightSettings s = desc.settings;
  if (desc.light_projector[light]) s.projector = *desc.light_projector[light];
  // A light's own radius bound stands; the scene's "mesh" or "ball" bounds the others (it
  // once overwrote a light's number too, so a per-light radius_bound did nothing unless the
  // scene gave a number as well).
  if (light < desc.light_radius_bound.size() && desc.light_radius_bound[light]) return s;
  switch (desc.radius_bound) {
    case scene::HighlightDesc::RadiusBound::kMesh:
      s.projector.radius_bound = res.mesh_radius;
      break;
    case scene::HighlightDesc::RadiusBound::kBall:
      s.projector.radius_bound = res.curvature.radius_used;
      break;
    case scene::HighlightDesc::RadiusBound::kGiven:  // the number in the scene, as read
      break;
  }
  return s;
}

}  // namespace

FrameInputs frame_inputs(const scene::Scene& scene, const PreparedScene& prepared, int frame,
                         int width, int height) {
  FrameInputs in;
  in.frame = frame;
  in.width = width;
  in.height = height;
  in.world_from_object = world_from_object(scene.transform, scene.animation, frame);
  in.object_from_world = glm::inverse(in.world_from_object);
  const glm::dmat3 object_from_world_dir(in.object_from_world);
  in.camera = camera_matrices(scene.camera, width, height);
  const shading::ViewPoint& view = in.camera.view_point;
  in.eye.orthographic = view.orthographic;
  in.eye.position = glm::dvec3(in.object_from_world * glm::dvec4(view.eye, 1.0));
  in.eye.direction = glm::normalize(object_from_world_dir * view.to_eye);
  in.camera_right = glm::normalize(object_from_world_dir * camera_right(scene.camera));
  const scene::HighlightDesc* desc = scene.highlights ? &*scene.highlights : nullptr;
  GLINT_CHECK(!desc || prepared.highlights);
  if (desc && !desc->fallback_reference_given) in.camera_reference = in.camera_right;
  in.one_per_region = desc && desc->one_per_region;
  if (desc) in.mesh_radius = prepared.highlights->mesh_radius;
  in.lights.reserve(scene.lights.size());
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    LightInputs& l = in.lights.emplace_back();
    l.world = scene.lights[i];
    l.object = object_light(l.world, in.object_from_world);
    if (!desc) continue;
    l.highlights = desc->light_enabled[i];
    l.settings = light_settings(*desc, i, *prepared.highlights);
    if (l.highlights) in.highlight_lights.push_back({int32_t(i), l.object, l.settings});
  }
  return in;
}

highlight::FrameProjectorInput projector_input(const FrameInputs& inputs,
                                               const PreparedScene& prepared,
                                               const highlight::FrameHooks& hooks) {
  GLINT_CHECK(prepared.highlights);
  const HighlightResources& res = *prepared.highlights;
  highlight::FrameProjectorInput input;
  input.mesh = &prepared.mesh;
  input.adjacency = &res.adjacency;
  input.frames = &res.curvature;
  input.lights = inputs.highlight_lights;
  input.eye = inputs.eye;
  input.camera_reference = inputs.camera_reference;
  input.one_per_region = inputs.one_per_region;
  input.frames_validated = true;  // by prepare_highlights, once for every frame
  input.search_clusters = &res.search_clusters;
  input.hooks = hooks;
  return input;
}

void frame_projectors(const FrameInputs& inputs, const PreparedScene& prepared, ThreadPool& pool,
                      highlight::RestrictionWorkspaces& workspaces,
                      std::vector<highlight::HighlightProjector>* out,
                      highlight::FrameProjectorStats* stats, const highlight::FrameHooks& hooks) {
  highlight::frame_projectors(projector_input(inputs, prepared, hooks), pool, workspaces, out,
                              stats);
}

}  // namespace glint::render
