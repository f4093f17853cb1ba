#include "glint/render/camera.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace glint::render {

CameraMatrices camera_matrices(const scene::CameraDesc& c, int width, int height) {
  CameraMatrices m;
  const double aspect = double(width) / double(height);
  m.view_from_world = glm::lookAtRH(c.position, c.target, c.up);
  switch (c.projection) {
    case scene::Projection::kPerspective:
      m.clip_from_view =
          glm::perspectiveRH_ZO(glm::radians(c.fov_y_degrees), aspect, c.near, c.far);
      m.view_point.orthographic = false;
      break;
    case scene::Projection::kOrthographic: {
      const double h = 0.5 * c.ortho_height, w = h * aspect;
      m.clip_from_view = glm::orthoRH_ZO(-w, w, -h, h, c.near, c.far);
      m.view_point.orthographic = true;
      break;
    }
  }
  m.clip_from_world = m.clip_from_view * m.view_from_world;
  m.view_point.eye = c.position;
  m.view_point.to_eye = glm::normalize(c.position - c.target);
  return m;
}

glm::dvec3 camera_right(const scene::CameraDesc& c) {
  return glm::normalize(glm::cross(c.target - c.position, c.up));
}

glm::dmat4 world_from_object(const scene::ObjectTransform& t, const scene::Animation& a,
                             int frame) {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), t.translate);
  const double spin = a.degrees_per_frame * frame;
  if (spin != 0.0) m = glm::rotate(m, glm::radians(spin), a.axis);
  if (t.rotate_degrees != 0.0) m = glm::rotate(m, glm::radians(t.rotate_degrees), t.rotate_axis);
  return glm::scale(m, glm::dvec3(t.scale));
}

}  // namespace glint::render
