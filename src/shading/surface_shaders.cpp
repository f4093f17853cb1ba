#include "glint/shading/surface_shaders.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#if defined(__SSE2__)
#include <emmintrin.h>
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

// blinn_phong (blinn_phong.h) on four fragments, one per SSE lane, with normalize(n) of the
// interpolated normal first, as PhongPixelShader's scalar path does. Every operation is the
// scalar code's, in its order: glm's dot is (x x' + y y') + z z', normalize is
// v * (1 / sqrt(dot(v, v))), max(a, 0) is (a < 0 ? 0 : a); _mm_sqrt_ps and _mm_div_ps round
// exactly as sqrtf and '/'. A light's term is added only in lanes with !(N.L <= 0) (a NaN
// N.L adds it, as the scalar test does), and std::pow runs only there.
struct Vec4x3 {
  __m128 x, y, z;
};

inline __m128 dot4(const Vec4x3& a, const Vec4x3& b) {
  return _mm_add_ps(_mm_add_ps(_mm_mul_ps(a.x, b.x), _mm_mul_ps(a.y, b.y)), _mm_mul_ps(a.z, b.z));
}

inline Vec4x3 normalize4(const Vec4x3& v) {
  const __m128 r = _mm_div_ps(_mm_set1_ps(1.0f), _mm_sqrt_ps(dot4(v, v)));
  return {_mm_mul_ps(v.x, r), _mm_mul_ps(v.y, r), _mm_mul_ps(v.z, r)};
}

inline Vec4x3 splat(const glm::vec3& v) {
  return {_mm_set1_ps(v.x), _mm_set1_ps(v.y), _mm_set1_ps(v.z)};
}

inline __m128 select(__m128 mask, __m128 a, __m128 b) {  // mask ? a : b
  return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
}

