// specular_power (specular_power.h): the special values here, the rest by the one operation
// sequence of specular_power_core.inc on a single lane.
#include "glint/shading/specular_power.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace glint::shading {

namespace {

// One lane: a mask is a double whose bits are all ones (true) or all zeros (false), as the
// vector compares give them.
struct PowLanes {
  using D = double;
  using I = uint64_t;
  static D set1(double x) { return x; }
  static I set1_i(uint64_t x) { return x; }
  static D add(D a, D b) { return a + b; }
  static D sub(D a, D b) { return a - b; }
  static D mul(D a, D b) { return a * b; }
  static D div(D a, D b) { return a / b; }
  static I as_i(D a) { return std::bit_cast<I>(a); }
  static D as_d(I a) { return std::bit_cast<D>(a); }
  static I and_i(I a, I b) { return a & b; }
  static I or_i(I a, I b) { return a | b; }
  static I add_i(I a, I b) { return a + b; }
  static I sub_i(I a, I b) { return a - b; }
  static I srli52(I a) { return a >> 52; }
  static I slli52(I a) { return a << 52; }
  static D cmpge(D a, D b) { return as_d(a >= b ? ~uint64_t(0) : 0); }
  static D select(D mask, D a, D b) { return as_i(mask) ? a : b; }
};

#include "specular_power_core.inc"

bool is_odd_integer(float n) {
  return std::fabs(n) < 0x1p24f && std::trunc(n) == n && std::fmod(n, 2.0f) != 0.0f;
}

}  // namespace

float specular_power(float x, float n) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  if (!std::isfinite(n)) return std::pow(x, n);  // outside the contract (specular_power.h)
  if (n == 0.0f) return 1.0f;                    // x^0 = 1, NaN included
  if (std::isnan(x)) return x + n;               // a quiet NaN, as powf gives it
  if (x == 0.0f)                                 // -0 keeps its sign for an odd integer n, as powf
    return n > 0.0f ? (std::signbit(x) && is_odd_integer(n) ? -0.0f : 0.0f)
                    : (std::signbit(x) && is_odd_integer(n) ? -kInf : kInf);
  if (x < 0.0f) return std::numeric_limits<float>::quiet_NaN();  // never passed (the header)
  if (x == kInf) return n > 0.0f ? kInf : 0.0f;
  return float(specular_power_lanes(double(x), n));
}

}  // namespace glint::shading
