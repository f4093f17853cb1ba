// glint/diff/flip_colour.h -- the colour transforms of FLIP (flip.h): sRGB and linear RGB,
// CIE XYZ, the opponent space YCxCz, CIELAB with the Hunt adjustment, the HyAB distance, and
// HDR-FLIP's tone mapper.
//
// Sources, one per transform (the paper cites the same ones):
//  - sRGB: IEC 61966-2-1:1999. Primaries R (0.64, 0.33), G (0.30, 0.60), B (0.15, 0.06) and
//    white D65 (0.3127, 0.3290), as xy chromaticities; the RGB -> XYZ matrix is derived from
//    them in double at compile time (flip_colour.cpp), so that linear RGB (1, 1, 1) is the
//    white point exactly and its inverse is the exact inverse. The standard prints the matrix
//    to 4 decimals (0.4124 0.3576 0.1805 / 0.2126 0.7152 0.0722 / 0.0193 0.1192 0.9505); the
//    derived one agrees with it to 5e-5 (test "flip: the sRGB matrix").
//  - YCxCz: Johnson and Fairchild, "A top down description of S-CIELAB and CIEDE2000", Color
//    Research and Application 28(6), 2003: CIELAB without the cube root, a linear opponent
//    space in which FLIP filters (Y = 116 Y/Yn - 16, Cx = 500 (X/Xn - Y/Yn),
//    Cz = 200 (Y/Yn - Z/Zn)).
//  - CIELAB: CIE 15:2004, with f(t) = t^(1/3) above (6/29)^3 and t / (3 (6/29)^2) + 4/29
//    below; the reference white is the sRGB white above, (Xn, Yn, Zn) = M (1, 1, 1).
//  - Hunt adjustment (FLIP, Andersson et al., HPG 2020, its colour pipeline):
//    a and b scaled by 0.01 L, so that chroma counts for less in dark colours.
//  - HyAB (Abasi, Amani Tehran and Fairchild, "Distance metrics for very large color
//    differences", Color Research and Application 45(2), 2020): |dL| + sqrt(da^2 + db^2).
//  - Tone mapper (HDR-FLIP, Andersson et al., "Visualizing Errors in Rendered High Dynamic
//    Range Images", Eurographics 2021 short papers, "Computing Start and Stop Exposures"): a
//    rational curve y(x) = (k0 x^2 + k1 x + k2) / (k3 x^2 + k4 x + k5), by default Narkowicz's 2015
//    fit of ACES applied to 0.6 x, i.e. k = (0.6^2 2.51, 0.6 0.03, 0, 0.6^2 2.43, 0.6 0.59, 0.14).
//
// Conventions: every value is a double; RGB is linear light unless a name says sRGB; XYZ is
// relative to the white's Y = 1; Lab and YCxCz L in [0, 100] for colours in the RGB cube.
// Nothing here clamps unless it says so.
#pragma once

#include <array>

namespace glint::diff::flip {

using Vec3 = std::array<double, 3>;

// The sRGB (IEC 61966-2-1) transfer curve, per channel value: encoded [0, 1] -> linear.
// Values outside [0, 1] are clamped first (image/srgb.h).
double srgb_to_linear(double encoded);

// Linear RGB <-> CIE XYZ (the sRGB primaries and D65 white; see above).
Vec3 linear_rgb_to_xyz(const Vec3& rgb);
Vec3 xyz_to_linear_rgb(const Vec3& xyz);
// (Xn, Yn, Zn): the XYZ of linear RGB (1, 1, 1). Yn = 1.
Vec3 reference_white();

// CIE XYZ <-> YCxCz (Johnson and Fairchild), relative to reference_white().
Vec3 xyz_to_ycxcz(const Vec3& xyz);
Vec3 ycxcz_to_xyz(const Vec3& ycxcz);

// CIE XYZ -> CIELAB (L, a, b), relative to reference_white().
Vec3 xyz_to_lab(const Vec3& xyz);

// (L, a, b) -> (L, 0.01 L a, 0.01 L b).
Vec3 hunt_adjust(const Vec3& lab);

// |L1 - L2| + sqrt((a1 - a2)^2 + (b1 - b2)^2).
double hyab(const Vec3& lab1, const Vec3& lab2);

// The largest colour distance FLIP maps to 1 (its colour pipeline): HyAB between the Hunt-adjusted
// CIELAB of linear RGB green (0, 1, 0) and blue (0, 0, 1), raised to q_c = 0.7; the pair
// that is farthest apart in that space among the RGB cube's colours. About 41.2.
double max_colour_distance();

// The tone mapper's coefficients k0 .. k5 (above); aces() is HDR-FLIP's default.
struct ToneMapper {
  std::array<double, 6> k;
  static ToneMapper aces();
  // y(x) for x >= 0; not clamped (the caller clamps to [0, 1]). Negative x is taken as 0:
  // the paper assumes HDR input without negative values, and for very negative x the ACES
  // curve climbs back above 1 (a negative light would be drawn white).
  double operator()(double x) const;
  // The x >= 0 with y(x) = t, t in (0, k0 / k3): the positive root of
  // (t k3 - k0) x^2 + (t k4 - k1) x + t k5 - k2 = 0 (HDR-FLIP, "Computing Start and Stop
  // Exposures"), computed without cancellation. ACES at t = 0.85: about 2.1188.
  double inverse(double t) const;
};

}  // namespace glint::diff::flip
