// FLIP's colour transforms (see flip_colour.h for every source).
#include "glint/diff/flip_colour.h"

#include <cmath>

#include "glint/image/srgb.h"

namespace glint::diff::flip {

namespace {

using Mat3 = std::array<Vec3, 3>;  // rows

constexpr Vec3 mul(const Mat3& m, const Vec3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
          m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

// The inverse by cofactors (the matrices here are well conditioned: sRGB's has condition
// number ~7).
constexpr Mat3 inverse(const Mat3& m) {
  const double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
  const double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
  const double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
  const double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
  const double s = 1.0 / det;
  return {Vec3{c00 * s, (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * s,
               (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * s},
          Vec3{c01 * s, (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * s,
               (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * s},
          Vec3{c02 * s, (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * s,
               (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * s}};
}

// RGB -> XYZ from the primaries' and the white's chromaticities (IEC 61966-2-1): the columns
// are each primary's XYZ (x/y, 1, (1-x-y)/y) scaled by S = P^-1 W, W the white's XYZ at Y = 1.
constexpr Mat3 srgb_to_xyz_matrix() {
  constexpr double x[3] = {0.64, 0.30, 0.15}, y[3] = {0.33, 0.60, 0.06};
  constexpr double wx = 0.3127, wy = 0.3290;
  Mat3 p{};
  for (int c = 0; c < 3; ++c) {
    p[0][c] = x[c] / y[c];
    p[1][c] = 1.0;
    p[2][c] = (1.0 - x[c] - y[c]) / y[c];
  }
  const Vec3 white{wx / wy, 1.0, (1.0 - wx - wy) / wy};
  const Vec3 s = mul(inverse(p), white);
  Mat3 m{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[r][c] = p[r][c] * s[c];
  return m;
}

constexpr Mat3 kRgbToXyz = srgb_to_xyz_matrix();
constexpr Mat3 kXyzToRgb = inverse(kRgbToXyz);
constexpr Vec3 kWhite = mul(kRgbToXyz, Vec3{1.0, 1.0, 1.0});

// CIE 15:2004's f(t), delta = 6/29.
double lab_f(double t) {
  constexpr double delta = 6.0 / 29.0;
  return t > delta * delta * delta ? std::cbrt(t) : t / (3.0 * delta * delta) + 4.0 / 29.0;
}

}  // namespace

double srgb_to_linear(double encoded) { return image::srgb_decode(encoded); }

Vec3 linear_rgb_to_xyz(const Vec3& rgb) { return mul(kRgbToXyz, rgb); }
Vec3 xyz_to_linear_rgb(const Vec3& xyz) { return mul(kXyzToRgb, xyz); }
Vec3 reference_white() { return kWhite; }

Vec3 xyz_to_ycxcz(const Vec3& xyz) {
  const double x = xyz[0] / kWhite[0], y = xyz[1] / kWhite[1], z = xyz[2] / kWhite[2];
  return {116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)};
}

Vec3 ycxcz_to_xyz(const Vec3& ycxcz) {
  const double y = (ycxcz[0] + 16.0) / 116.0;
  const double x = ycxcz[1] / 500.0 + y, z = y - ycxcz[2] / 200.0;
  return {x * kWhite[0], y * kWhite[1], z * kWhite[2]};
}

Vec3 xyz_to_lab(const Vec3& xyz) {
  const double fx = lab_f(xyz[0] / kWhite[0]), fy = lab_f(xyz[1] / kWhite[1]),
               fz = lab_f(xyz[2] / kWhite[2]);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Vec3 hunt_adjust(const Vec3& lab) {
  return {lab[0], 0.01 * lab[0] * lab[1], 0.01 * lab[0] * lab[2]};
}

double hyab(const Vec3& p, const Vec3& q) {
  const double da = p[1] - q[1], db = p[2] - q[2];
  return std::fabs(p[0] - q[0]) + std::sqrt(da * da + db * db);
}

double max_colour_distance() {
  const Vec3 green = hunt_adjust(xyz_to_lab(linear_rgb_to_xyz({0.0, 1.0, 0.0})));
  const Vec3 blue = hunt_adjust(xyz_to_lab(linear_rgb_to_xyz({0.0, 0.0, 1.0})));
  return std::pow(hyab(green, blue), 0.7);
}

ToneMapper ToneMapper::aces() {
  return {{0.6 * 0.6 * 2.51, 0.6 * 0.03, 0.0, 0.6 * 0.6 * 2.43, 0.6 * 0.59, 0.14}};
}

double ToneMapper::operator()(double x) const {
  if (!(x > 0)) x = 0;
  return (k[0] * x * x + k[1] * x + k[2]) / (k[3] * x * x + k[4] * x + k[5]);
}

double ToneMapper::inverse(double t) const {
  const double a = t * k[3] - k[0], b = t * k[4] - k[1], c = t * k[5] - k[2];
  // The root with x >= 0. With a < 0 < c the product of the roots c / a is negative: one root
  // each side of 0. q = -(b + sign(b) sqrt(disc)) / 2 keeps the addition free of
  // cancellation; the roots are q / a and c / q (Numerical Recipes, section 5.6).
  const double disc = b * b - 4.0 * a * c;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  const double r1 = q / a, r2 = c / q;
  return r1 >= 0 ? r1 : r2;
}

}  // namespace glint::diff::flip
