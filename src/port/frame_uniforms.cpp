// The frame's uniform block from the frame's inputs (see the header).
#include "glint/port/frame_uniforms.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace glint::port {

FrameUniforms frame_uniforms(const scene::Scene& scene, const render::FrameInputs& in) {
  const glm::dmat3 normal = glm::transpose(glm::inverse(glm::dmat3(in.world_from_object)));
  const shading::Material& m = scene.material;
  const shading::ViewPoint& view = in.camera.view_point;
  FrameUniforms u;
  u.clip_from_object = glm::mat4(in.camera.clip_from_world * in.world_from_object);
  u.world_from_object = glm::mat4(in.world_from_object);
  for (int k = 0; k < 3; ++k) u.normal_from_object[k] = glm::vec4(glm::vec3(normal[k]), 0.0f);
  u.light_count = int32_t(in.lights.size());
  for (size_t i = 0; i < in.lights.size(); ++i) {
    const shading::Light& l = in.lights[i].world;
    switch (l.kind) {
      case shading::LightKind::kPoint:
        u.light_point[i].value = 1;
        u.light_vector[i].value = glm::vec3(l.position);
        break;
      case shading::LightKind::kDirectional:
        u.light_vector[i].value = glm::vec3(glm::normalize(l.direction));
        break;
    }
    u.light_color[i].value = l.color;
  }
  u.orthographic = view.orthographic ? 1 : 0;
  u.eye_world = glm::vec3(view.eye);
  u.to_eye = glm::vec3(view.to_eye);
  u.albedo = m.albedo;
  u.k_a = m.k_a;
  u.k_d = m.k_d;
  u.k_s = m.k_s;
  u.shininess = m.shininess;
  u.ramp_count = int32_t(m.ramp.thresholds.size());
  for (size_t i = 0; i < m.ramp.thresholds.size(); ++i)
    u.ramp_threshold[i].value = m.ramp.thresholds[i];
  for (int i = 0; i <= kMaxRampThresholds; ++i)
    u.ramp_level[i].value = size_t(i) < m.ramp.levels.size() ? m.ramp.levels[size_t(i)] : 1.0f;
  u.cartoon_specular = m.cartoon_specular ? 1 : 0;
  return u;
}

}  // namespace glint::port
