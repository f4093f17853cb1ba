// FLIP's kernels (see flip_filters.h for the equations and their sources).
#include "glint/diff/flip_filters.h"

#include <cmath>
#include <numbers>

#include "glint/core/error.h"

namespace glint::diff::flip {

namespace {

constexpr double kPi = std::numbers::pi;

struct CsfTerm {
  double a, b;  // a sqrt(pi / b) exp(-pi^2 x^2 / b), x in degrees
};

// FLIP, colour pipeline: (a_1, b_1) and (a_2, b_2) per channel; a term with a = 0 is left out.
constexpr CsfTerm kAchromatic[] = {{1.0, 0.0047}};
constexpr CsfTerm kRedGreen[] = {{1.0, 0.0053}};
constexpr CsfTerm kBlueYellow[] = {{34.1, 0.04}, {13.5, 0.025}};
constexpr double kWidestB = 0.04;

// FLIP, feature pipeline: the feature width in degrees.
constexpr double kFeatureWidth = 0.082;

double sum(const std::vector<double>& v) {
  double s = 0;
  for (const double x : v) s += x;
  return s;
}

template <std::size_t N>
CsfFilter csf_filter(const CsfTerm (&terms)[N], int radius, double ppd) {
  CsfFilter f;
  double total = 0;  // M^2: the 2-D kernel's sum, sum_k a_k sqrt(pi / b_k) S(g_k)^2
  for (const CsfTerm& t : terms) {
    Kernel1d g{radius, std::vector<double>(size_t(2 * radius + 1))};
    for (int i = -radius; i <= radius; ++i) {
      const double x = i / ppd;
      g.w[size_t(i + radius)] = std::exp(-kPi * kPi * x * x / t.b);
    }
    const double weight = t.a * std::sqrt(kPi / t.b), s = sum(g.w);
    total += weight * s * s;
    f.scales.push_back(weight);
    f.gaussians.push_back(std::move(g));
  }
  for (double& s : f.scales) s /= total;
  return f;
}

// Positive taps divided by their sum, negative ones by the magnitude of theirs.
void normalise_signed(std::vector<double>& w) {
  double positive = 0, negative = 0;
  for (const double x : w) (x > 0 ? positive : negative) += x;
  GLINT_CHECK(positive > 0 && negative < 0);
  for (double& x : w) x = x > 0 ? x / positive : x / -negative;
}

}  // namespace

CsfFilters csf_filters(double ppd) {
  GLINT_CHECK(ppd > 0 && std::isfinite(ppd));
  CsfFilters f;
  f.radius = int(std::ceil(3.0 * std::sqrt(kWidestB / (2.0 * kPi * kPi)) * ppd));
  f.y = csf_filter(kAchromatic, f.radius, ppd);
  f.cx = csf_filter(kRedGreen, f.radius, ppd);
  f.cz = csf_filter(kBlueYellow, f.radius, ppd);
  return f;
}

FeatureFilters feature_filters(double ppd) {
  GLINT_CHECK(ppd > 0 && std::isfinite(ppd));
  FeatureFilters f;
  f.sigma = 0.5 * kFeatureWidth * ppd;
  f.radius = int(std::ceil(3.0 * f.sigma));
  const size_t n = size_t(2 * f.radius + 1);
  f.gaussian = {f.radius, std::vector<double>(n)};
  f.edge = {f.radius, std::vector<double>(n)};
  f.point = {f.radius, std::vector<double>(n)};
  const double s2 = f.sigma * f.sigma;
  for (int i = -f.radius; i <= f.radius; ++i) {
    const double x = i, g = std::exp(-x * x / (2.0 * s2));
    // d/dx g = -(x / sigma^2) g and d2/dx2 g = (1 / sigma^2) (x^2 / sigma^2 - 1) g; the
    // 1 / sigma^2 factors cancel in the normalisation (the note, section 2).
    f.gaussian.w[size_t(i + f.radius)] = g;
    f.edge.w[size_t(i + f.radius)] = -x * g;
    f.point.w[size_t(i + f.radius)] = (x * x / s2 - 1.0) * g;
  }
  const double sg = sum(f.gaussian.w);
  for (double& w : f.gaussian.w) w /= sg;
  normalise_signed(f.edge.w);
  normalise_signed(f.point.w);
  return f;
}

}  // namespace glint::diff::flip
