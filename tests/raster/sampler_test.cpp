// The sampler against hand-computed values.
#include <doctest/doctest.h>

#include <cmath>

#include "glint/raster/sampler.h"

using namespace glint::raster;

namespace {

const glm::vec4 A(1, 0, 0, 1), B(0, 1, 0, 1), C(0, 0, 1, 1), D(1, 1, 1, 0);

Texture two_by_two() {
  Texture t;
  t.width = t.height = 2;
  t.texels = {A, B, C, D};  // row 0: A B, row 1: C D
  return t;
}

Texture ramp(int n) {  // n x 1, texel i has red = i
  Texture t;
  t.width = n;
  t.height = 1;
  for (int i = 0; i < n; ++i) t.texels.push_back(glm::vec4(float(i), 0, 0, 1));
  return t;
}

SamplerState state(Filter f, AddressMode m, glm::vec4 border = glm::vec4(0)) {
  SamplerState s;
  s.filter = f;
  s.address_u = s.address_v = m;
  s.border = border;
  return s;
}

}  // namespace

TEST_CASE("sampler: bilinear at texel centres and between them") {
  const Texture t = two_by_two();
  const SamplerState s = state(Filter::kBilinear, AddressMode::kClamp);
  CHECK(sample(t, s, {0.25f, 0.25f}) == A);  // texel centre: exactly that texel
  CHECK(sample(t, s, {0.75f, 0.25f}) == B);
  CHECK(sample(t, s, {0.25f, 0.75f}) == C);
  CHECK(sample(t, s, {0.75f, 0.75f}) == D);
  CHECK(sample(t, s, {0.5f, 0.25f}) == glm::vec4(0.5f, 0.5f, 0, 1));
  CHECK(sample(t, s, {0.5f, 0.5f}) == glm::vec4(0.5f, 0.5f, 0.5f, 0.75f));
  // A quarter of the way from A's centre to B's: x = 0.625 * 2 - 0.5 = 0.75, fx = 0.75.
  CHECK(sample(t, s, {0.625f, 0.25f}) == glm::vec4(0.25f, 0.75f, 0, 1));
  const Texture r = ramp(4);
  const glm::vec4 v = sample(r, s, {0.3f, 0.5f});
  const float fx = (0.3f * 4.0f - 0.5f) - 0.0f;  // x0 = 0
  CHECK(v.r == 0.0f * (1.0f - fx) + 1.0f * fx);
}

TEST_CASE("sampler: the edges under clamp, wrap and border") {
  const Texture t = two_by_two();
  // At the corner (0, 0): x = y = -0.5, the four texels around are indices -1 and 0.
  CHECK(sample(t, state(Filter::kBilinear, AddressMode::kClamp), {0, 0}) == A);
  CHECK(sample(t, state(Filter::kBilinear, AddressMode::kWrap), {0, 0}) ==
        glm::vec4(0.5f, 0.5f, 0.5f, 0.75f));  // (A + B + C + D) / 4
  CHECK(sample(t, state(Filter::kBilinear, AddressMode::kBorder), {0, 0}) ==
        glm::vec4(0.25f, 0, 0, 0.25f));  // A / 4, the rest transparent black
  CHECK(sample(t, state(Filter::kBilinear, AddressMode::kBorder, glm::vec4(0, 0, 0, 1)), {0, 0}) ==
        glm::vec4(0.25f, 0, 0, 1));
  // Bottom-right corner (1, 1): indices 1 and 2.
  CHECK(sample(t, state(Filter::kBilinear, AddressMode::kClamp), {1, 1}) == D);
  CHECK(sample(t, state(Filter::kBilinear, AddressMode::kWrap), {1, 1}) ==
        glm::vec4(0.5f, 0.5f, 0.5f, 0.75f));
  // Per-axis address modes: wrap in u, clamp in v, at the left edge of row 0's centre.
  SamplerState mixed = state(Filter::kBilinear, AddressMode::kWrap);
  mixed.address_v = AddressMode::kClamp;
  CHECK(sample(t, mixed, {0, 0.25f}) == glm::vec4(0.5f, 0.5f, 0, 1));  // (A + B) / 2
}

TEST_CASE("sampler: wrap with negative and large coordinates") {
  const Texture t = two_by_two();
  const SamplerState s = state(Filter::kBilinear, AddressMode::kWrap);
  CHECK(sample(t, s, {-0.75f, 0.25f}) == A);  // x = -2: index -2 wraps to 0
  CHECK(sample(t, s, {-0.25f, 0.25f}) == B);  // x = -1: index -1 wraps to 1
  CHECK(sample(t, s, {-1.75f, -0.25f}) == C);
  CHECK(sample(t, s, {3.25f, 5.75f}) == C);
  const Texture r = ramp(4);
  const SamplerState n = state(Filter::kNearest, AddressMode::kWrap);
  CHECK(sample(r, n, {-0.25f, 0.5f}).r == 3.0f);     // u * 4 = -1 -> texel 3
  CHECK(sample(r, n, {-0.01f, 0.5f}).r == 3.0f);     // just left of 0 -> the last texel
  CHECK(sample(r, n, {-1.125f, 0.5f}).r == 3.0f);    // -4.5 -> floor -5 -> 3
  CHECK(sample(r, n, {1000.125f, 0.5f}).r == 0.0f);  // 4000.5 -> 4000 -> 0
  const glm::vec4 huge = sample(r, n, {1e30f, std::nanf("")});
  CHECK(std::isfinite(huge.r));
}

TEST_CASE("sampler: nearest picks floor(u size); a texel boundary goes to the higher texel") {
  const Texture r = ramp(4);
  const SamplerState c = state(Filter::kNearest, AddressMode::kClamp);
  CHECK(sample(r, c, {0.375f, 0.5f}).r == 1.0f);  // centre of texel 1
  CHECK(sample(r, c, {0.5f, 0.5f}).r == 2.0f);    // u * 4 = 2.0 exactly: texel 2
  CHECK(sample(r, c, {0.49999f, 0.5f}).r == 1.0f);
  CHECK(sample(r, c, {0.25f, 0.5f}).r == 1.0f);  // 1.0 exactly: texel 1
  CHECK(sample(r, c, {1.0f, 0.5f}).r == 3.0f);   // clamped
  CHECK(sample(r, c, {-3.0f, 0.5f}).r == 0.0f);
  CHECK(sample(r, state(Filter::kNearest, AddressMode::kWrap), {1.0f, 0.5f}).r == 0.0f);
  CHECK(sample(r, state(Filter::kNearest, AddressMode::kBorder, glm::vec4(7)), {1.0f, 0.5f}).r ==
        7.0f);
  CHECK(sample(r, state(Filter::kNearest, AddressMode::kBorder, glm::vec4(7)), {0.99f, 0.5f}).r ==
        3.0f);
}
