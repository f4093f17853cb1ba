#include "glint/shading/surface_shaders.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace glint::shading {

using raster::FragmentBatch;
using raster::Interpolation;
using raster::kMaxVaryings;
using raster::VaryingLayout;

std::vector<ShaderLight> to_shader_lights(const std::vector<Light>& lights) {
  std::vector<ShaderLight> out;
  out.reserve(lights.size());
  for (const Light& l : lights) {
    ShaderLight s;
    switch (l.kind) {
      case LightKind::kDirectional:
        s.vector = glm::vec3(glm::normalize(l.direction));
        break;
      case LightKind::kPoint:
        s.point = true;
        s.vector = glm::vec3(l.position);
        break;
    }
    s.color = l.color;
    out.push_back(s);
  }
  return out;
}

BaseShading::BaseShading(const mesh::TriangleMesh& mesh, const SurfaceUniforms& uniforms)
    : surface_vs_(mesh, uniforms) {
  switch (uniforms.material.model) {
    case ShadingModel::kPhong:
      vs_ = &surface_vs_;
      ps_ = &phong_ps_.emplace(uniforms);
      break;
    case ShadingModel::kGouraud:
      vs_ = &gouraud_vs_.emplace(mesh, uniforms);
      ps_ = &varying_ps_.emplace();
      break;
    case ShadingModel::kCartoon:
      vs_ = &surface_vs_;
      ps_ = &cartoon_ps_.emplace(uniforms);
      break;
  }
}

namespace {
VaryingLayout perspective_varyings(int count) {
  VaryingLayout layout;
  layout.count = count;
  layout.modes.fill(Interpolation::kPerspective);
  return layout;
}

glm::vec3 read3(const float* v) { return glm::vec3(v[0], v[1], v[2]); }
}  // namespace

SurfaceVertexShader::SurfaceVertexShader(const mesh::TriangleMesh& mesh, const SurfaceUniforms& u)
    : mesh_(mesh),
      clip_from_object_(u.clip_from_world * u.world_from_object),
      world_from_object_(u.world_from_object),
      normal_from_object_(glm::transpose(glm::inverse(glm::dmat3(u.world_from_object)))) {}

VaryingLayout SurfaceVertexShader::varyings() const { return perspective_varyings(6); }

void SurfaceVertexShader::shade_vertices(int32_t begin, int32_t end, glm::vec4* clip,
                                         float* varyings) const {
  for (int32_t i = begin; i < end; ++i) {
    const glm::dvec4 p(mesh_.positions[i], 1.0);
    clip[i - begin] = glm::vec4(clip_from_object_ * p);
    const glm::dvec3 w = glm::dvec3(world_from_object_ * p);
    const glm::dvec3 n = glm::normalize(normal_from_object_ * mesh_.normals[i]);
    float* out = varyings + size_t(i - begin) * kMaxVaryings;
    out[0] = float(w.x), out[1] = float(w.y), out[2] = float(w.z);
    out[3] = float(n.x), out[4] = float(n.y), out[5] = float(n.z);
  }
}

GouraudVertexShader::GouraudVertexShader(const mesh::TriangleMesh& mesh, const SurfaceUniforms& u)
    : surface_(mesh, u), uniforms_(u) {}

VaryingLayout GouraudVertexShader::varyings() const { return perspective_varyings(3); }

void GouraudVertexShader::shade_vertices(int32_t begin, int32_t end, glm::vec4* clip,
                                         float* varyings) const {
  surface_.shade_vertices(begin, end, clip, varyings);
  const auto& u = uniforms_;
  for (int32_t i = begin; i < end; ++i) {
    float* v = varyings + size_t(i - begin) * kMaxVaryings;
    const glm::vec3 c = blinn_phong(u.material, u.lights.data(), int(u.lights.size()), u.view,
                                    read3(v), glm::normalize(read3(v + 3)));
    v[0] = c.x, v[1] = c.y, v[2] = c.z;
  }
}

void CartoonPixelShader::shade_pixels(const FragmentBatch& in, glm::vec4* color,
                                      uint8_t* keep) const {
  for (int i = 0; i < in.count; ++i) {
    const float* v = in.varyings + size_t(i) * kMaxVaryings;
    const glm::vec3 c = cartoon(u_.material, u_.lights.data(), int(u_.lights.size()), u_.view,
                                read3(v), glm::normalize(read3(v + 3)));
    color[i] = glm::vec4(c, 1.0f);
    keep[i] = 1;
  }
}

void VaryingColorPixelShader::shade_pixels(const FragmentBatch& in, glm::vec4* color,
                                           uint8_t* keep) const {
  for (int i = 0; i < in.count; ++i) {
    color[i] = glm::vec4(read3(in.varyings + size_t(i) * kMaxVaryings), 1.0f);
    keep[i] = 1;
  }
}

void NormalAovPixelShader::shade_pixels(const FragmentBatch& in, glm::vec4* color,
                                        uint8_t* keep) const {
  for (int i = 0; i < in.count; ++i) {
    color[i] = glm::vec4(glm::normalize(read3(in.varyings + size_t(i) * kMaxVaryings + 3)), 1.0f);
    keep[i] = 1;
  }
}

void SpecularMaskPixelShader::shade_pixels(const FragmentBatch& in, glm::vec4* color,
                                           uint8_t* keep) const {
  const ShaderLight& light = u_.lights[size_t(light_)];
  for (int i = 0; i < in.count; ++i) {
    const float* v = in.varyings + size_t(i) * kMaxVaryings;
    const glm::vec3 p = read3(v), n = glm::normalize(read3(v + 3));
    const glm::vec3 l = light_direction(light, p);
    const glm::vec3 h = glm::normalize(l + view_direction(u_.view, p));
    const bool inside = glm::dot(n, l) > 0.0f && glm::dot(n, h) >= threshold_;
    color[i] = glm::vec4(inside ? 1.0f : 0.0f, 0.0f, 0.0f, 1.0f);
    keep[i] = 1;
  }
}

}  // namespace glint::shading
