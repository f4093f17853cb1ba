// specular_power (glint's x^n for the Blinn-Phong term) against long double powl: within
// 1 ulp of the correctly rounded float everywhere sampled and equal to it in all but a few
// millionths of the cases, on the shaders' domain (x in (0, 1.0001], where N.H lies, and
// near 1, where a large exponent keeps the highlight), at the exponents of real materials up
// to the loader's 1e6; then C's special values. glibc's powf is measured on the same samples
// and printed beside it (not asserted: another libm may differ).
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <ios>
#include <limits>
#include <random>
#include <vector>

#include "glint/shading/specular_power.h"

using glint::shading::specular_power;

namespace {

// The float nearest to x^n, by powl in x87 extended precision (64-bit mantissa: its own
// error, about 2^-63 relative, is far below a float's half ulp of 2^-24).
float correctly_rounded(float x, float n) {
  return static_cast<float>(powl(static_cast<long double>(x), static_cast<long double>(n)));
}

// How many floats apart a and b are (both finite and non-negative).
int64_t ulps_apart(float a, float b) {
  return std::llabs(int64_t(std::bit_cast<int32_t>(a)) - int64_t(std::bit_cast<int32_t>(b)));
}

}  // namespace

TEST_CASE("specular_power: within 1 ulp of x^n, and correctly rounded in all but a few cases") {
  std::mt19937 rng(2006);
  std::vector<float> xs;
  std::uniform_real_distribution<float> cosine(0.0f, 1.0001f);
  for (int i = 0; i < 40000; ++i) xs.push_back(cosine(rng));
  // Near 1, the floats themselves: x = 1 - k ulp and 1 + k ulp.
  for (int k = 0; k < 4000; ++k) {
    xs.push_back(std::bit_cast<float>(std::bit_cast<uint32_t>(1.0f) - uint32_t(k)));
    xs.push_back(std::bit_cast<float>(std::bit_cast<uint32_t>(1.0f) + uint32_t(k)));
  }
  // Tiny cosines, subnormals included (their powers underflow, exactly or to subnormals).
  std::uniform_int_distribution<uint32_t> tiny_bits(1, 0x0c000000);
  for (int i = 0; i < 2000; ++i) xs.push_back(std::bit_cast<float>(tiny_bits(rng)));
  // Integers to 1024 go by squaring (specular_power_core.inc), the rest by log2 and exp2.
  const float exponents[] = {0.25f,  0.5f,    1.0f,    2.0f,    3.0f,  7.0f,   7.25f,
                             10.0f,  30.0f,   40.0f,   63.0f,   64.0f, 100.0f, 127.3f,
                             500.0f, 1023.0f, 1024.0f, 1025.0f, 1e4f,  1e5f,   1e6f};
  int64_t samples = 0, ours_off = 0, glibc_off = 0, glibc_differs = 0, worst = 0;
  for (float n : exponents)
    for (float x : xs) {
      const float want = correctly_rounded(x, n), got = specular_power(x, n);
      const int64_t apart = ulps_apart(got, want);
      if (apart > worst) {
        worst = apart;
        INFO("x " << x << " (" << std::hexfloat << x << ") n " << n << ": " << got << " against "
                  << want);
        CHECK(apart <= 1);
      }
      ++samples;
      ours_off += apart != 0;
      glibc_off += std::pow(x, n) != want;
      glibc_differs += std::pow(x, n) != got;
    }
  MESSAGE(samples << " samples: specular_power not the correctly rounded float in " << ours_off
                  << ", glibc's powf in " << glibc_off << "; the two differ in " << glibc_differs
                  << "; worst " << worst << " ulp");
  CHECK(worst <= 1);
  // A few millionths: a result within the double's few 2^-53 of a float's rounding midpoint.
  CHECK(ours_off * 100000 <= samples);
}

TEST_CASE("specular_power: exact where x^n is exact, and C's special values") {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK(specular_power(1.0f, 40.0f) == 1.0f);
  CHECK(specular_power(1.0f, 1e6f) == 1.0f);
  CHECK(specular_power(0.5f, 2.0f) == 0.25f);
  CHECK(specular_power(0.25f, 0.5f) == 0.5f);
  CHECK(specular_power(0.75f, 1.0f) == 0.75f);
  CHECK(specular_power(0.5f, 149.0f) == 0x1p-149f);  // the smallest subnormal
  CHECK(specular_power(0.5f, 150.0f) == 0.0f);       // a tie: to even, 0
  CHECK(specular_power(0.5f, 1000.0f) == 0.0f);
  CHECK(specular_power(2.0f, 127.0f) == 0x1p127f);
  CHECK(specular_power(2.0f, 128.0f) == kInf);
  // x^0 = 1 for every x; 0^n and inf^n; NaN stays NaN.
  for (float x : {0.0f, -0.0f, 0.3f, 1.0f, kInf, nan}) CHECK(specular_power(x, 0.0f) == 1.0f);
  CHECK(specular_power(0.0f, 40.0f) == 0.0f);
  CHECK(!std::signbit(specular_power(0.0f, 40.0f)));
  CHECK(!std::signbit(specular_power(-0.0f, 40.0f)));
  CHECK(std::signbit(specular_power(-0.0f, 3.0f)));  // -0 to an odd power, as powf
  CHECK(specular_power(kInf, 40.0f) == kInf);
  CHECK(std::isnan(specular_power(nan, 40.0f)));
  CHECK(std::isnan(specular_power(-0.5f, 40.0f)));  // outside the domain: NaN
  // Beyond the clamp of n log2 x at +-200: still 0 and inf.
  CHECK(specular_power(0.9f, 1e6f) == 0.0f);
  CHECK(specular_power(1.0001f, 1e6f) == kInf);
}
