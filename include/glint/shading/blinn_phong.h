// glint/shading/blinn_phong.h -- the one lighting function every base shader calls, so
// per-pixel Phong, per-vertex Gouraud and the specular mask agree to the bit on the same
// inputs. Float arithmetic in a fixed order, as a GPU shader would do it.
#pragma once

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "glint/shading/material.h"

namespace glint {

// A light reduced to what a shader needs, in float: for directional lights `vector` is L,
// for point lights the position.
struct ShaderLight {
  bool point = false;
  glm::vec3 vector{0};
  glm::vec3 color{1};
};

inline glm::vec3 light_direction(const ShaderLight& light, const glm::vec3& p) {
  return light.point ? glm::normalize(light.vector - p) : light.vector;
}

inline glm::vec3 view_direction(const ViewPoint& view, const glm::vec3& p) {
  return view.orthographic ? glm::vec3(view.to_eye) : glm::normalize(glm::vec3(view.eye) - p);
}

// Blinn-Phong at world position p with unit normal n (see material.h for the formula).
inline glm::vec3 blinn_phong(const Material& m, const ShaderLight* lights, int light_count,
                             const ViewPoint& view, const glm::vec3& p, const glm::vec3& n) {
  // V is needed only for H, and H only for a specular term.
  const glm::vec3 v = m.k_s != 0.0f ? view_direction(view, p) : glm::vec3(0.0f);
  glm::vec3 c = m.k_a * m.albedo;
  for (int i = 0; i < light_count; ++i) {
    const glm::vec3 l = light_direction(lights[i], p);
    const float n_dot_l = glm::dot(n, l);
    if (n_dot_l <= 0.0f) continue;
    float spec = m.k_s;  // k_s = 0: no specular term (material.h), a signed zero
    if (m.k_s != 0.0f) {
      const glm::vec3 h = glm::normalize(l + v);
      const float n_dot_h = glm::max(glm::dot(n, h), 0.0f);
      spec = m.k_s * std::pow(n_dot_h, m.shininess);
    }
    c += lights[i].color * (m.k_d * n_dot_l * m.albedo + glm::vec3(spec));
  }
  return c;
}

// Lake et al. 2000 cartoon shading (material.h).
inline glm::vec3 cartoon(const Material& m, const ShaderLight* lights, int light_count,
                         const ViewPoint& view, const glm::vec3& p, const glm::vec3& n) {
  const glm::vec3 v = view_direction(view, p);
  glm::vec3 c = m.k_a * m.albedo;
  for (int i = 0; i < light_count; ++i) {
    const glm::vec3 l = light_direction(lights[i], p);
    const float n_dot_l = glm::dot(n, l);
    size_t band = 0;
    while (band < m.ramp.thresholds.size() && n_dot_l >= m.ramp.thresholds[band]) ++band;
    const float tone = band < m.ramp.levels.size() ? m.ramp.levels[band] : 1.0f;
    c += lights[i].color * (m.k_d * tone * m.albedo);
    if (m.cartoon_specular && n_dot_l > 0.0f) {
      const glm::vec3 h = glm::normalize(l + v);
      if (std::pow(glm::max(glm::dot(n, h), 0.0f), m.shininess) >= 0.5f)
        c += lights[i].color * glm::vec3(m.k_s);
    }
  }
  return c;
}

}  // namespace glint
