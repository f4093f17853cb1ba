// FLIP (glint/diff/flip.h): the colour transforms against published values, the kernels'
// normalisation, the analytic cases (identical images, a constant offset, one bright pixel),
// the tiled separable pipeline against a direct 2-D evaluation of the paper's equations,
// HDR-FLIP's exposures, the fallbacks of its schedule, pooling and determinism.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "glint/diff/flip.h"
#include "glint/diff/flip_colour.h"
#include "glint/diff/flip_filters.h"
#include "glint/diff/flip_report.h"
#include "glint/image/srgb.h"

using glint::ThreadPool;
using glint::image::Image;
namespace flip = glint::diff::flip;

namespace {

Image uniform(int w, int h, float r, float g, float b) {
  Image im(w, h, {"R", "G", "B"});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) im.at(x, y, 0) = r, im.at(x, y, 1) = g, im.at(x, y, 2) = b;
  return im;
}

Image noise(int w, int h, unsigned seed, float lo, float hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(lo, hi);
  Image im(w, h, {"R", "G", "B", "A"});
  for (float& v : im.pixels) v = u(rng);
  return im;
}

flip::Result run(const Image& a, const Image& b, flip::Mode mode, int threads = 2, double ppd = 67,
                 std::optional<flip::ExposureRange> exposure = std::nullopt) {
  ThreadPool pool(threads);
  flip::Options o;
  o.mode = mode;
  o.ppd = ppd;
  o.exposure = exposure;
  return flip::compare(a, b, o, pool);
}

// FLIP's colour error of two uniform colours, straight from the paper's formulas (its colour
// pipeline) with the CIELAB values given: HyAB of the Hunt-adjusted values, ^0.7, the piecewise
// map.
double colour_error_of(const flip::Vec3& lab1, const flip::Vec3& lab2, double cmax) {
  auto hunt = [](const flip::Vec3& l) {
    return flip::Vec3{l[0], 0.01 * l[0] * l[1], 0.01 * l[0] * l[2]};
  };
  const flip::Vec3 a = hunt(lab1), b = hunt(lab2);
  const double d = std::pow(std::fabs(a[0] - b[0]) + std::hypot(a[1] - b[1], a[2] - b[2]), 0.7);
  return d < 0.4 * cmax ? 0.95 / (0.4 * cmax) * d
                        : 0.95 + (d - 0.4 * cmax) / (cmax - 0.4 * cmax) * 0.05;
}

// CIE L* of a relative luminance (CIE 15:2004).
double cie_lightness(double y) {
  return y > 216.0 / 24389.0 ? 116.0 * std::cbrt(y) - 16.0 : 24389.0 / 27.0 * y;
}

