// PhongPixelShader (four SSE2 or eight AVX2 lanes at a time from SoA varyings) against the
// scalar blinn_phong it stands for, bit for bit: materials with k_s = 0.5, +0 and -0 (k_s = 0
// leaves the specular term out in both: the same signed zero), shininess 0, 1, 7.25, 40, 1024 (by
// squaring, specular_power_core.inc) and the loader's
// limit 1e6, normals on, near and away from the half vector and NaN, directional and point lights,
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
using namespace glint::shading;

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
    for (float shininess : {0.0f, 1.0f, 7.25f, 40.0f, 1024.0f, 1e6f})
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
              // A NaN normal: N.L is NaN, so the light's term is added (as the scalar test does)
              // and N.H is a special lane of specular_power (the scalar fallback).
              if (i % 11 == 5) nn.x = NAN;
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
  CHECK(compared == int(isas.size()) * 3 * 6 * 2 * 2 * (1 + 3 + 4 + 5 + 31 + 64));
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

TEST_CASE("surface vertex shader: the AVX2 vertex loop gives the baseline's bits") {
  // Four vertices a time against one at a time: positions from 1e-6 to 1e6, normals of any
  // length, zero (normalize's 0 / 0: NaN either way) and huge, a world transform with a
  // rotation, scale and translation and a perspective projection, 1,003 vertices so that the
  // scalar tail runs too; every output float compared bit for bit.
  if (best_vector_isa() != VectorIsa::kAvx2)
    MESSAGE("this CPU has no AVX2: both runs take the baseline loop");
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0), e(-6.0, 6.0);
  mesh::TriangleMesh mesh;
  for (int i = 0; i < 1003; ++i) {
    mesh.positions.push_back(glm::dvec3(u(rng), u(rng), u(rng)) * std::pow(10.0, e(rng)));
    glm::dvec3 n(u(rng), u(rng), u(rng));
    if (i % 97 == 0) n = glm::dvec3(0.0);
    if (i % 89 == 0) n *= 1e150;
    mesh.normals.push_back(n);
  }
  SurfaceUniforms uniforms;
  uniforms.world_from_object =
      glm::dmat4(0.8, 0.6, 0.0, 0.0, -0.6, 0.8, 0.0, 0.0, 0.0, 0.0, 2.5, 0.0, 0.3, -1.7, 4.1, 1.0);
  uniforms.clip_from_world = glm::dmat4(1.2, 0.0, 0.0, 0.0, 0.0, 1.6, 0.0, 0.0, 0.0, 0.0, -1.002,
                                        -1.0, 0.0, 0.0, -0.2002, 0.0);
  auto shade = [&](VectorIsa isa, std::vector<glm::vec4>& clip, std::vector<float>& varyings) {
    uniforms.isa = isa;
    const SurfaceVertexShader vs(mesh, uniforms);
    const int32_t n = int32_t(mesh.positions.size());
    clip.assign(size_t(n), glm::vec4(0));
    varyings.assign(size_t(n) * 6, 0.0f);                     // 6 varyings a vertex, packed
    vs.shade_vertices(0, 501, clip.data(), varyings.data());  // two calls: a tail in each
    vs.shade_vertices(501, n, clip.data() + 501, varyings.data() + 501 * 6);
  };
  std::vector<glm::vec4> clip_base, clip_wide;
  std::vector<float> var_base, var_wide;
  shade(VectorIsa::kBaseline, clip_base, var_base);
  shade(VectorIsa::kAvx2, clip_wide, var_wide);
  CHECK(std::memcmp(clip_base.data(), clip_wide.data(), clip_base.size() * sizeof(glm::vec4)) == 0);
  CHECK(std::memcmp(var_base.data(), var_wide.data(), var_base.size() * sizeof(float)) == 0);
  int nan_normals = 0;
  for (size_t i = 0; i < mesh.positions.size(); ++i) nan_normals += std::isnan(var_base[i * 6 + 3]);
  CHECK(nan_normals == 11);  // the zero normals: the NaN path is compared too

  // Through the float outputs an order of the double operations shows only where it moves a
  // result across a float rounding boundary, which random inputs almost never do: here one
  // row of the clip transform is built so that glm's (m0 x + m1 y) + (m2 z + m3 w) gives
  // 1 + 2^-24 + 2^-52 (rounds up to 1 + 2^-23 in float) and ((m0 x + m1 y) + m2 z) + m3 w
  // gives 1 + 2^-24 (a tie: rounds to 1). Five vertices: four in the lanes, one in the tail.
  mesh::TriangleMesh one;
  for (int i = 0; i < 5; ++i)
    one.positions.push_back({1.0, 1.0, 1.0}), one.normals.push_back({0, 0, 1});
  SurfaceUniforms tie;
  tie.clip_from_world[1][0] = std::ldexp(1.0, -24);
  tie.clip_from_world[2][0] = std::ldexp(1.0, -53);
  tie.clip_from_world[3][0] = std::ldexp(1.0, -53);
  for (const VectorIsa isa : {VectorIsa::kBaseline, VectorIsa::kAvx2}) {
    tie.isa = isa;
    const SurfaceVertexShader vs(one, tie);
    std::vector<glm::vec4> clip(5);
    std::vector<float> varyings(5 * 6);
    vs.shade_vertices(0, 5, clip.data(), varyings.data());
    for (const glm::vec4& c : clip) CHECK(c.x == std::nextafter(1.0f, 2.0f));
  }
}
