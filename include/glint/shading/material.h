// glint/shading/material.h -- surface and light descriptions for the base shading.
//
// Conventions
//  - World space, right-handed, y up. Colours are linear RGB, not sRGB.
//  - A directional light's `direction` points from the surface TO the light (it is L).
//    A point light has a position; its L is normalize(position - p) per vertex or pixel.
//    No distance falloff: the paper's scenes have none, and a reference should not invent it.
//  - Blinn-Phong: colour = k_a * albedo
//                        + sum_lights color * (k_d * albedo * max(N.L, 0)
//                                              + k_s * max(N.H, 0)^n * [N.L > 0]),
//    H = normalize(L + V), V from the surface to the eye (orthographic: the constant
//    direction to the camera). The [N.L > 0] factor keeps the highlight off the unlit side.
//    With k_s = 0 (every stylized-highlight scene: the projected texture stands for the
//    highlight) the specular term is left out, H included: it is k_s itself, a signed zero,
//    which is what k_s * max(N.H, 0)^n gives wherever H is defined; where it is not (L = -V)
//    the colour stays finite instead of becoming NaN.
//  - Cartoon (Lake et al. 2000): the diffuse term is replaced by a step function of N.L:
//    `levels[i]` for thresholds[i-1] <= N.L < thresholds[i] (levels has one more entry than
//    thresholds); specular is off unless `cartoon_specular` is set, in which case a hard
//    step at N.H^n >= 0.5 adds k_s.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace glint::shading {

enum class ShadingModel { kPhong, kGouraud, kCartoon };

struct CartoonRamp {
  std::vector<float> thresholds = {0.15f, 0.6f};    // increasing, in N.L
  std::vector<float> levels = {0.25f, 0.6f, 1.0f};  // thresholds.size() + 1 diffuse factors
};

struct Material {
  ShadingModel model = ShadingModel::kPhong;
  glm::vec3 albedo = glm::vec3(0.8f, 0.3f, 0.2f);
  float k_a = 0.1f, k_d = 0.7f, k_s = 0.5f;
  float shininess = 40.0f;  // Blinn-Phong exponent n
  CartoonRamp ramp;
  bool cartoon_specular = false;
};

// The kind of a world-space light, as the shaders see it. highlight::LightKind
// (highlight/specular_points.h) is the same light in the mesh's object space, a type of its
// own because highlight comes before shading in the graph (and may not include it);
// render::frame_inputs maps one to the other per frame (render/frame_inputs.h).
enum class LightKind : uint8_t { kDirectional, kPoint };

struct Light {
  LightKind kind = LightKind::kDirectional;
  glm::dvec3 direction = glm::dvec3(0.57735026918962573);  // world, unit, towards the light
  glm::dvec3 position = glm::dvec3(0, 5, 5);               // world (point lights)
  glm::vec3 color = glm::vec3(1.0f);                       // linear RGB radiance scale
};

// Where the eye is, as the shading needs it (world space).
struct ViewPoint {
  bool orthographic = false;
  glm::dvec3 eye = glm::dvec3(0, 0, 4);     // perspective: the eye position
  glm::dvec3 to_eye = glm::dvec3(0, 0, 1);  // orthographic: unit direction to the eye
};

}  // namespace glint::shading