// A direct evaluation of LDR-FLIP on display-linear images, written from the paper's
// equations without the library's separation, tiling or kernel code: 2-D kernels built from
// their definitions, clamp-to-edge borders. Returns the error map.
std::vector<double> direct_flip(const Image& ref, const Image& test, double ppd) {
  const int w = ref.width, h = ref.height;
  constexpr double pi = std::numbers::pi;
  struct Term {
    double a, b;
  };
  const std::vector<std::vector<Term>> csf = {
      {{1, 0.0047}}, {{1, 0.0053}}, {{34.1, 0.04}, {13.5, 0.025}}};
  const int rc = int(std::ceil(3 * std::sqrt(0.04 / (2 * pi * pi)) * ppd));
  const double sigma = 0.5 * 0.082 * ppd;
  const int rf = int(std::ceil(3 * sigma));
  // 2-D kernels, (2r + 1)^2 taps, row-major.
  auto kernel2d = [](int r, auto f) {
    std::vector<double> k(size_t((2 * r + 1) * (2 * r + 1)));
    for (int j = -r; j <= r; ++j)
      for (int i = -r; i <= r; ++i) k[size_t((j + r) * (2 * r + 1) + i + r)] = f(i, j);
    return k;
  };
  std::vector<std::vector<double>> ck;
  for (const auto& terms : csf) {
    auto k = kernel2d(rc, [&](int i, int j) {
      const double x = i / ppd, y = j / ppd;
      double s = 0;
      for (const Term& t : terms)
        s += t.a * std::sqrt(pi / t.b) * std::exp(-pi * pi * (x * x + y * y) / t.b);
      return s;
    });
    double sum = 0;
    for (double v : k) sum += v;
    for (double& v : k) v /= sum;
    ck.push_back(k);
  }
  auto g = [&](int i, int j) { return std::exp(-(i * i + j * j) / (2 * sigma * sigma)); };
  auto signed_normalise = [](std::vector<double> k) {
    double p = 0, n = 0;
    for (double v : k) (v > 0 ? p : n) += v;
    for (double& v : k) v = v > 0 ? v / p : v / -n;
    return k;
  };
  const auto ex = signed_normalise(kernel2d(rf, [&](int i, int j) { return -i * g(i, j); }));
  const auto ey = signed_normalise(kernel2d(rf, [&](int i, int j) { return -j * g(i, j); }));
  const auto px = signed_normalise(
      kernel2d(rf, [&](int i, int j) { return (i * i / (sigma * sigma) - 1) * g(i, j); }));
  const auto py = signed_normalise(
      kernel2d(rf, [&](int i, int j) { return (j * j / (sigma * sigma) - 1) * g(i, j); }));

  auto plane = [&](const Image& im, int k) {  // YCxCz channel k, or the luminance for k = 3
    std::vector<double> p(size_t(w * h));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        flip::Vec3 rgb;
        for (int c = 0; c < 3; ++c) rgb[size_t(c)] = std::clamp<double>(im.at(x, y, c), 0, 1);
        const flip::Vec3 ycc = flip::xyz_to_ycxcz(flip::linear_rgb_to_xyz(rgb));
        p[size_t(y * w + x)] = k < 3 ? ycc[size_t(k)] : (ycc[0] + 16) / 116;
      }
    return p;
  };
  auto convolve = [&](const std::vector<double>& p, const std::vector<double>& k, int r) {
    std::vector<double> out(p.size());
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double s = 0;
        for (int j = -r; j <= r; ++j)
          for (int i = -r; i <= r; ++i)
            s += k[size_t((j + r) * (2 * r + 1) + i + r)] *
                 p[size_t(std::clamp(y - j, 0, h - 1) * w + std::clamp(x - i, 0, w - 1))];
        out[size_t(y * w + x)] = s;
      }
    return out;
  };
  struct Filtered {
    std::vector<double> c[3], edge, point;
  };
  auto filter = [&](const Image& im) {
    Filtered f;
    for (int k = 0; k < 3; ++k) f.c[k] = convolve(plane(im, k), ck[size_t(k)], rc);
    const auto lum = plane(im, 3);
    const auto a = convolve(lum, ex, rf), b = convolve(lum, ey, rf);
    const auto c = convolve(lum, px, rf), d = convolve(lum, py, rf);
    for (size_t i = 0; i < lum.size(); ++i) {
      f.edge.push_back(std::hypot(a[i], b[i]));
      f.point.push_back(std::hypot(c[i], d[i]));
    }
    return f;
  };
  const Filtered fr = filter(ref), ft = filter(test);
  const double cmax = flip::max_colour_distance();
  std::vector<double> error(size_t(w * h));
  for (size_t i = 0; i < error.size(); ++i) {
    auto lab = [&](const Filtered& f) {
      flip::Vec3 rgb =
          flip::xyz_to_linear_rgb(flip::ycxcz_to_xyz({f.c[0][i], f.c[1][i], f.c[2][i]}));
      for (double& v : rgb) v = std::clamp(v, 0.0, 1.0);
      return flip::xyz_to_lab(flip::linear_rgb_to_xyz(rgb));
    };
    const double dc = colour_error_of(lab(fr), lab(ft), cmax);
    const double df = std::sqrt(
        std::max(std::fabs(fr.edge[i] - ft.edge[i]), std::fabs(fr.point[i] - ft.point[i])) /
        std::sqrt(2.0));
    error[i] = std::pow(dc, 1 - df);
  }
  return error;
}

}  // namespace

