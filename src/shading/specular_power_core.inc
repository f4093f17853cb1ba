// x^n in double on the lanes of PowLanes (specular_power.h), included once for each lane
// type: scalar (specular_power.cpp), two SSE2 lanes and four AVX2 lanes (phong_pixel_shader.cpp,
// the AVX2 one under its target pragma). Every includer's PowLanes provides the same
// operations (IEEE double add, sub, mul, div; 64-bit integer and, or, add, sub, shifts; a
// compare giving an all-ones mask; a select), and the sequence below is the one definition of
// the function: so each lane type gives the same bits, and nothing here is an inline or
// template function shared between targets (see phong_soa_kernel.inc).
//
// specular_power_lanes(x, n). In: x, positive and finite (a float widened, so a float
// subnormal is a normal double here); n, finite (the shininess). Out: x^n in double, within
// a few 2^-53 of the exact value relative by the general path (for |n log2 x| <= 150, where a
// float result is not 0 or inf) and n 2^-53 by squaring, to be rounded to float once by the
// caller.
//
// The constants are the nearest doubles to their values (generated with Python's decimal at
// 80 digits: float(Decimal(2) / ((2 j + 1) Decimal(2).ln())), float(1 / Decimal(k!))).

// log2(m) = (2 / ln 2) atanh(s), s = (m - 1) / (m + 1): the coefficients of s^(2j+1), j = 0-10.
// With m in [sqrt(1/2), sqrt(2)), |s| <= 0.1716 and s^2 <= 0.0295, the first omitted term is
// below 2^-55 of the first.
constexpr double kLog2Series[11] = {
    0x1.71547652b82fep+1, 0x1.ec709dc3a03fdp-1, 0x1.2776c50ef9bfep-1, 0x1.a61762a7aded9p-2,
    0x1.484b13d7c02a9p-2, 0x1.0c9a84994022dp-2, 0x1.c68f568d31760p-3, 0x1.89f3b1694cffep-3,
    0x1.5b9ac9b743f0dp-3, 0x1.3703c1f4d0ffep-3, 0x1.1964ec6fc9491p-3};
// e^r = sum r^k / k!, k = 0-13: with |r| <= ln(2) / 2 the first omitted term is below 2^-57.
constexpr double kExpSeries[14] = {
    0x1.0000000000000p+0,  0x1.0000000000000p+0,  0x1.0000000000000p-1,  0x1.5555555555555p-3,
    0x1.5555555555555p-5,  0x1.1111111111111p-7,  0x1.6c16c16c16c17p-10, 0x1.a01a01a01a01ap-13,
    0x1.a01a01a01a01ap-16, 0x1.71de3a556c734p-19, 0x1.27e4fb7789f5cp-22, 0x1.ae64567f544e4p-26,
    0x1.1eed8eff8d898p-29, 0x1.6124613a86d09p-33};
constexpr double kLn2 = 0x1.62e42fefa39efp-1;
constexpr double kSqrt2 = 0x1.6a09e667f3bcdp+0;
// Adding 1.5 * 2^52 to |t| < 2^51 rounds it to an integer k (to nearest, ties to even) held in
// the sum's low mantissa bits: bits(t + kRoundShift) - bits(kRoundShift) = k.
constexpr double kRoundShift = 0x1.8p52;
constexpr uint64_t kRoundShiftBits = 0x4338000000000000;
// Beyond |n log2 x| = 200 the float result is 0 or inf either way; clamping keeps 2^k a normal
// double and k's bits in range.
constexpr double kMaxExponent = 200.0;

// An integer n in [1, kMaxSquaring] is taken by repeated squaring instead (n's bits from the
// lowest, the squares multiplied in that order): a few multiplications where the general path
// takes some sixty operations and a division, for the integer shininess of nearly every
// material. Each squaring doubles the relative error before it, so x^n is within about
// n 2^-53 of exact: 2^-43 at n = 1024, still far inside a float's 2^-24 (the test's rounding
// count includes these exponents).
constexpr float kMaxSquaring = 1024.0f;

inline bool by_squaring(float n) { return n >= 1.0f && n <= kMaxSquaring && float(int(n)) == n; }

inline PowLanes::D specular_power_squaring(PowLanes::D x, int n) {
  using L = PowLanes;
  L::D square = x, power = x;
  bool first = true;
  for (; n != 0; n >>= 1) {
    if (n & 1) {
      power = first ? square : L::mul(power, square);
      first = false;
    }
    if (n > 1) square = L::mul(square, square);
  }
  return power;
}

