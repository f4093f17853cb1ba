// The non-finite scan that guards every image glint writes.
#include <doctest/doctest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "glint/image/nonfinite.h"

using glint::copy_and_find_nonfinite;

namespace {

float from_bits(uint32_t b) {
  float f;
  std::memcpy(&f, &b, sizeof f);
  return f;
}

}  // namespace

TEST_CASE("copy_and_find_nonfinite: every kind of NaN and Inf, at every position, is found") {
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(),
                       -std::numeric_limits<float>::quiet_NaN(),
                       std::numeric_limits<float>::signaling_NaN(),
                       from_bits(0x7f800001u),  // the smallest-payload NaN
                       from_bits(0xffffffffu),
                       std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity()};
  // Lengths around the 4-wide loop's edges, so that the tail and every lane are tried.
  for (size_t n : {1, 3, 4, 5, 8, 13, 64}) {
    for (size_t at = 0; at < n; ++at) {
      for (float b : bad) {
        std::vector<float> src(n, 0.5f), dst(n, 7.0f);
        src[at] = b;
        CHECK(copy_and_find_nonfinite(src.data(), dst.data(), n));
        CHECK(copy_and_find_nonfinite(src.data(), nullptr, n));
        CHECK(std::memcmp(src.data(), dst.data(), n * sizeof(float)) == 0);  // bits copied
      }
    }
  }
}

TEST_CASE("copy_and_find_nonfinite: finite extremes pass and are copied bit for bit") {
  const float good[] = {0.0f,
                        -0.0f,
                        FLT_MIN,
                        -FLT_MIN,
                        FLT_MAX,
                        -FLT_MAX,
                        from_bits(1u),  // the smallest denormal
                        from_bits(0x807fffffu),
                        1.0f,
                        -3.5f,
                        1e30f};
  for (size_t n : {0, 1, 4, 11, 33}) {
    std::vector<float> src(n), dst(n, 9.0f);
    for (size_t i = 0; i < n; ++i) src[i] = good[i % (sizeof good / sizeof good[0])];
    CHECK_FALSE(copy_and_find_nonfinite(src.data(), dst.data(), n));
    CHECK(std::memcmp(src.data(), dst.data(), n * sizeof(float)) == 0);
  }
}