TEST_CASE("flip: the sRGB matrix is the standard's, its white is CIELAB (100, 0, 0)") {
  // IEC 61966-2-1 prints the matrix to 4 decimals.
  const double printed[3][3] = {
      {0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}};
  for (int c = 0; c < 3; ++c) {
    flip::Vec3 unit{0, 0, 0};
    unit[size_t(c)] = 1;
    const flip::Vec3 xyz = flip::linear_rgb_to_xyz(unit);
    for (int r = 0; r < 3; ++r) CHECK(std::fabs(xyz[size_t(r)] - printed[r][c]) < 5e-5);
  }
  const flip::Vec3 white = flip::xyz_to_lab(flip::linear_rgb_to_xyz({1, 1, 1}));
  CHECK(std::fabs(white[0] - 100) < 1e-12);
  CHECK(std::fabs(white[1]) < 1e-12);
  CHECK(std::fabs(white[2]) < 1e-12);
  const flip::Vec3 v{0.2, 0.7, 0.4};
  const flip::Vec3 back = flip::xyz_to_linear_rgb(flip::linear_rgb_to_xyz(v));
  for (int k = 0; k < 3; ++k) CHECK(std::fabs(back[size_t(k)] - v[size_t(k)]) < 1e-15);
  const flip::Vec3 ycc = flip::xyz_to_ycxcz(flip::linear_rgb_to_xyz(v));
  const flip::Vec3 xyz = flip::ycxcz_to_xyz(ycc), direct = flip::linear_rgb_to_xyz(v);
  for (int k = 0; k < 3; ++k) CHECK(std::fabs(xyz[size_t(k)] - direct[size_t(k)]) < 1e-15);
}

TEST_CASE("flip: CIELAB of the sRGB primaries as published") {
  // The sRGB primaries in CIELAB (D65), as colour calculators print them (B. Lindbloom's;
  // his D65 white differs from the derived one in the 5th digit, hence 0.02).
  struct Case {
    flip::Vec3 rgb, lab;
  };
  for (const Case& c :
       {Case{{1, 0, 0}, {53.2408, 80.0925, 67.2032}}, Case{{0, 1, 0}, {87.7347, -86.1827, 83.1793}},
        Case{{0, 0, 1}, {32.2970, 79.1875, -107.8602}}}) {
    const flip::Vec3 lab = flip::xyz_to_lab(flip::linear_rgb_to_xyz(c.rgb));
    for (int k = 0; k < 3; ++k) CHECK(std::fabs(lab[size_t(k)] - c.lab[size_t(k)]) < 0.02);
  }
  // FLIP's largest distance from those published values.
  auto hunt = [](const flip::Vec3& l) {
    return flip::Vec3{l[0], 0.01 * l[0] * l[1], 0.01 * l[0] * l[2]};
  };
  const double published = std::pow(
      flip::hyab(hunt({87.7347, -86.1827, 83.1793}), hunt({32.2970, 79.1875, -107.8602})), 0.7);
  CHECK(flip::max_colour_distance() == doctest::Approx(published).epsilon(1e-4));
}

TEST_CASE("flip: no two colours of the RGB cube are farther apart than green and blue") {
  // The colour error reaches 1 only at c_max: check it bounds every pair on a 9^3 grid.
  std::vector<flip::Vec3> labs;
  for (int r = 0; r <= 8; ++r)
    for (int g = 0; g <= 8; ++g)
      for (int b = 0; b <= 8; ++b)
        labs.push_back(flip::hunt_adjust(
            flip::xyz_to_lab(flip::linear_rgb_to_xyz({r / 8.0, g / 8.0, b / 8.0}))));
  double worst = 0;
  for (const auto& p : labs)
    for (const auto& q : labs) worst = std::max(worst, flip::hyab(p, q));
  CHECK(std::pow(worst, 0.7) <= flip::max_colour_distance() + 1e-12);
  CHECK(flip::max_colour_distance() == doctest::Approx(41.2).epsilon(0.01));
}