// c[0] + c[1] u + ... + c[N] u^N by Estrin's scheme (pairs, then pairs of pairs): the same
// number of operations as Horner's rule, a third of its chain of dependent ones, which is what
// bounds the shader's sweep (one long chain per group of lanes).
inline PowLanes::D pair(PowLanes::D u, const double* c) {
  return PowLanes::add(PowLanes::set1(c[0]), PowLanes::mul(PowLanes::set1(c[1]), u));
}
inline PowLanes::D estrin10(PowLanes::D u, const double (&c)[11]) {
  using L = PowLanes;
  const L::D u2 = L::mul(u, u), u4 = L::mul(u2, u2), u8 = L::mul(u4, u4);
  const L::D b0 = L::add(pair(u, c + 0), L::mul(pair(u, c + 2), u2));
  const L::D b1 = L::add(pair(u, c + 4), L::mul(pair(u, c + 6), u2));
  const L::D b2 = L::add(pair(u, c + 8), L::mul(L::set1(c[10]), u2));
  return L::add(L::add(b0, L::mul(b1, u4)), L::mul(b2, u8));
}
inline PowLanes::D estrin13(PowLanes::D u, const double (&c)[14]) {
  using L = PowLanes;
  const L::D u2 = L::mul(u, u), u4 = L::mul(u2, u2), u8 = L::mul(u4, u4);
  const L::D b0 = L::add(pair(u, c + 0), L::mul(pair(u, c + 2), u2));
  const L::D b1 = L::add(pair(u, c + 4), L::mul(pair(u, c + 6), u2));
  const L::D b2 = L::add(pair(u, c + 8), L::mul(pair(u, c + 10), u2));
  const L::D b3 = pair(u, c + 12);
  return L::add(L::add(b0, L::mul(b1, u4)), L::mul(L::add(b2, L::mul(b3, u4)), u8));
}

inline PowLanes::D specular_power_core(PowLanes::D x, PowLanes::D n) {
  using L = PowLanes;
  const L::D one = L::set1(1.0);
  // x = 2^e m with m in [sqrt(1/2), sqrt(2)): the exponent field gives e and m in [1, 2), and
  // m is halved (exactly) where it is at least sqrt(2), e raised by one (the mask is -1).
  const L::I bits = L::as_i(x);
  const L::D m1 = L::as_d(
      L::or_i(L::and_i(bits, L::set1_i(0x000fffffffffffff)), L::set1_i(0x3ff0000000000000)));
  const L::D high = L::cmpge(m1, L::set1(kSqrt2));
  const L::D m = L::select(high, L::mul(m1, L::set1(0.5)), m1);
  const L::I biased = L::sub_i(L::srli52(bits), L::as_i(high));
  // e, exactly: the biased exponent (< 2^11) in the mantissa of 2^52, less 2^52 + 1023.
  const L::D e = L::sub(L::as_d(L::or_i(biased, L::set1_i(0x4330000000000000))),
                        L::set1(0x1.00000000003ffp52));
  // log2(x) = e + s P(s^2); m - 1 is exact (Sterbenz), so log2 x keeps its relative accuracy
  // near x = 1, where the highlight's exponent makes it matter.
  const L::D s = L::div(L::sub(m, one), L::add(m, one));
  const L::D z = L::mul(s, s);
  const L::D p = estrin10(z, kLog2Series);
  const L::D log2x = L::add(e, L::mul(s, p));
  // t = n log2 x, clamped to [-200, 200].
  L::D t = L::mul(n, log2x);
  t = L::select(L::cmpge(t, L::set1(kMaxExponent)), L::set1(kMaxExponent), t);
  t = L::select(L::cmpge(L::set1(-kMaxExponent), t), L::set1(-kMaxExponent), t);
  // 2^t = 2^k e^(f ln 2), k = round(t), f = t - k exact (|f| <= 1/2, a multiple of t's ulp).
  const L::D shifted = L::add(t, L::set1(kRoundShift));
  const L::D k = L::sub(shifted, L::set1(kRoundShift));
  const L::D r = L::mul(L::sub(t, k), L::set1(kLn2));
  const L::D q = estrin13(r, kExpSeries);
  // 2^k from its bits (k in [-200, 200]: a normal double); the product is exact.
  const L::I k_int = L::sub_i(L::as_i(shifted), L::set1_i(kRoundShiftBits));
  const L::D scale = L::as_d(L::slli52(L::add_i(k_int, L::set1_i(1023))));
  return L::mul(q, scale);
}

inline PowLanes::D specular_power_lanes(PowLanes::D x, float n) {
  return by_squaring(n) ? specular_power_squaring(x, int(n))
                        : specular_power_core(x, PowLanes::set1(double(n)));
}
