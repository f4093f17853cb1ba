// glint/shading/blinn_phong.h -- the one lighting function every base shader calls, so
// per-pixel Phong, per-vertex Gouraud and the specular mask agree to the bit on the same
// inputs. Float arithmetic in a fixed order, as a GPU shader would do it (the double
// instantiation of blinn_phong_in is the precision study's, docs/stability.md).
#pragma once

#include <cmath>
#include <type_traits>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "glint/shading/material.h"
#include "glint/shading/specular_power.h"

namespace glint::shading {

// A light reduced to what a shader needs, in float: for directional lights `vector` is L,
// for point lights the position.
struct ShaderLight {
  bool point = false;
  glm::vec3 vector{0};
  glm::vec3 color{1};
};

// The per-fragment arithmetic in Real: float is the reference (every shader below); double
// exists for the precision study only (surface_shaders.h, GLINT_BASE_PASS_DOUBLE), where the
// same operations in the same order run on the float inputs widened to double.
template <typename Real>
glm::vec<3, Real> light_direction_in(const ShaderLight& light, const glm::vec<3, Real>& p) {
  using V3 = glm::vec<3, Real>;
  return light.point ? glm::normalize(V3(light.vector) - p) : V3(light.vector);
}

template <typename Real>
glm::vec<3, Real> view_direction_in(const ViewPoint& view, const glm::vec<3, Real>& p) {
  using V3 = glm::vec<3, Real>;
  return view.orthographic ? V3(view.to_eye) : glm::normalize(V3(view.eye) - p);
}

// Blinn-Phong at world position p with unit normal n (see material.h for the formula).
template <typename Real>
glm::vec<3, Real> blinn_phong_in(const Material& m, const ShaderLight* lights, int light_count,
                                 const ViewPoint& view, const glm::vec<3, Real>& p,
                                 const glm::vec<3, Real>& n) {
  using V3 = glm::vec<3, Real>;
  const V3 albedo(m.albedo);
  // V is needed only for H, and H only for a specular term.
  const V3 v = m.k_s != 0.0f ? view_direction_in<Real>(view, p) : V3(Real(0));
  V3 c = Real(m.k_a) * albedo;
  for (int i = 0; i < light_count; ++i) {
    const V3 l = light_direction_in<Real>(lights[i], p);
    const Real n_dot_l = glm::dot(n, l);
    if (n_dot_l <= Real(0)) continue;
    Real spec = Real(m.k_s);  // k_s = 0: no specular term (material.h), a signed zero
    if (m.k_s != 0.0f) {
      const V3 h = glm::normalize(l + v);
      const Real n_dot_h = glm::max(glm::dot(n, h), Real(0));
      // float: glint's own power (specular_power.h), the Phong lanes' bits; double (the
      // precision study): std::pow.
      if constexpr (std::is_same_v<Real, float>)
        spec = m.k_s * specular_power(n_dot_h, m.shininess);
      else
        spec = Real(m.k_s) * std::pow(n_dot_h, Real(m.shininess));
    }
    c += V3(lights[i].color) * (Real(m.k_d) * n_dot_l * albedo + V3(spec));
  }
  return c;
}

inline glm::vec3 light_direction(const ShaderLight& light, const glm::vec3& p) {
  return light_direction_in<float>(light, p);
}

inline glm::vec3 view_direction(const ViewPoint& view, const glm::vec3& p) {
  return view_direction_in<float>(view, p);
}

inline glm::vec3 blinn_phong(const Material& m, const ShaderLight* lights, int light_count,
                             const ViewPoint& view, const glm::vec3& p, const glm::vec3& n) {
  return blinn_phong_in<float>(m, lights, light_count, view, p, n);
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
      if (specular_power(glm::max(glm::dot(n, h), 0.0f), m.shininess) >= 0.5f)
        c += lights[i].color * glm::vec3(m.k_s);
    }
  }
  return c;
}

}  // namespace glint::shading