TEST_CASE("flip: kernels at 67 ppd: radii 10 and 9, normalised as the paper says") {
  const flip::CsfFilters csf = flip::csf_filters(67);
  CHECK(csf.radius == 10);
  for (const flip::CsfFilter* f : {&csf.y, &csf.cx, &csf.cz}) {
    double total = 0;  // the 2-D kernel's sum
    for (size_t k = 0; k < f->gaussians.size(); ++k) {
      double s = 0;
      for (double w : f->gaussians[k].w) s += w;
      total += f->scales[k] * s * s;
    }
    CHECK(total == doctest::Approx(1.0).epsilon(1e-14));
  }
  CHECK(csf.cz.gaussians.size() == 2);
  const flip::FeatureFilters ff = flip::feature_filters(67);
  CHECK(ff.radius == 9);
  CHECK(ff.sigma == doctest::Approx(2.747));
  double g = 0;
  for (double w : ff.gaussian.w) g += w;
  CHECK(g == doctest::Approx(1.0).epsilon(1e-14));
  for (const flip::Kernel1d* k : {&ff.edge, &ff.point}) {
    double positive = 0, negative = 0;
    for (double w : k->w) (w > 0 ? positive : negative) += w;
    CHECK(positive == doctest::Approx(1.0).epsilon(1e-14));
    CHECK(negative == doctest::Approx(-1.0).epsilon(1e-14));
  }
  // The tone mapper's inverse.
  const flip::ToneMapper aces = flip::ToneMapper::aces();
  CHECK(aces(aces.inverse(0.85)) == doctest::Approx(0.85).epsilon(1e-14));
  CHECK(aces.inverse(0.85) == doctest::Approx(2.1188).epsilon(1e-4));
}

TEST_CASE("flip: identical images give 0 everywhere, LDR and HDR") {
  const Image a = noise(70, 40, 7, 0.0f, 1.0f);
  for (const flip::Mode mode : {flip::Mode::kSrgb, flip::Mode::kHdr}) {
    const flip::Result r = run(a, a, mode);
    REQUIRE(r.computed);
    CHECK(std::all_of(r.error.begin(), r.error.end(), [](float e) { return e == 0; }));
    CHECK(r.figures.mean == 0);
    CHECK(r.figures.max == 0);
    CHECK(r.figures.max_x == -1);
  }
}

TEST_CASE("flip: a constant offset gives the closed-form colour error everywhere") {
  // Two uniform greys: the filters leave a constant image as it is and see no feature, and
  // for a grey a = b = 0, so FLIP is the map of |L1 - L2|^0.7, L the CIE lightness of the
  // decoded value.
  for (const auto& [v1, v2] :
       {std::pair{0.5f, 0.6f}, std::pair{0.1f, 0.105f}, std::pair{0.0f, 1.0f}}) {
    const flip::Result r =
        run(uniform(24, 20, v1, v1, v1), uniform(24, 20, v2, v2, v2), flip::Mode::kSrgb);
    REQUIRE(r.computed);
    const double l1 = cie_lightness(glint::image::srgb_decode(v1));
    const double l2 = cie_lightness(glint::image::srgb_decode(v2));
    const double expected = colour_error_of({l1, 0, 0}, {l2, 0, 0}, flip::max_colour_distance());
    for (float e : r.error) CHECK(e == doctest::Approx(expected).epsilon(1e-6));
    CHECK(r.figures.mean == doctest::Approx(expected).epsilon(1e-6));
  }
  // The test's own lightness: sRGB 0.5 grey is L* 53.39, the textbook value.
  CHECK(cie_lightness(glint::image::srgb_decode(0.5)) == doctest::Approx(53.389).epsilon(1e-4));
}

TEST_CASE("flip: one bright pixel is seen within the filters' reach and nowhere else") {
  const int n = 41, c = 20;
  const Image black = uniform(n, n, 0, 0, 0);
  Image dot = black;
  for (int k = 0; k < 3; ++k) dot.at(c, c, k) = 1;
  double previous = 2;
  for (const double ppd : {30.0, 67.0, 150.0}) {
    const flip::Result r = run(black, dot, flip::Mode::kSrgb, 2, ppd);
    REQUIRE(r.computed);
    const int reach = std::max(flip::csf_filters(ppd).radius, flip::feature_filters(ppd).radius);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const float e = r.error[size_t(y * n + x)];
        if (std::abs(x - c) > reach || std::abs(y - c) > reach) CHECK(e == 0);
        // Symmetric under mirroring (the kernels are; sums in mirrored order may round
        // differently).
        CHECK(e == doctest::Approx(r.error[size_t(y * n + (2 * c - x))]).epsilon(1e-9));
        CHECK(e == doctest::Approx(r.error[size_t((2 * c - y) * n + x)]).epsilon(1e-9));
      }
    MESSAGE("one white pixel on black at " << ppd << " ppd: FLIP max " << r.figures.max << ", mean "
                                           << r.figures.mean);
    CHECK(r.figures.max_x == c);
    CHECK(r.figures.max_y == c);
    // A smaller pixel (more pixels per degree) is harder to see.
    CHECK(r.figures.max < previous);
    previous = r.figures.max;
    // At the default ppd a lone white pixel on black is plain to see (0.865).
    if (ppd == 67.0) CHECK(r.figures.max > 0.5);
  }
}