// In three sweeps over the batch per light, so that the std::pow calls run in a tight loop
// of their own (a call clobbers every SSE register: inside the vector code it would spill
// and reload all of them, four times per group of four fragments).
void shade_phong_soa(const SurfaceUniforms& u, const FragmentBatch& in, glm::vec4* color) {
  const Material& m = u.material;
  const float* V = in.varyings_soa;
  constexpr int B = raster::kFragmentBatch;
  const int count = in.count, groups = (count + 3) / 4;
  const glm::vec3 ambient = m.k_a * m.albedo;
  const glm::vec3 eye(u.view.eye), to_eye(u.view.to_eye);
  const __m128 zero = _mm_setzero_ps();
  // Per fragment (SoA over the batch): the unit normal and view vector, the colour so far.
  alignas(16) float nx[B], ny[B], nz[B], vx[B], vy[B], vz[B], cr[B], cg[B], cb[B];
  for (int g = 0; g < groups; ++g) {
    const int i0 = 4 * g;
    const Vec4x3 n = normalize4(
        {_mm_load_ps(V + 3 * B + i0), _mm_load_ps(V + 4 * B + i0), _mm_load_ps(V + 5 * B + i0)});
    _mm_store_ps(nx + i0, n.x), _mm_store_ps(ny + i0, n.y), _mm_store_ps(nz + i0, n.z);
    if (!u.view.orthographic) {
      const Vec4x3 v = normalize4({_mm_sub_ps(_mm_set1_ps(eye.x), _mm_load_ps(V + 0 * B + i0)),
                                   _mm_sub_ps(_mm_set1_ps(eye.y), _mm_load_ps(V + 1 * B + i0)),
                                   _mm_sub_ps(_mm_set1_ps(eye.z), _mm_load_ps(V + 2 * B + i0))});
      _mm_store_ps(vx + i0, v.x), _mm_store_ps(vy + i0, v.y), _mm_store_ps(vz + i0, v.z);
    }
    _mm_store_ps(cr + i0, _mm_set1_ps(ambient.x));
    _mm_store_ps(cg + i0, _mm_set1_ps(ambient.y));
    _mm_store_ps(cb + i0, _mm_set1_ps(ambient.z));
  }
  auto load3 = [](const float* x, const float* y, const float* z, int i0) {
    return Vec4x3{_mm_load_ps(x + i0), _mm_load_ps(y + i0), _mm_load_ps(z + i0)};
  };
  alignas(16) float n_dot_l[B], n_dot_h[B], spec[B];
  alignas(16) int32_t lit_bits[B / 4];
  for (const ShaderLight& light : u.lights) {
    // Sweep 1: N.L, which lanes are lit (!(N.L <= 0): a NaN N.L counts, as in the scalar
    // test), and N.H.
    int any_lit = 0;
    for (int g = 0; g < groups; ++g) {
      const int i0 = 4 * g;
      const int lanes = std::min(4, count - i0);
      const Vec4x3 p = load3(V + 0 * B, V + 1 * B, V + 2 * B, i0);
      const Vec4x3 n = load3(nx, ny, nz, i0);
      const Vec4x3 v = u.view.orthographic ? splat(to_eye) : load3(vx, vy, vz, i0);
      const Vec4x3 l = light.point ? normalize4({_mm_sub_ps(_mm_set1_ps(light.vector.x), p.x),
                                                 _mm_sub_ps(_mm_set1_ps(light.vector.y), p.y),
                                                 _mm_sub_ps(_mm_set1_ps(light.vector.z), p.z)})
                                   : splat(light.vector);
      const __m128 nl = dot4(n, l);
      _mm_store_ps(n_dot_l + i0, nl);
      lit_bits[g] = _mm_movemask_ps(_mm_cmpnle_ps(nl, zero)) & ((1 << lanes) - 1);
      any_lit |= lit_bits[g];
      if (lit_bits[g] == 0) continue;
      const Vec4x3 h =
          normalize4({_mm_add_ps(l.x, v.x), _mm_add_ps(l.y, v.y), _mm_add_ps(l.z, v.z)});
      _mm_store_ps(n_dot_h + i0, dot4(n, h));
    }
    if (!any_lit) continue;
    // Sweep 2: the specular term, scalar (std::pow), only in lit lanes. With k_s = 0 (every
    // stylized-highlight scene: the projected texture replaces the Phong highlight) the term is
    // k_s itself, a signed zero, wherever the power is finite and non-negative, so std::pow is
    // skipped there: for nh in [0, 1 + 1e-5] and a shininess in [0, 1e6] (the scene loader's
    // bounds) nh^shininess <= e^10. Unit vectors give nh <= 1 + 4 ulp; a larger nh, or a NaN,
    // still goes through std::pow.
    const bool zero_specular = m.k_s == 0.0f && m.shininess >= 0.0f && m.shininess <= 1e6f;
    for (int i = 0; i < count; ++i) {
      spec[i] = 0.0f;
      if (!(lit_bits[i / 4] & (1 << (i % 4)))) continue;
      const float nh = n_dot_h[i] < 0.0f ? 0.0f : n_dot_h[i];  // glm::max(n_dot_h, 0)
      spec[i] = zero_specular && nh <= 1.00001f ? m.k_s : m.k_s * std::pow(nh, m.shininess);
    }
    // Sweep 3: c += light colour * (k_d N.L albedo + spec), in lit lanes.
    for (int g = 0; g < groups; ++g) {
      if (lit_bits[g] == 0) continue;
      const int i0 = 4 * g;
      const __m128 lit = _mm_cmpnle_ps(_mm_load_ps(n_dot_l + i0), zero);
      const __m128 s = _mm_load_ps(spec + i0);
      const __m128 kd_n_dot_l = _mm_mul_ps(_mm_set1_ps(m.k_d), _mm_load_ps(n_dot_l + i0));
      const __m128 tx = _mm_add_ps(_mm_mul_ps(kd_n_dot_l, _mm_set1_ps(m.albedo.x)), s);
      const __m128 ty = _mm_add_ps(_mm_mul_ps(kd_n_dot_l, _mm_set1_ps(m.albedo.y)), s);
      const __m128 tz = _mm_add_ps(_mm_mul_ps(kd_n_dot_l, _mm_set1_ps(m.albedo.z)), s);
      const __m128 r = _mm_load_ps(cr + i0), gg = _mm_load_ps(cg + i0), b = _mm_load_ps(cb + i0);
      _mm_store_ps(cr + i0,
                   select(lit, _mm_add_ps(r, _mm_mul_ps(_mm_set1_ps(light.color.x), tx)), r));
      _mm_store_ps(cg + i0,
                   select(lit, _mm_add_ps(gg, _mm_mul_ps(_mm_set1_ps(light.color.y), ty)), gg));
      _mm_store_ps(cb + i0,
                   select(lit, _mm_add_ps(b, _mm_mul_ps(_mm_set1_ps(light.color.z), tz)), b));
    }
  }
  // Transpose the lanes to (r, g, b, 1) per fragment.
  for (int g = 0; g < groups; ++g) {
    const int i0 = 4 * g;
    const int lanes = std::min(4, count - i0);
    __m128 r = _mm_load_ps(cr + i0), gg = _mm_load_ps(cg + i0), b = _mm_load_ps(cb + i0),
           a = _mm_set1_ps(1.0f);
    _MM_TRANSPOSE4_PS(r, gg, b, a);
    // Explicit stores (a loop over an array of the four would become a rep movs).
    _mm_storeu_ps(&color[i0].x, r);
    if (lanes > 1) _mm_storeu_ps(&color[i0 + 1].x, gg);
    if (lanes > 2) _mm_storeu_ps(&color[i0 + 2].x, b);
    if (lanes > 3) _mm_storeu_ps(&color[i0 + 3].x, a);
  }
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
