#include "glint/shading/surface_shaders.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#endif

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
      if (phong_reads_position(uniforms)) {
        vs_ = &surface_vs_;
        ps_ = &phong_ps_.emplace(uniforms);
      } else {
        vs_ = &normal_vs_.emplace(mesh, uniforms, SurfaceVaryings::kNormal);
        ps_ = &phong_ps_.emplace(uniforms, SurfaceVaryings::kNormal);
      }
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

bool phong_reads_position(const SurfaceUniforms& u) {
  if (u.material.k_s != 0.0f && !u.view.orthographic) return true;  // V = normalize(eye - p)
  for (const ShaderLight& l : u.lights)
    if (l.point) return true;  // L = normalize(position - p)
  return false;
}

SurfaceVertexShader::SurfaceVertexShader(const mesh::TriangleMesh& mesh, const SurfaceUniforms& u,
                                         SurfaceVaryings layout)
    : mesh_(mesh),
      clip_from_object_(u.clip_from_world * u.world_from_object),
      world_from_object_(u.world_from_object),
      normal_from_object_(glm::transpose(glm::inverse(glm::dmat3(u.world_from_object)))),
      isa_(u.isa),
      layout_(layout) {}

VaryingLayout SurfaceVertexShader::varyings() const {
  switch (layout_) {
    case SurfaceVaryings::kPositionAndNormal:
      return perspective_varyings(6);
    case SurfaceVaryings::kNormal:
      return perspective_varyings(3);
  }
  return perspective_varyings(6);
}

namespace {

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// SurfaceVertexShader::shade_vertices four vertices a time: every value below is four
// vertices' in a 4-lane double, made by the operations glm's scalar code does, in its order
// (mat4 * vec4: (m0 x + m1 y) + (m2 z + m3 w); mat3 * vec3 per row: (a x + b y) + c z;
// normalize: v * (1 / sqrt((x x + y y) + z z))), so each lane gives the scalar loop's bits
// (intrinsics are never contracted into FMAs). Returns the first vertex it did not do.
// with_position: the world position in varyings 0..2 and the normal in 3..5; else the normal
// alone in 0..2 (SurfaceVaryings).
__attribute__((target("avx2"))) int32_t shade_vertices_avx2(
    const glm::dmat4& clip_m, const glm::dmat4& world_m, const glm::dmat3& normal_m,
    const glm::dvec3* positions, const glm::dvec3* normals, int32_t begin, int32_t end,
    bool with_position, glm::vec4* clip, float* varyings) {
  const __m256d one = _mm256_set1_pd(1.0);
  auto lanes = [&](const glm::dvec3* v, int c) __attribute__((target("avx2"))) {
    return _mm256_setr_pd(v[0][c], v[1][c], v[2][c], v[3][c]);
  };
  auto bc = [&](double v) __attribute__((target("avx2"))) { return _mm256_set1_pd(v); };
  // Capturing lambdas: a captureless one also gets a function-pointer conversion, built
  // without the target (GCC -Wpsabi). Row r of m * (x, y, z, 1), as glm's mat4 * vec4 makes it.
  auto row4 = [&](const glm::dmat4& m, int r, __m256d x, __m256d y, __m256d z)
      __attribute__((target("avx2"))) {
    const __m256d a0 = _mm256_add_pd(_mm256_mul_pd(bc(m[0][r]), x), _mm256_mul_pd(bc(m[1][r]), y));
    const __m256d a1 =
        _mm256_add_pd(_mm256_mul_pd(bc(m[2][r]), z), _mm256_mul_pd(bc(m[3][r]), one));
    return _mm256_add_pd(a0, a1);
  };
  int32_t i = begin;
  for (; i + 4 <= end; i += 4) {
    const __m256d x = lanes(positions + i, 0), y = lanes(positions + i, 1),
                  z = lanes(positions + i, 2);
    // Clip position: four rows, then transposed to the four vertices' vec4.
    __m128 c0 = _mm256_cvtpd_ps(row4(clip_m, 0, x, y, z));
    __m128 c1 = _mm256_cvtpd_ps(row4(clip_m, 1, x, y, z));
    __m128 c2 = _mm256_cvtpd_ps(row4(clip_m, 2, x, y, z));
    __m128 c3 = _mm256_cvtpd_ps(row4(clip_m, 3, x, y, z));
    _MM_TRANSPOSE4_PS(c0, c1, c2, c3);
    float* out_clip = &clip[i - begin].x;
    _mm_storeu_ps(out_clip, c0), _mm_storeu_ps(out_clip + 4, c1);
    _mm_storeu_ps(out_clip + 8, c2), _mm_storeu_ps(out_clip + 12, c3);
    // World position (with_position) and normal.
    alignas(16) float v[6][4];
    if (with_position)
      for (int r = 0; r < 3; ++r) _mm_store_ps(v[r], _mm256_cvtpd_ps(row4(world_m, r, x, y, z)));
    const __m256d nx = lanes(normals + i, 0), ny = lanes(normals + i, 1),
                  nz = lanes(normals + i, 2);
    __m256d n[3];
    for (int r = 0; r < 3; ++r)
      n[r] = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(bc(normal_m[0][r]), nx),
                                         _mm256_mul_pd(bc(normal_m[1][r]), ny)),
                           _mm256_mul_pd(bc(normal_m[2][r]), nz));
    const __m256d dot =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(n[0], n[0]), _mm256_mul_pd(n[1], n[1])),
                      _mm256_mul_pd(n[2], n[2]));
    const __m256d inv = _mm256_div_pd(one, _mm256_sqrt_pd(dot));
    for (int r = 0; r < 3; ++r) _mm_store_ps(v[3 + r], _mm256_cvtpd_ps(_mm256_mul_pd(n[r], inv)));
    const int first = with_position ? 0 : 3, count = 6 - first;
    for (int k = 0; k < 4; ++k) {
      float* out = varyings + size_t(i - begin + k) * size_t(count);
      for (int r = first; r < 6; ++r) out[r - first] = v[r][k];
    }
  }
  return i;
}
#endif

}  // namespace

