// The highlight pass's pixel shader against the sampler it stands for.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "glint/raster/sampler.h"
#include "glint/shading/highlight_shaders.h"
#include "glint/shading/highlight_textures.h"

using namespace glint;

TEST_CASE("highlight shader: the border shortcut changes no fragment (sampler * tint, keep)") {
  // A 4 x 3 texture, opaque at its edges, so that a fragment wrongly skipped near the border
  // (one of its taps inside) shows as a missing, non-zero texel.
  raster::Texture tex;
  tex.width = 4;
  tex.height = 3;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i)
      tex.texels.push_back(glm::vec4(0.25f * float(i + 1), 0.5f, 0.125f * float(j + 1),
                                     (i + j) % 3 == 1 ? 0.0f : 0.75f));
  raster::SamplerState state;
  state.filter = raster::Filter::kBilinear;
  state.address_u = state.address_v = raster::AddressMode::kBorder;
  state.border = glm::vec4(0.0f);
  shading::HighlightPixelShader shader(tex);
  REQUIRE(shader.varying_storage() == raster::VaryingStorage::kSoA);

  // u, v over [-1.5, 2.5], with the exact edges of the shortcut, u w - 0.5 = -1 and = w, and
  // the floats a few ulps to either side (one ulp of u can vanish in u w - 0.5).
  std::vector<float> coords;
  for (int k = -60; k <= 100; ++k) coords.push_back(float(k) / 40.0f);
  for (float size : {4.0f, 3.0f})
    for (float edge : {-0.5f / size, (size + 0.5f) / size}) {
      coords.push_back(edge);
      float below = edge, above = edge;
      for (int k = 0; k < 8; ++k) {
        below = std::nextafter(below, -10.0f), above = std::nextafter(above, 10.0f);
        coords.push_back(below), coords.push_back(above);
      }
    }
  constexpr int B = raster::kFragmentBatch;
  const glm::vec3 tint(0.5f, 2.0f, 1.25f);
  int mismatches = 0, kept = 0, checked = 0;
  for (size_t a = 0; a < coords.size(); ++a) {
    for (size_t b0 = 0; b0 < coords.size(); b0 += B) {
      std::vector<float> soa(size_t(raster::kMaxVaryings) * B, 0.0f);
      const int count = int(std::min<size_t>(B, coords.size() - b0));
      for (int i = 0; i < count; ++i) {
        soa[i] = coords[a];
        soa[B + i] = coords[b0 + i];
        soa[2 * B + i] = tint.r, soa[3 * B + i] = tint.g, soa[4 * B + i] = tint.b;
      }
      raster::FragmentBatch batch;
      batch.count = count;
      batch.varyings_soa = soa.data();
      glm::vec4 color[B];
      uint8_t keep[B];
      shader.shade_pixels(batch, color, keep);
      for (int i = 0; i < count; ++i) {
        const glm::vec4 texel = raster::sample(tex, state, {soa[i], soa[B + i]});
        const bool expect_keep = texel.a > 0.0f;
        const glm::vec4 expected = texel * glm::vec4(tint, 1.0f);
        ++checked;
        if (bool(keep[i]) != expect_keep) {
          ++mismatches;
          continue;
        }
        if (expect_keep) {
          ++kept;
          mismatches += std::memcmp(&color[i], &expected, sizeof expected) != 0;
        }
      }
    }
  }
  CHECK(mismatches == 0);
  CHECK(kept > checked / 20);  // the grid reaches well into the texture
  CHECK(kept < checked / 2);   // and well outside it
}

namespace {

// Does any fragment of the triangle with texture coordinates uv[0..2] sample a non-zero
// alpha? Its fragments' (u, v) as the rasterizer weighs them ((b0 u0 + b1 u1) + b2 u2 in
// float, raster/fragment_batch.cpp) on a fine barycentric grid, vertices and edges included.
bool brute_force_paints(const raster::Texture& tex, const glm::vec2 uv[3]) {
  raster::SamplerState state;
  state.filter = raster::Filter::kBilinear;
  state.address_u = state.address_v = raster::AddressMode::kBorder;
  state.border = glm::vec4(0.0f);
  constexpr int N = 40;
  for (int i = 0; i <= N; ++i)
    for (int j = 0; i + j <= N; ++j) {
      const float b0 = float(i) / N, b1 = float(j) / N, b2 = float(N - i - j) / N;
      const glm::vec2 p((b0 * uv[0].x + b1 * uv[1].x) + b2 * uv[2].x,
                        (b0 * uv[0].y + b1 * uv[1].y) + b2 * uv[2].y);
      if (raster::sample(tex, state, p).a > 0.0f) return true;
    }
  return false;
}

}  // namespace

