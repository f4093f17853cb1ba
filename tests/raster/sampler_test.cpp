// The sampler against hand-computed values.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "glint/raster/sampler.h"

using namespace glint::raster;
using glint::best_vector_isa;
using glint::VectorIsa;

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

TEST_CASE("sampler: nearest picks floor(u size), a texel boundary goes to the higher texel") {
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

namespace {

// sampler.h's documented order of operations, transcribed with std::floor and std::fmin /
// std::fmax: the reference the sampler's own (libm-free) floor and clamp must match bit for
// bit, signed zeros included.
float reference_sanitize(float t) {
  if (std::isnan(t)) return 0.0f;
  return std::fmin(std::fmax(t, -1073741824.0f), 1073741824.0f);
}

int64_t reference_address(int64_t i, int size, AddressMode mode) {
  if (mode == AddressMode::kClamp) return i < 0 ? 0 : (i >= size ? size - 1 : i);
  if (mode == AddressMode::kWrap) return ((i % size) + size) % size;
  return (i < 0 || i >= size) ? -1 : i;
}

glm::vec4 reference_fetch(const Texture& t, const SamplerState& s, int64_t i, int64_t j) {
  return i < 0 || j < 0 ? s.border : t.texels[size_t(j) * t.width + size_t(i)];
}

glm::vec4 reference_sample(const Texture& t, const SamplerState& s, float u, float v) {
  const float w = float(t.width), h = float(t.height);
  if (s.filter == Filter::kNearest)
    return reference_fetch(
        t, s,
        reference_address(int64_t(std::floor(reference_sanitize(u * w))), t.width, s.address_u),
        reference_address(int64_t(std::floor(reference_sanitize(v * h))), t.height, s.address_v));
  const float x = reference_sanitize(u * w - 0.5f), y = reference_sanitize(v * h - 0.5f);
  const float x0 = std::floor(x), y0 = std::floor(y);
  const float fx = x - x0, fy = y - y0;
  const int64_t i0 = int64_t(x0), j0 = int64_t(y0);
  const int64_t ia = reference_address(i0, t.width, s.address_u),
                ib = reference_address(i0 + 1, t.width, s.address_u);
  const int64_t ja = reference_address(j0, t.height, s.address_v),
                jb = reference_address(j0 + 1, t.height, s.address_v);
  const glm::vec4 top =
      reference_fetch(t, s, ia, ja) * (1.0f - fx) + reference_fetch(t, s, ib, ja) * fx;
  const glm::vec4 bottom =
      reference_fetch(t, s, ia, jb) * (1.0f - fx) + reference_fetch(t, s, ib, jb) * fx;
  return top * (1.0f - fy) + bottom * fy;
}

bool same_bits(const glm::vec4& a, const glm::vec4& b) {
  for (int k = 0; k < 4; ++k)
    if (std::signbit(a[k]) != std::signbit(b[k]) ||
        !(a[k] == b[k] || (a[k] != a[k] && b[k] != b[k])))
      return false;
  return true;
}

}  // namespace

TEST_CASE(
    "sampler: sample and sample_batch equal the documented order of operations, bit for bit") {
  // A 5 x 3 texture with signed zeros and negative values, so a floor or a clamp that loses a
  // zero's sign, or a texel one off, changes some result.
  Texture t;
  t.width = 5;
  t.height = 3;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 5; ++i)
      t.texels.push_back(glm::vec4(i == 2 ? -0.0f : float(i) - 1.5f, float(j) * 0.25f,
                                   (i + j) % 2 ? -0.0f : 0.0f, 0.125f * float(i * j)));
  std::vector<float> us, vs;
  const float special[] = {0.0f, -0.0f,    0.1f,      0.5f,        1.0f, -1e-8f,     1e-8f, 0.2f,
                           0.3f, -0.35f,   1.75f,     -2.5f,       3e9f, -3e9f,      1e30f, -1e30f,
                           NAN,  INFINITY, -INFINITY, 0.19999999f, 0.6f, 0.70000005f};
  for (float a : special)
    for (float b : special) us.push_back(a), vs.push_back(b);
  uint32_t seed = 12345;
  for (int k = 0; k < 4000; ++k) {
    seed = seed * 1664525u + 1013904223u;
    const float a = float(int32_t(seed >> 8) % 4000) / 1000.0f - 1.5f;
    seed = seed * 1664525u + 1013904223u;
    const float b = float(int32_t(seed >> 8) % 4000) / 1000.0f - 1.5f;
    us.push_back(a), vs.push_back(b);
  }
  const AddressMode modes[] = {AddressMode::kClamp, AddressMode::kWrap, AddressMode::kBorder};
  for (Filter f : {Filter::kNearest, Filter::kBilinear})
    for (AddressMode m : modes)
      for (AddressMode mv : modes) {  // every pair of modes for u and v
        SamplerState s = state(f, m, glm::vec4(0.5f, -0.0f, 0.25f, 1.0f));
        s.address_v = mv;
        std::vector<glm::vec4> batch(us.size());
        sample_batch(t, s, int(us.size()), us.data(), vs.data(), batch.data());
        int mismatches = 0;
        for (size_t k = 0; k < us.size(); ++k) {
          const glm::vec4 expected = reference_sample(t, s, us[k], vs[k]);
          mismatches += !same_bits(sample(t, s, {us[k], vs[k]}), expected);
          mismatches += !same_bits(batch[k], expected);
        }
        CHECK_MESSAGE(mismatches == 0,
                      "filter " << int(f) << " address u " << int(m) << " v " << int(mv));
      }
}