TEST_CASE("flip: the tiled separable pipeline equals a direct 2-D evaluation of the equations") {
  // 300 x 70 crosses a tile column (256) and a row boundary (64); the noise has every hue,
  // so all three contrast sensitivity filters and both detectors matter.
  const Image a = noise(300, 70, 11, 0.0f, 1.0f), b = noise(300, 70, 12, 0.0f, 1.0f);
  Image near = a;
  for (size_t i = 0; i < near.pixels.size(); i += 7) near.pixels[i] *= 0.9f;
  for (const Image* test : {&b, static_cast<const Image*>(&near)}) {
    const flip::Result r = run(a, *test, flip::Mode::kDisplayLinear, 3, 40);
    REQUIRE(r.computed);
    const std::vector<double> direct = direct_flip(a, *test, 40);
    double worst = 0;
    for (size_t i = 0; i < direct.size(); ++i)
      worst = std::max(worst, std::fabs(double(r.error[i]) - direct[i]));
    CHECK(worst < 1e-6);  // float storage of the map; the sums agree to ~1e-13
  }
}

TEST_CASE("flip: HDR-FLIP at one exposure is LDR-FLIP of the tone-mapped images") {
  const Image a = noise(40, 30, 3, 0.0f, 4.0f), b = noise(40, 30, 4, 0.0f, 4.0f);
  const double c = 0.75;
  const flip::ToneMapper aces = flip::ToneMapper::aces();
  auto tone_mapped = [&](const Image& im) {
    Image out = im;
    for (float& v : out.pixels) v = float(std::clamp(aces(std::exp2(c) * v), 0.0, 1.0));
    return out;
  };
  const flip::Result hdr = run(a, b, flip::Mode::kHdr, 2, 67, flip::ExposureRange{c, c, 1});
  // The LDR run gets the tone-mapped values as floats; HDR keeps them in double, so the two
  // agree to float precision, not to the bit.
  const flip::Result ldr = run(tone_mapped(a), tone_mapped(b), flip::Mode::kDisplayLinear);
  REQUIRE(hdr.computed);
  REQUIRE(ldr.computed);
  for (size_t i = 0; i < hdr.error.size(); ++i)
    CHECK(hdr.error[i] == doctest::Approx(ldr.error[i]).epsilon(1e-5));
}

TEST_CASE("flip: HDR-FLIP is the per-pixel maximum over its exposures") {
  const Image a = noise(50, 20, 5, 0.0f, 8.0f), b = noise(50, 20, 6, 0.0f, 8.0f);
  const flip::Result all = run(a, b, flip::Mode::kHdr, 2, 67, flip::ExposureRange{-2, 1, 4});
  REQUIRE(all.computed);
  CHECK(all.schedule.exposures() == std::vector<double>{-2, -1, 0, 1});
  std::vector<flip::Result> each;
  for (const double c : {-2.0, -1.0, 0.0, 1.0})
    each.push_back(run(a, b, flip::Mode::kHdr, 2, 67, flip::ExposureRange{c, c, 1}));
  for (size_t i = 0; i < all.error.size(); ++i) {
    float best = -1;
    int at = -1;
    for (int k = 0; k < 4; ++k)
      if (each[size_t(k)].error[i] > best) best = each[size_t(k)].error[i], at = k;
    CHECK(all.error[i] == best);  // the same arithmetic per exposure: the same bits
    CHECK(all.exposure_index[i] == at);
  }
}

