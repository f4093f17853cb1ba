// PhongPixelShader (four SSE2 or eight AVX2 lanes at a time from SoA varyings) against the
// scalar blinn_phong it stands for, bit for bit: materials with k_s = 0.5, +0 and -0 (k_s = 0
// leaves the specular term out in both: the same signed zero), shininess 0, 1, 40 and the loader's
// limit 1e6, normals on, near and away from the half vector, directional and point lights,
// perspective and orthographic views, and batch sizes that leave partial lane groups.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "glint/raster/pipeline.h"
#include "glint/shading/blinn_phong.h"
#include "glint/shading/surface_shaders.h"

using namespace glint;

namespace {

bool same_bits(const glm::vec3& a, const glm::vec4& b) {
  return std::memcmp(&a.x, &b.x, sizeof(float)) == 0 &&
         std::memcmp(&a.y, &b.y, sizeof(float)) == 0 &&
         std::memcmp(&a.z, &b.z, sizeof(float)) == 0 && b.w == 1.0f;
}

}  // namespace

TEST_CASE("Phong SoA shader equals blinn_phong bit for bit, k_s = 0 included, SSE2 and AVX2") {
  constexpr int B = raster::kFragmentBatch;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  int compared = 0, zero_spec_lit = 0;
  // The baseline (SSE2, four lanes) kernel and, where the CPU has it, the AVX2 one (eight).
  std::vector<VectorIsa> isas = {VectorIsa::kBaseline};
  if (best_vector_isa() == VectorIsa::kAvx2)
    isas.push_back(VectorIsa::kAvx2);
  else
    MESSAGE("this CPU has no AVX2: only the baseline kernel is checked");
  for (float ks : {0.5f, 0.0f, -0.0f})
    for (float shininess : {0.0f, 1.0f, 40.0f, 1e6f})
      for (bool ortho : {false, true})
        for (bool point : {false, true}) {
          shading::SurfaceUniforms uni;
          uni.material.albedo = glm::vec3(0.8f, 0.3f, 0.2f);
          uni.material.k_a = 0.1f, uni.material.k_d = 0.7f;
          uni.material.k_s = ks, uni.material.shininess = shininess;
          uni.view.orthographic = ortho;
          uni.view.eye = glm::dvec3(0.3, 0.2, 4.0);
          uni.view.to_eye = glm::normalize(glm::dvec3(0.1, 0.2, 1.0));
          shading::ShaderLight light;
          light.point = point;
          light.vector = point ? glm::vec3(2, 3, 4) : glm::normalize(glm::vec3(1, 1, 1));
          light.color = glm::vec3(1.0f, 0.9f, 0.8f);
          uni.lights = {light,
                        shading::ShaderLight{
                            false, glm::normalize(glm::vec3(-1, 0.5f, 1)), {0.3f, 0.3f, 0.3f}}};
          shading::PhongPixelShader shader(uni);
          REQUIRE(shader.varying_storage() == raster::VaryingStorage::kSoA);
          for (int count : {1, 3, 4, 5, 31, 64}) {
            alignas(64) float soa[raster::kMaxVaryings * B] = {};
            std::vector<glm::vec3> p(static_cast<size_t>(count)), n(static_cast<size_t>(count));
            for (int i = 0; i < count; ++i) {
              p[size_t(i)] = glm::vec3(u(rng), u(rng), u(rng));
              glm::vec3 nn(u(rng), u(rng), u(rng));
              if (i % 7 == 0) {  // exactly along a half vector: N.H = 1 (or a rounding above)
                const glm::vec3 v = shading::view_direction(uni.view, p[size_t(i)]);
                nn = shading::light_direction(light, p[size_t(i)]) + v;
              }
              n[size_t(i)] = nn;  // unnormalised: the shader normalises, as blinn_phong's caller
              for (int k = 0; k < 3; ++k) {
                soa[k * B + i] = p[size_t(i)][k];
                soa[(3 + k) * B + i] = nn[k];
              }
            }
            // Lanes past `count` hold garbage, as the rasterizer leaves them.
            for (int i = count; i < B; ++i)
              for (int k = 0; k < 6; ++k) soa[k * B + i] = i % 2 ? NAN : -1e30f;
            for (VectorIsa isa : isas) {
              raster::FragmentBatch batch;
              batch.count = count;
              batch.varyings_soa = soa;
              batch.isa = isa;
              glm::vec4 color[B];
              uint8_t keep[B];
              shader.shade_pixels(batch, color, keep);
              for (int i = 0; i < count; ++i) {
                const glm::vec3 ref =
                    shading::blinn_phong(uni.material, uni.lights.data(), 2, uni.view, p[size_t(i)],
                                         glm::normalize(n[size_t(i)]));
                INFO("k_s " << ks << " shininess " << shininess << " ortho " << ortho << " point "
                            << point << " count " << count << " fragment " << i);
                CHECK(same_bits(ref, color[i]));
                CHECK(keep[i] == 1);
                ++compared;
                if (ks == 0.0f && glm::dot(glm::normalize(n[size_t(i)]),
                                           shading::light_direction(light, p[size_t(i)])) > 0)
                  ++zero_spec_lit;
              }
            }
          }
        }
  CHECK(compared == int(isas.size()) * 3 * 4 * 2 * 2 * (1 + 3 + 4 + 5 + 31 + 64));
  CHECK(zero_spec_lit > 100);  // the shortcut was taken, many times
}

