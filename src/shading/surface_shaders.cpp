#include "glint/shading/surface_shaders.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
// The AVX2 build of the Phong lane kernel needs GCC on x86-64 (its target pragma).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define GLINT_AVX2_SHADERS 1
#include <immintrin.h>
#else
#define GLINT_AVX2_SHADERS 0
#endif

namespace glint {

using raster::FragmentBatch;
using raster::Interpolation;
using raster::kMaxVaryings;
using raster::VaryingLayout;

std::vector<ShaderLight> to_shader_lights(const std::vector<Light>& lights) {
  std::vector<ShaderLight> out;
  out.reserve(lights.size());
  for (const Light& l : lights) {
    ShaderLight s;
    s.point = l.kind == LightKind::kPoint;
    s.vector = s.point ? glm::vec3(l.position) : glm::vec3(glm::normalize(l.direction));
    s.color = l.color;
    out.push_back(s);
  }
  return out;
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

SurfaceVertexShader::SurfaceVertexShader(const TriangleMesh& mesh, const SurfaceUniforms& u)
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

GouraudVertexShader::GouraudVertexShader(const TriangleMesh& mesh, const SurfaceUniforms& u)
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

#if defined(__SSE2__)
namespace {

// The lane kernel, four SSE2 lanes wide.
namespace sse2 {
struct Lanes {
  using F = __m128;
  static constexpr int kWidth = 4;
  static F load(const float* p) { return _mm_load_ps(p); }
  static void store(float* p, F v) { _mm_store_ps(p, v); }
  static F set1(float x) { return _mm_set1_ps(x); }
  static F zero() { return _mm_setzero_ps(); }
  static F add(F a, F b) { return _mm_add_ps(a, b); }
  static F sub(F a, F b) { return _mm_sub_ps(a, b); }
  static F mul(F a, F b) { return _mm_mul_ps(a, b); }
  static F div(F a, F b) { return _mm_div_ps(a, b); }
  static F sqrt(F a) { return _mm_sqrt_ps(a); }
  static F cmpnle(F a, F b) { return _mm_cmpnle_ps(a, b); }  // !(a <= b): true for NaN
  static int movemask(F a) { return _mm_movemask_ps(a); }
  static F select(F mask, F a, F b) {  // mask ? a : b
    return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
  }
};
#include "phong_soa_kernel.inc"
}  // namespace sse2

#if GLINT_AVX2_SHADERS
// The same kernel eight AVX2 lanes wide, for CPUs that have AVX2 (best_vector_isa).
#pragma GCC push_options
#pragma GCC target("avx2")
namespace avx2 {
struct Lanes {
  using F = __m256;
  static constexpr int kWidth = 8;
  static F load(const float* p) { return _mm256_load_ps(p); }
  static void store(float* p, F v) { _mm256_store_ps(p, v); }
  static F set1(float x) { return _mm256_set1_ps(x); }
  static F zero() { return _mm256_setzero_ps(); }
  static F add(F a, F b) { return _mm256_add_ps(a, b); }
  static F sub(F a, F b) { return _mm256_sub_ps(a, b); }
  static F mul(F a, F b) { return _mm256_mul_ps(a, b); }
  static F div(F a, F b) { return _mm256_div_ps(a, b); }
  static F sqrt(F a) { return _mm256_sqrt_ps(a); }
  static F cmpnle(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_NLE_UQ); }  // as cmpnleps
  static int movemask(F a) { return _mm256_movemask_ps(a); }
  static F select(F mask, F a, F b) { return _mm256_blendv_ps(b, a, mask); }
};
#include "phong_soa_kernel.inc"
}  // namespace avx2
#pragma GCC pop_options
#endif

void shade_phong_soa(const SurfaceUniforms& u, const FragmentBatch& in, glm::vec4* color) {
  const float eye[3] = {float(u.view.eye.x), float(u.view.eye.y), float(u.view.eye.z)};
  const float to_eye[3] = {float(u.view.to_eye.x), float(u.view.to_eye.y), float(u.view.to_eye.z)};
  const ShaderLight* lights = u.lights.data();
  const int light_count = int(u.lights.size());
#if GLINT_AVX2_SHADERS
  if (in.isa == VectorIsa::kAvx2)
    return avx2::shade(u.material, lights, light_count, u.view.orthographic, eye, to_eye, in,
                       color);
#endif
  sse2::shade(u.material, lights, light_count, u.view.orthographic, eye, to_eye, in, color);
}

}  // namespace
#endif

raster::VaryingStorage PhongPixelShader::varying_storage() const {
#if defined(__SSE2__)
  return raster::VaryingStorage::kSoA;
#else
  return raster::VaryingStorage::kAoS;
#endif
}

void PhongPixelShader::shade_pixels(const FragmentBatch& in, glm::vec4* color,
                                    uint8_t* keep) const {
#if defined(__SSE2__)
  if (in.varyings_soa) {
    shade_phong_soa(u_, in, color);
    for (int i = 0; i < in.count; ++i) keep[i] = 1;
    return;
  }
#endif
  for (int i = 0; i < in.count; ++i) {
    const float* v = in.varyings + size_t(i) * kMaxVaryings;
    const glm::vec3 c = blinn_phong(u_.material, u_.lights.data(), int(u_.lights.size()), u_.view,
                                    read3(v), glm::normalize(read3(v + 3)));
    color[i] = glm::vec4(c, 1.0f);
    keep[i] = 1;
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

}  // namespace glint
