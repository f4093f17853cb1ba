// PhongPixelShader (surface_shaders.h): per-pixel Blinn-Phong, by the lane kernel
// (phong_soa_kernel.inc) four or eight fragments at once, or by blinn_phong one at a time.
//
// Compiled with GLINT_BASE_PASS_DOUBLE (tests/stability only, never the library glint links)
// it evaluates the same formula in double instead: blinn_phong_in<double> on the float
// varyings widened to double, the colour rounded to float at the end. That variant measures
// how far the float reference is from exact arithmetic (docs/stability.md, "Precision").
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "glint/core/vector_isa.h"
#include "glint/shading/specular_power.h"
#include "glint/shading/surface_shaders.h"

#if !defined(GLINT_BASE_PASS_DOUBLE)
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
// The AVX2 build of the Phong lane kernel needs GCC or clang on x86-64 (GLINT_AVX2_BEGIN).
#if defined(__x86_64__) && defined(__GNUC__)
#define GLINT_AVX2_SHADERS 1
#include <immintrin.h>
#else
#define GLINT_AVX2_SHADERS 0
#endif
#endif

namespace glint::shading {

using raster::FragmentBatch;
using raster::kMaxVaryings;

PhongPixelShader::PhongPixelShader(const SurfaceUniforms& uniforms, SurfaceVaryings layout)
    : u_(uniforms), normal_(layout == SurfaceVaryings::kNormal ? 0 : 3) {
  if (layout == SurfaceVaryings::kNormal && phong_reads_position(uniforms))
    throw std::invalid_argument(
        "PhongPixelShader: SurfaceVaryings::kNormal for uniforms that read the world position");
}

#if defined(GLINT_BASE_PASS_DOUBLE)

raster::VaryingStorage PhongPixelShader::varying_storage() const {
  return raster::VaryingStorage::kAoS;
}

void PhongPixelShader::shade_pixels(const FragmentBatch& in, glm::vec4* color,
                                    uint8_t* keep) const {
  for (int i = 0; i < in.count; ++i) {
    const float* v = in.varyings + size_t(i) * kMaxVaryings;
    // With SurfaceVaryings::kNormal there is no position, and blinn_phong reads none.
    const glm::dvec3 p = normal_ == 3 ? glm::dvec3(v[0], v[1], v[2]) : glm::dvec3(0.0);
    const float* vn = v + normal_;
    const glm::dvec3 n = glm::normalize(glm::dvec3(vn[0], vn[1], vn[2]));
    const glm::dvec3 c =
        blinn_phong_in<double>(u_.material, u_.lights.data(), int(u_.lights.size()), u_.view, p, n);
    color[i] = glm::vec4(glm::vec3(c), 1.0f);
    keep[i] = 1;
  }
}

#else

#if defined(__SSE2__)
namespace {

// The lane kernel, four SSE2 lanes wide.
namespace sse2 {
// specular_power's core on two double lanes (specular_power_core.inc).
struct PowLanes {
  using D = __m128d;
  using I = __m128i;
  static D set1(double x) { return _mm_set1_pd(x); }
  static I set1_i(uint64_t x) { return _mm_set1_epi64x(int64_t(x)); }
  static D add(D a, D b) { return _mm_add_pd(a, b); }
  static D sub(D a, D b) { return _mm_sub_pd(a, b); }
  static D mul(D a, D b) { return _mm_mul_pd(a, b); }
  static D div(D a, D b) { return _mm_div_pd(a, b); }
  static I as_i(D a) { return _mm_castpd_si128(a); }
  static D as_d(I a) { return _mm_castsi128_pd(a); }
  static I and_i(I a, I b) { return _mm_and_si128(a, b); }
  static I or_i(I a, I b) { return _mm_or_si128(a, b); }
  static I add_i(I a, I b) { return _mm_add_epi64(a, b); }
  static I sub_i(I a, I b) { return _mm_sub_epi64(a, b); }
  static I srli52(I a) { return _mm_srli_epi64(a, 52); }
  static I slli52(I a) { return _mm_slli_epi64(a, 52); }
  static D cmpge(D a, D b) { return _mm_cmpge_pd(a, b); }
  static D select(D mask, D a, D b) {
    return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b));
  }
};
#include "specular_power_core.inc"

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
  static F cmplt(F a, F b) { return _mm_cmplt_ps(a, b); }  // a < b: false for NaN
  static F select(F mask, F a, F b) {                      // mask ? a : b
    return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
  }
  // specular_power on each lane, x positive and finite, by specular_power_lanes on two
  // doubles at a time.
  static F specular_power(F x, float n) {
    const __m128d lo = specular_power_lanes(_mm_cvtps_pd(x), n);
    const __m128d hi = specular_power_lanes(_mm_cvtps_pd(_mm_movehl_ps(x, x)), n);
    return _mm_movelh_ps(_mm_cvtpd_ps(lo), _mm_cvtpd_ps(hi));
  }
};
#include "phong_soa_kernel.inc"
}  // namespace sse2