TEST_CASE("Phong with k_s = 0 has no specular term: an undefined H (L = -V) stays finite") {
  // A directional light straight opposite the orthographic view direction: L + V = 0, so
  // H = normalize(L + V) is NaN. With k_s = 0.5 the colour is NaN (the term is undefined);
  // with k_s = +-0 there is no term, so the colour is the ambient and diffuse ones, in the
  // scalar function and in both lane kernels alike.
  constexpr int B = raster::kFragmentBatch;
  std::vector<VectorIsa> isas = {VectorIsa::kBaseline};
  if (best_vector_isa() == VectorIsa::kAvx2) isas.push_back(VectorIsa::kAvx2);
  for (float ks : {0.5f, 0.0f, -0.0f}) {
    shading::SurfaceUniforms uni;
    uni.material.k_s = ks;
    uni.view.orthographic = true;
    uni.view.to_eye = glm::dvec3(0, 0, 1);
    uni.lights = {shading::ShaderLight{false, glm::vec3(0, 0, -1), glm::vec3(1)}};
    const glm::vec3 p(0.1f, 0.2f, 0.3f), n = glm::normalize(glm::vec3(0.2f, 0.1f, -1.0f));
    const glm::vec3 ref = shading::blinn_phong(uni.material, uni.lights.data(), 1, uni.view, p, n);
    const float n_dot_l = glm::dot(n, glm::vec3(0, 0, -1));
    REQUIRE(n_dot_l > 0.0f);
    INFO("k_s " << ks);
    if (ks != 0.0f) {
      CHECK(std::isnan(ref.x));
    } else {
      const glm::vec3 want =
          uni.material.k_a * uni.material.albedo +
          glm::vec3(1) * (uni.material.k_d * n_dot_l * uni.material.albedo + glm::vec3(ks));
      CHECK(same_bits(want, glm::vec4(ref, 1.0f)));
    }
    shading::PhongPixelShader shader(uni);
    alignas(64) float soa[raster::kMaxVaryings * B] = {};
    for (int k = 0; k < 3; ++k) soa[k * B] = p[k], soa[(3 + k) * B] = n[k];
    for (VectorIsa isa : isas) {
      raster::FragmentBatch batch;
      batch.count = 1;
      batch.varyings_soa = soa;
      batch.isa = isa;
      glm::vec4 color[B];
      uint8_t keep[B];
      shader.shade_pixels(batch, color, keep);
      if (ks != 0.0f)
        CHECK(std::isnan(color[0].x));
      else
        CHECK(same_bits(ref, color[0]));
    }
  }
}