TEST_CASE("highlight texture support: a triangle it leaves out has no fragment of non-zero alpha") {
  // Three textures: the built-in circle; a 16 x 12 RGBA one, transparent but for one texel
  // and a NaN one at a corner; a 100 x 70 gray one with a negative texel beside a positive one.
  std::vector<raster::Texture> textures;
  textures.push_back(shading::make_builtin_texture(shading::BuiltinTexture::kCircle, 32));
  raster::Texture one;
  one.width = 16, one.height = 12;
  one.texels.assign(16 * 12, glm::vec4(0.5f, 0.5f, 0.5f, 0.0f));  // colour without alpha
  one.texels[5 * 16 + 7].a = 0.5f;
  one.texels[11 * 16 + 0].a = NAN;
  textures.push_back(one);
  raster::Texture gray;
  gray.width = 100, gray.height = 70;
  gray.gray.assign(100 * 70, 0.0f);
  gray.gray[41 * 100 + 63] = -0.25f;  // negative: a bilinear sum with it is not > 0, but
  gray.gray[41 * 100 + 64] = 1.0f;    // with this neighbour it is
  textures.push_back(gray);

  uint32_t seed = 12345;  // a fixed LCG: the same triangles on every platform
  auto next = [&] {
    seed = seed * 1664525u + 1013904223u;
    return float(seed >> 8) / float(1 << 24);  // [0, 1)
  };
  for (const raster::Texture& tex : textures) {
    CAPTURE(tex.width);
    const shading::HighlightTextureSupport support(tex);
    int wrong = 0, left_out = 0, painting = 0, near_miss = 0;
    // Random triangles over [-0.3, 1.3]^2 from a tenth of a texel to half the texture wide,
    // and small ones around the support's texels, a few texels either side of them.
    std::vector<glm::vec2> centres;
    for (int k = 0; k < 4000; ++k)
      centres.push_back({-0.3f + 1.6f * next(), -0.3f + 1.6f * next()});
    const glm::vec2 texel(1.0f / float(tex.width), 1.0f / float(tex.height));
    for (int y = 0; y < tex.height; ++y)
      for (int x = 0; x < tex.width; ++x) {
        const size_t i = size_t(y) * size_t(tex.width) + size_t(x);
        const float a = tex.gray.empty() ? tex.texels[i].a : tex.gray[i];
        if (a == 0.0f) continue;
        for (int k = 0, n = tex.width == 32 ? 3 : 400; k < n; ++k)
          centres.push_back({(float(x) + 0.5f + 6.0f * (next() - 0.5f)) * texel.x,
                             (float(y) + 0.5f + 6.0f * (next() - 0.5f)) * texel.y});
      }
    for (size_t c = 0; c < centres.size(); ++c) {
      const float size = c < 4000 ? 0.5f * next() * next() : 1.5f * texel.x * next();
      glm::vec2 uv[3];
      for (glm::vec2& p : uv) p = centres[c] + size * glm::vec2(next() - 0.5f, next() - 0.5f);
      const bool may = support.triangle_may_paint(uv);
      const bool paints = brute_force_paints(tex, uv);
      wrong += paints && !may;
      left_out += !may;
      painting += paints;
      near_miss += !may && c >= 4000;
    }
    MESSAGE(tex.width, " x ", tex.height, ": ", centres.size(), " triangles, ", painting,
            " paint, ", left_out, " left out, ", near_miss, " of them near the support");
    CHECK(wrong == 0);
    CHECK(left_out > int(centres.size()) / 8);  // it does leave triangles out
    CHECK(painting > 50);
    CHECK(near_miss > 50);  // some within a few texels of the support
  }

  // The circle's corners (outside the disc by more than a texel) paint nothing; a
  // non-finite coordinate may paint (the sampler reads NaN as 0).
  const shading::HighlightTextureSupport circle(textures[0]);
  const glm::vec2 corner[3] = {{0.01f, 0.01f}, {0.06f, 0.01f}, {0.01f, 0.06f}};
  CHECK_FALSE(circle.triangle_may_paint(corner));
  const glm::vec2 centre[3] = {{0.45f, 0.45f}, {0.55f, 0.45f}, {0.5f, 0.55f}};
  CHECK(circle.triangle_may_paint(centre));
  const glm::vec2 outside[3] = {{1.2f, 0.5f}, {1.3f, 0.5f}, {1.2f, 0.6f}};
  CHECK_FALSE(circle.triangle_may_paint(outside));
  const glm::vec2 nan_uv[3] = {{1.2f, 0.5f}, {NAN, 0.5f}, {1.2f, 0.6f}};
  CHECK(circle.triangle_may_paint(nan_uv));
  // A vertex so far out that the rounding margin would not cover it decides nothing.
  const glm::vec2 far[3] = {{1.2f, 0.5f}, {1.0e7f, 0.5f}, {1.2f, 0.6f}};
  CHECK(circle.triangle_may_paint(far));
  // A texture without texels: everything may paint (nothing is decided); one whose texels
  // are all transparent: nothing.
  raster::Texture clear;
  clear.width = clear.height = 8;
  clear.gray.assign(64, 0.0f);
  CHECK_FALSE(shading::HighlightTextureSupport(clear).triangle_may_paint(centre));
  CHECK(shading::HighlightTextureSupport(raster::Texture()).triangle_may_paint(outside));
}