TEST_CASE("sampler: a gray texture (one float per texel) samples to the bits of its RGBA copy") {
  // Values with signed zeros and negatives; coordinates across, on and outside the edges;
  // every filter and pair of address modes; a border colour whose channels differ (so the
  // border taps mix channels that the gray texels do not), equal-channel borders (the
  // highlight shader's transparent black takes a path of its own: bilinear, border, gray),
  // and one whose channels differ only in the sign of zero.
  Texture gray, rgba;
  gray.width = rgba.width = 7;
  gray.height = rgba.height = 4;
  for (int k = 0; k < 28; ++k) {
    const float g = k % 5 == 0 ? -0.0f : float(k % 9) * 0.37f - 1.0f;
    gray.gray.push_back(g);
    rgba.texels.push_back(glm::vec4(g));
  }
  std::vector<float> coords;
  for (int k = -30; k <= 160; ++k) coords.push_back(float(k) / 97.0f);
  for (float c : {0.0f, -0.0f, 1.0f, NAN, INFINITY, -3e9f}) coords.push_back(c);
  const AddressMode modes[] = {AddressMode::kClamp, AddressMode::kWrap, AddressMode::kBorder};
  int compared = 0, mismatches = 0;
  const glm::vec4 borders[] = {glm::vec4(0.5f, -0.0f, 0.25f, 1.0f), glm::vec4(0.0f),
                               glm::vec4(0.625f), glm::vec4(0.0f, -0.0f, 0.0f, 0.0f)};
  for (const glm::vec4& border : borders)
    for (Filter f : {Filter::kNearest, Filter::kBilinear})
      for (AddressMode mu : modes)
        for (AddressMode mv : modes) {
          SamplerState s = state(f, mu, border);
          s.address_v = mv;
          std::vector<float> us, vs;
          for (float a : coords)
            for (float b : {0.3f, -0.01f, 0.999f, 1.2f}) us.push_back(a), vs.push_back(b);
          std::vector<glm::vec4> from_gray(us.size()), from_rgba(us.size()), wide(us.size());
          sample_batch(gray, s, int(us.size()), us.data(), vs.data(), from_gray.data());
          sample_batch(rgba, s, int(us.size()), us.data(), vs.data(), from_rgba.data());
          // The AVX2 batch (eight samples at a time in the highlight shader's case, and a
          // scalar tail: the count is 4 past a multiple of 8), where the CPU has it.
          sample_batch(gray, s, int(us.size()), us.data(), vs.data(), wide.data(),
                       best_vector_isa());
          for (size_t k = 0; k < us.size(); ++k, ++compared) {
            mismatches += !same_bits(from_gray[k], from_rgba[k]);
            mismatches += !same_bits(wide[k], from_rgba[k]);
            mismatches += !same_bits(sample(gray, s, {us[k], vs[k]}), from_rgba[k]);
          }
        }
  CHECK(compared == 4 * 2 * 9 * int(coords.size()) * 4);
  CHECK(coords.size() * 4 % 8 == 4);
  if (best_vector_isa() != VectorIsa::kAvx2) MESSAGE("no AVX2: the baseline batch only");
  CHECK(mismatches == 0);
  // A texture must hold its texels in exactly one of the two forms, of the right size.
  Texture both = rgba;
  both.gray = gray.gray;
  glm::vec4 out;
  const float u0 = 0.5f;
  CHECK_THROWS_AS(
      sample_batch(both, state(Filter::kBilinear, AddressMode::kClamp), 1, &u0, &u0, &out),
      std::logic_error);
  Texture short_gray = gray;
  short_gray.gray.pop_back();
  CHECK_THROWS_AS(sample(short_gray, state(Filter::kNearest, AddressMode::kClamp), {0.5f, 0.5f}),
                  std::logic_error);
}

