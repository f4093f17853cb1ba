// glint/diff/flip_filters.h -- the convolution kernels of FLIP (flip.h): the contrast
// sensitivity filters of the colour pipeline and the edge and point detectors of the feature
// pipeline, as one-dimensional kernels whose outer products are the papers' two-dimensional
// ones, normalised as those are.
//
// Sources: FLIP (Andersson et al., HPG 2020), its colour pipeline (spatial filtering) and
// feature pipeline (feature detection), and "A Note on the Separability of the Filters Used in
// FLIP" (Andersson, 2022; misc/separatedConvolutions.pdf of the FLIP repository), equations 1-2, 13
// and 16-25, which show that the separated kernels below give the normalised 2-D kernels' results
// exactly (up to rounding).
//
// Units: a kernel's taps are at integer pixel offsets -radius .. radius. The contrast
// sensitivity functions are written in degrees of visual angle: a tap at offset i lies at
// x = i / ppd degrees, ppd the observer's pixels per degree.
//
// Contrast sensitivity (the colour pipeline): each channel of YCxCz is convolved with
//   s(x, y) = sum_k a_k sqrt(pi / b_k) exp(-pi^2 (x^2 + y^2) / b_k)       (note, eqs. 1-2)
// normalised to sum 1 over the kernel's taps, with (a_1, b_1, a_2, b_2) =
//   achromatic Y    (1, 0.0047, 0, 1e-5)
//   red-green  Cx   (1, 0.0053, 0, 1e-5)
//   blue-yellow Cz  (34.1, 0.04, 13.5, 0.025)
// and radius ceil(3 sqrt(b_max / (2 pi^2)) ppd), b_max = 0.04 the widest Gaussian: 10 pixels
// at 67 ppd. A Gaussian of this form is exp(-x^2 / (2 sigma^2)) with sigma^2 = b / (2 pi^2).
//
// Features (the feature pipeline): on the achromatic channel, the first and second derivatives of
// g(x, y) = exp(-(x^2 + y^2) / (2 sigma^2)) with sigma = 0.5 w ppd pixels, w = 0.082 degrees
// (the feature width), radius ceil(3 sigma): 9 pixels at 67 ppd. Each derivative kernel is
// normalised so that its positive weights sum to 1 and its negative weights to -1
// (note, eqs. 23-24); so a unit step gives an edge response of 1 at most, and the response to
// a constant image is 0.
#pragma once

#include <vector>

namespace glint::diff::flip {

// Taps at offsets -radius .. radius: w[i + radius].
struct Kernel1d {
  int radius = 0;
  std::vector<double> w;
};

// One channel's contrast sensitivity filter as a sum of separable terms: the 2-D kernel is
// sum_k scale_k * gaussian_k(x) gaussian_k(y), and the scales include the normalisation, so
// the 2-D kernel sums to 1 (note, eq. 13).
struct CsfFilter {
  std::vector<Kernel1d> gaussians;  // unnormalised exp(-pi^2 x^2 / b_k), x in degrees
  std::vector<double> scales;       // a_k sqrt(pi / b_k) / M^2, M^2 = the 2-D kernel's sum
};

struct CsfFilters {
  CsfFilter y, cx, cz;
  int radius = 0;  // the same for the three channels
};

// The three channels' filters at `ppd` pixels per degree (ppd > 0, finite).
CsfFilters csf_filters(double ppd);

// The feature detectors, separated (note, eqs. 19-25): the 2-D edge kernel in x is
// edge(x) gaussian(y), in y gaussian(x) edge(y); the point kernels likewise with point().
struct FeatureFilters {
  Kernel1d gaussian;  // g / sum(g)
  Kernel1d edge;      // g' normalised: positive taps sum to 1, negative ones to -1
  Kernel1d point;     // g'' normalised likewise
  int radius = 0;
  double sigma = 0;  // pixels
};

FeatureFilters feature_filters(double ppd);

}  // namespace glint::diff::flip