void SurfaceVertexShader::shade_vertices(int32_t begin, int32_t end, glm::vec4* clip,
                                         float* varyings) const {
  int32_t i = begin;
  const bool with_position = layout_ == SurfaceVaryings::kPositionAndNormal;
  const size_t count = with_position ? 6 : 3;  // varyings(), packed
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  if (isa_ == VectorIsa::kAvx2)
    i = shade_vertices_avx2(clip_from_object_, world_from_object_, normal_from_object_,
                            mesh_.positions.data(), mesh_.normals.data(), begin, end, with_position,
                            clip, varyings);
#endif
  for (; i < end; ++i) {
    const glm::dvec4 p(mesh_.positions[i], 1.0);
    clip[i - begin] = glm::vec4(clip_from_object_ * p);
    const glm::dvec3 n = glm::normalize(normal_from_object_ * mesh_.normals[i]);
    float* out = varyings + size_t(i - begin) * count;
    if (with_position) {
      const glm::dvec3 w = glm::dvec3(world_from_object_ * p);
      out[0] = float(w.x), out[1] = float(w.y), out[2] = float(w.z);
      out += 3;
    }
    out[0] = float(n.x), out[1] = float(n.y), out[2] = float(n.z);
  }
}

GouraudVertexShader::GouraudVertexShader(const mesh::TriangleMesh& mesh, const SurfaceUniforms& u)
    : surface_(mesh, u), uniforms_(u) {}

VaryingLayout GouraudVertexShader::varyings() const { return perspective_varyings(3); }

void GouraudVertexShader::shade_vertices(int32_t begin, int32_t end, glm::vec4* clip,
                                         float* varyings) const {
  // The surface's position and normal (6 varyings) a block at a time on the stack, each
  // vertex's colour then into its row of 3.
  constexpr int32_t kBlock = 64;
  float surface[kBlock * 6];
  const auto& u = uniforms_;
  for (int32_t b = begin; b < end; b += kBlock) {
    const int32_t e = std::min(end, b + kBlock);
    surface_.shade_vertices(b, e, clip + (b - begin), surface);
    for (int32_t i = b; i < e; ++i) {
      const float* v = surface + size_t(i - b) * 6;
      const glm::vec3 c = blinn_phong(u.material, u.lights.data(), int(u.lights.size()), u.view,
                                      read3(v), glm::normalize(read3(v + 3)));
      float* out = varyings + size_t(i - begin) * 3;
      out[0] = c.x, out[1] = c.y, out[2] = c.z;
    }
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