TEST_CASE("sampler: sample_batch_gray gives every channel of sample, bit for bit, at any width") {
  // The gray case (bilinear, border on both axes, an equal-channel border), one float a
  // sample. Textures 1, 2, 3 and 7 texels wide: the AVX2 batch reads each row's two taps as
  // one pair of texels, clamped into the row (a texture one texel wide has no pair and reads
  // them one by one), with coordinates across, on and outside every edge.
  int compared = 0, mismatches = 0;
  for (int width : {1, 2, 3, 7})
    for (int height : {1, 4}) {
      Texture gray;
      gray.width = width, gray.height = height;
      for (int k = 0; k < width * height; ++k)
        gray.gray.push_back(k % 5 == 0 ? -0.0f : float(k % 9) * 0.37f - 1.0f + 0.01f * float(k));
      for (const glm::vec4& border : {glm::vec4(0.0f), glm::vec4(0.625f), glm::vec4(-0.0f)}) {
        const SamplerState s = state(Filter::kBilinear, AddressMode::kBorder, border);
        CHECK(is_gray_case(gray, s));
        std::vector<float> us, vs;
        for (int a = -40; a <= 140; ++a)
          for (int b = -12; b <= 112; b += 31)
            us.push_back(float(a) / 97.0f), vs.push_back(float(b) / 97.0f);
        std::vector<float> narrow(us.size()), wide(us.size());
        sample_batch_gray(gray, s, int(us.size()), us.data(), vs.data(), narrow.data());
        sample_batch_gray(gray, s, int(us.size()), us.data(), vs.data(), wide.data(),
                          best_vector_isa());
        for (size_t k = 0; k < us.size(); ++k, ++compared) {
          const glm::vec4 expected = sample(gray, s, {us[k], vs[k]});
          mismatches += !same_bits(glm::vec4(narrow[k]), expected);
          mismatches += !same_bits(glm::vec4(wide[k]), expected);
        }
      }
    }
  CHECK(compared > 0);
  CHECK(mismatches == 0);
  // Not the gray case: refused.
  Texture rgba;
  rgba.width = rgba.height = 1;
  rgba.texels.push_back(glm::vec4(1.0f));
  const SamplerState s = state(Filter::kBilinear, AddressMode::kBorder);
  CHECK_FALSE(is_gray_case(rgba, s));
  float u0 = 0.5f, out = 0.0f;
  CHECK_THROWS_AS(sample_batch_gray(rgba, s, 1, &u0, &u0, &out), std::logic_error);
}
