// ports/vk/interim_frame.cpp -- INTERIM (see the header): the frame's CPU side.
#include "vk/interim_frame.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "glint/port/projector.h"
#include "glint/render/camera.h"

namespace glint_vk {

glint::highlight::ProjectorParams light_projector_params(
    const glint::scene::Scene& scene, const glint::render::PreparedScene& prepared, size_t light) {
  using RadiusBound = glint::scene::HighlightDesc::RadiusBound;
  const glint::scene::HighlightDesc& desc = *scene.highlights;
  glint::highlight::ProjectorParams p = desc.settings.projector;
  if (desc.light_projector[light]) p = *desc.light_projector[light];
  switch (desc.radius_bound) {
    case RadiusBound::kMesh:
      p.radius_bound = prepared.highlights->mesh_radius;
      break;
    case RadiusBound::kBall:
      p.radius_bound = prepared.highlights->curvature.radius_used;
      break;
    case RadiusBound::kGiven:
      break;
  }
  return p;
}

glm::dmat4 projector_clip_from_object(const glint::highlight::SpecularPoint& point,
                                      const glint::highlight::ProjectorParams& params) {
  return glint::port::projector_clip_from_object(point, params);
}

FrameSource::FrameSource(const glint::scene::Scene& scene)
    : scene_(scene), pool(0), prepared(glint::render::prepare_scene(scene, pool)) {}

FrameSource::~FrameSource() { glint::highlight::recycle_projectors(&out_, walks_); }

const std::vector<glint::highlight::HighlightProjector>& FrameSource::frame(int frame) {
  using namespace glint;
  highlight::recycle_projectors(&out_, walks_);
  if (!scene_.highlights) return out_;
  const scene::HighlightDesc& desc = *scene_.highlights;
  const render::HighlightResources& res = *prepared.highlights;
  const glm::dmat4 object_from_world =
      glm::inverse(render::world_from_object(scene_.transform, scene_.animation, frame));
  const glm::dmat3 dir(object_from_world);
  const scene::CameraDesc& c = scene_.camera;
  highlight::FrameProjectorInput in;
  in.mesh = &prepared.mesh;
  in.adjacency = &res.adjacency;
  in.frames = &res.curvature;
  in.eye.orthographic = c.projection == scene::Projection::kOrthographic;
  in.eye.position = glm::dvec3(object_from_world * glm::dvec4(c.position, 1.0));
  in.eye.direction = glm::normalize(dir * glm::normalize(c.position - c.target));
  if (!desc.fallback_reference_given)
    in.camera_reference =
        glm::normalize(dir * glm::normalize(glm::cross(c.target - c.position, c.up)));
  in.one_per_region = desc.one_per_region;
  lights_.clear();
  for (size_t i = 0; i < scene_.lights.size(); ++i) {
    if (!desc.light_enabled[i]) continue;
    const shading::Light& l = scene_.lights[i];
    highlight::FrameLight fl;
    fl.index = int32_t(i);
    switch (l.kind) {
      case shading::LightKind::kPoint:
        fl.light.kind = highlight::LightKind::kPoint;
        fl.light.position = glm::dvec3(object_from_world * glm::dvec4(l.position, 1.0));
        break;
      case shading::LightKind::kDirectional:
        fl.light.kind = highlight::LightKind::kDirectional;
        fl.light.direction = glm::normalize(dir * l.direction);
        break;
    }
    fl.settings = desc.settings;
    fl.settings.projector = light_projector_params(scene_, prepared, i);
    lights_.push_back(fl);
  }
  in.lights = lights_;
  highlight::frame_projectors(in, pool, walks_, &out_);
  return out_;
}

}  // namespace glint_vk