#if GLINT_AVX2_SHADERS
// The same kernel eight AVX2 lanes wide, for CPUs that have AVX2 (best_vector_isa).
GLINT_AVX2_BEGIN
namespace avx2 {
struct PowLanes {
  using D = __m256d;
  using I = __m256i;
  static D set1(double x) { return _mm256_set1_pd(x); }
  static I set1_i(uint64_t x) { return _mm256_set1_epi64x(int64_t(x)); }
  static D add(D a, D b) { return _mm256_add_pd(a, b); }
  static D sub(D a, D b) { return _mm256_sub_pd(a, b); }
  static D mul(D a, D b) { return _mm256_mul_pd(a, b); }
  static D div(D a, D b) { return _mm256_div_pd(a, b); }
  static I as_i(D a) { return _mm256_castpd_si256(a); }
  static D as_d(I a) { return _mm256_castsi256_pd(a); }
  static I and_i(I a, I b) { return _mm256_and_si256(a, b); }
  static I or_i(I a, I b) { return _mm256_or_si256(a, b); }
  static I add_i(I a, I b) { return _mm256_add_epi64(a, b); }
  static I sub_i(I a, I b) { return _mm256_sub_epi64(a, b); }
  static I srli52(I a) { return _mm256_srli_epi64(a, 52); }
  static I slli52(I a) { return _mm256_slli_epi64(a, 52); }
  static D cmpge(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
  static D select(D mask, D a, D b) { return _mm256_blendv_pd(b, a, mask); }
};
#include "specular_power_core.inc"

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
  static F cmplt(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }  // as cmpltps
  static F select(F mask, F a, F b) { return _mm256_blendv_ps(b, a, mask); }
  static F specular_power(F x, float n) {
    const __m256d lo = specular_power_lanes(_mm256_cvtps_pd(_mm256_castps256_ps128(x)), n);
    const __m256d hi = specular_power_lanes(_mm256_cvtps_pd(_mm256_extractf128_ps(x, 1)), n);
    return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm256_cvtpd_ps(lo)), _mm256_cvtpd_ps(hi),
                                1);
  }
};
#include "phong_soa_kernel.inc"
}  // namespace avx2
GLINT_AVX2_END
#endif

void shade_phong_soa(const SurfaceUniforms& u, int normal, const FragmentBatch& in,
                     glm::vec4* color) {
  const float eye[3] = {float(u.view.eye.x), float(u.view.eye.y), float(u.view.eye.z)};
  const float to_eye[3] = {float(u.view.to_eye.x), float(u.view.to_eye.y), float(u.view.to_eye.z)};
  const ShaderLight* lights = u.lights.data();
  const int light_count = int(u.lights.size());
#if GLINT_AVX2_SHADERS
  if (in.isa == VectorIsa::kAvx2)
    return avx2::shade(u.material, lights, light_count, u.view.orthographic, eye, to_eye, normal,
                       in, color);
#endif
  sse2::shade(u.material, lights, light_count, u.view.orthographic, eye, to_eye, normal, in, color);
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
    shade_phong_soa(u_, normal_, in, color);
    // The count in a local: keep's byte stores may alias in.count, which a loop bound of
    // in.count reloaded after every store (one byte a cycle; 1 % of the 512 x 512 sphere's
    // frame), where the local lets the loop be a few vector stores.
    const int count = in.count;
    for (int i = 0; i < count; ++i) keep[i] = 1;
    return;
  }
#endif
  for (int i = 0; i < in.count; ++i) {
    const float* v = in.varyings + size_t(i) * kMaxVaryings;
    // With SurfaceVaryings::kNormal there is no position, and blinn_phong reads none.
    const glm::vec3 p = normal_ == 3 ? glm::vec3(v[0], v[1], v[2]) : glm::vec3(0.0f);
    const float* vn = v + normal_;
    const glm::vec3 c = blinn_phong(u_.material, u_.lights.data(), int(u_.lights.size()), u_.view,
                                    p, glm::normalize(glm::vec3(vn[0], vn[1], vn[2])));
    color[i] = glm::vec4(c, 1.0f);
    keep[i] = 1;
  }
}

#endif  // GLINT_BASE_PASS_DOUBLE

}  // namespace glint::shading