TEST_CASE("flip: HDR-FLIP's automatic exposures from the maximum and the median luminance") {
  // Half the pixels at luminance 4, half at 0.25 (greys): the lower median is 0.25.
  Image ref = uniform(10, 10, 4, 4, 4);
  for (int y = 5; y < 10; ++y)
    for (int x = 0; x < 10; ++x)
      for (int k = 0; k < 3; ++k) ref.at(x, y, k) = 0.25f;
  const double x_t = flip::ToneMapper::aces().inverse(0.85);
  const flip::ExposureSchedule s = flip::exposure_schedule(ref, ref);
  CHECK(s.automatic);
  CHECK(s.note.empty());
  CHECK(s.range.start == doctest::Approx(std::log2(x_t / 4.0)).epsilon(1e-12));
  CHECK(s.range.stop == doctest::Approx(std::log2(x_t / 0.25)).epsilon(1e-12));
  CHECK(s.range.count == 4);  // ceil(4 stops)
  // A uniform image: start = stop, still two exposures (max(2, ceil(0))).
  const flip::ExposureSchedule flat =
      flip::exposure_schedule(uniform(4, 4, 1, 1, 1), uniform(4, 4, 1, 1, 1));
  CHECK(flat.range.start == flat.range.stop);
  CHECK(flat.range.count == 2);
  // No value above 1 is not degenerate: the range starts above 0.
  const flip::ExposureSchedule ldr =
      flip::exposure_schedule(noise(8, 8, 1, 0.1f, 0.9f), noise(8, 8, 2, 0.1f, 0.9f));
  CHECK(ldr.note.empty());
  CHECK(ldr.range.start > 0);
}

TEST_CASE("flip: degenerate exposure ranges take a stated fallback, never a NaN") {
  // More than half black: the stop exposure comes from the lit pixels' median.
  Image mostly_black = uniform(10, 10, 0, 0, 0);
  for (int x = 0; x < 10; ++x)
    for (int y = 0; y < 3; ++y)
      for (int k = 0; k < 3; ++k) mostly_black.at(x, y, k) = y == 0 ? 2.0f : 0.5f;
  const flip::ExposureSchedule s = flip::exposure_schedule(mostly_black, mostly_black);
  CHECK(s.note.find("median luminance is 0 (70 of 100 pixels black)") != std::string::npos);
  const double x_t = flip::ToneMapper::aces().inverse(0.85);
  CHECK(s.range.start == doctest::Approx(std::log2(x_t / 2.0)));
  CHECK(s.range.stop == doctest::Approx(std::log2(x_t / 0.5)));  // lit: 20 at 0.5, 10 at 2
  // A black reference: the test image's range.
  const Image black = uniform(6, 6, 0, 0, 0), grey = uniform(6, 6, 0.5f, 0.5f, 0.5f);
  const flip::ExposureSchedule from_test = flip::exposure_schedule(black, grey);
  CHECK(from_test.note.find("the range is the test image's") != std::string::npos);
  CHECK(std::isfinite(from_test.range.start));
  CHECK(from_test.range.start == doctest::Approx(std::log2(x_t / 0.5)));
  const flip::Result r = run(black, grey, flip::Mode::kHdr);
  REQUIRE(r.computed);
  CHECK(r.figures.mean > 0.5);  // black against a visible grey is an error, not a silent 0
  // Both black (or negative): one exposure, and no error.
  const flip::Result none = run(black, uniform(6, 6, -1, -2, -3), flip::Mode::kHdr);
  REQUIRE(none.computed);
  CHECK(none.schedule.range.count == 1);
  CHECK(none.schedule.note.find("neither image") != std::string::npos);
  CHECK(none.figures.max == 0);
  // The extremes of float: finite exposures, finite figures.
  Image extreme = uniform(4, 4, 3e38f, 3e38f, 3e38f);
  extreme.at(0, 0, 0) = 1e-44f;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 2; ++x)
      for (int k = 0; k < 3; ++k) extreme.at(x, y, k) = 1e-44f;
  const flip::Result e = run(extreme, uniform(4, 4, 1, 1, 1), flip::Mode::kHdr);
  REQUIRE(e.computed);
  CHECK(std::isfinite(e.schedule.range.start));
  CHECK(std::isfinite(e.schedule.range.stop));
  CHECK(std::all_of(e.error.begin(), e.error.end(),
                    [](float v) { return std::isfinite(v) && v >= 0 && v <= 1; }));
}

