// The highlight pass's pixel shader against the sampler it stands for.
#include <doctest/doctest.h>

#include <cstring>
#include <vector>

#include "glint/raster/sampler.h"
#include "glint/shading/highlight_shaders.h"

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