TEST_CASE("flip: what FLIP cannot compare is said, not computed") {
  Image a = noise(8, 8, 1, 0, 1), b = a;
  b.at(3, 5, 1) = std::numeric_limits<float>::quiet_NaN();
  const flip::Result nan = run(a, b, flip::Mode::kHdr);
  CHECK_FALSE(nan.computed);
  CHECK(nan.comparable);
  CHECK(nan.reason == "a NaN at (3, 5) in channel G of the test image: FLIP is not defined for it");
  CHECK(flip::judge(nan, {}).verdict == glint::diff::DiffResult::Verdict::kFail);
  const flip::Result size = run(a, noise(8, 9, 1, 0, 1), flip::Mode::kHdr);
  CHECK_FALSE(size.comparable);
  CHECK(flip::judge(size, {}).verdict == glint::diff::DiffResult::Verdict::kMismatch);
  Image gray(8, 8, {"Y"});
  const flip::Result channels = run(a, gray, flip::Mode::kHdr);
  CHECK_FALSE(channels.comparable);
  CHECK(channels.reason.find("the test image has Y") != std::string::npos);
  ThreadPool pool(1);
  flip::Options bad;
  bad.ppd = 0;
  CHECK_THROWS_AS(flip::compare(a, a, bad, pool), std::invalid_argument);
  bad.ppd = 67;
  bad.exposure = flip::ExposureRange{2, 1, 3};
  CHECK_THROWS_AS(flip::compare(a, a, bad, pool), std::invalid_argument);
}

TEST_CASE("flip: pooled figures") {
  std::vector<float> e;
  for (int i = 0; i < 10; ++i) e.push_back(float(i) / 10);
  std::swap(e[2], e[9]);  // order must not matter except for the maximum's place
  const flip::Figures f = flip::pool(e, 5);
  CHECK(f.mean == doctest::Approx(0.45));
  CHECK(f.p95 == doctest::Approx(0.9));  // the 10th of 10
  CHECK(f.p99 == doctest::Approx(0.9));
  CHECK(f.weighted_median == doctest::Approx(0.7));  // 0+..+0.6 = 2.1, +0.7 = 2.8 > 2.25
  CHECK(f.max == doctest::Approx(0.9));
  CHECK(f.max_x == 2);
  CHECK(f.max_y == 0);
  std::vector<float> big(1000, 0.0f);
  for (int i = 0; i < 1000; ++i) big[size_t(i)] = float(i) / 1000;
  const flip::Figures g = flip::pool(big, 100);
  CHECK(g.p95 == doctest::Approx(0.949));  // the 950th smallest
  CHECK(g.p99 == doctest::Approx(0.989));
}

TEST_CASE("flip: the same bits for 1, 2 and 3 threads") {
  const Image a = noise(300, 130, 21, 0, 3), b = noise(300, 130, 22, 0, 3);
  const flip::Result one = run(a, b, flip::Mode::kHdr, 1);
  for (const int threads : {2, 3}) {
    const flip::Result r = run(a, b, flip::Mode::kHdr, threads);
    CHECK(r.error == one.error);
    CHECK(r.exposure_index == one.exposure_index);
    CHECK(r.figures.mean == one.figures.mean);
  }
}

TEST_CASE("flip: the heat map is magma with a colour bar under it") {
  const Image a = uniform(64, 8, 0, 0, 0), b = uniform(64, 8, 1, 1, 1);
  const flip::Result r = run(a, b, flip::Mode::kSrgb);
  const Image heat = flip::heat_map(r);
  CHECK(heat.width == 64);
  CHECK(heat.height > 8 + 12);
  // Black against white is FLIP's near-maximal error: a bright magma entry.
  CHECK(heat.at(10, 4, 0) > 0.9f);
  // The bar runs from magma's black (left) to its light yellow (right).
  const int bar = 8 + 4 + 6;
  CHECK(heat.at(0, bar, 0) < 0.01f);
  CHECK(heat.at(63, bar, 0) > 0.98f);
  CHECK(heat.at(63, bar, 2) == doctest::Approx(0.749504f));
}
