// LDR-FLIP and HDR-FLIP (see flip.h): the tile pipeline, the exposure schedule, pooling.
#include "glint/diff/flip.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "glint/core/format_number.h"
#include "glint/core/scratch_pool.h"
#include "glint/diff/flip_colour.h"
#include "glint/diff/flip_filters.h"

namespace glint::diff::flip {

namespace {

// FLIP's colour and feature pipelines; HDR-FLIP, "Computing Start and Stop Exposures" (t).
constexpr double kQc = 0.7, kPc = 0.4, kPt = 0.95, kQf = 0.5;
constexpr double kToneTarget = 0.85;

// Output tiles: each is computed by one thread from a padded copy of its neighbourhood. 64 x
// 256 keeps a tile's working set at a few MiB for any image width while the halo (the
// kernels' radius, 10 pixels at 67 ppd) adds under a third to the work.
constexpr int kTileRows = 64, kTileColumns = 256;

struct Rgb {
  int r = -1, g = -1, b = -1;
};

Rgb rgb_channels(const image::Image& im) {
  return {im.channel_index("R"), im.channel_index("G"), im.channel_index("B")};
}

double clamp01(double v) { return v < 0 ? 0 : (v > 1 ? 1 : v); }

// HDR-FLIP's luminance of linear RGB, negative values counted as 0 (as the tone mapper does).
double luminance(double r, double g, double b) {
  return 0.2126 * std::max(r, 0.0) + 0.7152 * std::max(g, 0.0) + 0.0722 * std::max(b, 0.0);
}

std::vector<double> luminances(const image::Image& im) {
  const Rgb c = rgb_channels(im);
  std::vector<double> y(size_t(im.width) * size_t(im.height));
  for (int py = 0; py < im.height; ++py)
    for (int px = 0; px < im.width; ++px)
      y[size_t(py) * size_t(im.width) + size_t(px)] =
          luminance(im.at(px, py, c.r), im.at(px, py, c.g), im.at(px, py, c.b));
  return y;
}

// Element floor((n - 1) / 2) of the sorted values (n > 0).
double lower_median(std::vector<double> v) {
  const auto mid = v.begin() + std::ptrdiff_t((v.size() - 1) / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

std::string count_phrase(size_t n, size_t total) {
  std::ostringstream s;
  s << n << " of " << total;
  return s.str();
}

// One tile's working planes, for one image: the padded region's YCxCz and feature
// luminance, then the horizontal pass's results for the padded rows.
struct TilePlanes {
  int pw = 0, ph = 0, ow = 0;  // padded width and height, output width
  std::vector<double> ycc[3], lum;
  // Horizontal pass, ph rows x ow columns: CSF per channel (cz: one plane per Gaussian),
  // then the feature luminance convolved with the Gaussian, the edge and the point kernel.
  std::vector<double> hy, hcx, hcz[2], hg, he, hp;

  // Sized for a tile; every value is written before it is read (prepare() fills the padded
  // planes, the horizontal pass every output), so a reused object needs no clearing.
  void resize(int padded_w, int padded_h, int out_w, size_t cz_terms) {
    pw = padded_w, ph = padded_h, ow = out_w;
    const size_t n = size_t(pw) * size_t(ph), m = size_t(ph) * size_t(ow);
    for (auto& p : ycc) p.resize(n);
    lum.resize(n);
    hy.resize(m), hcx.resize(m), hg.resize(m), he.resize(m), hp.resize(m);
    for (size_t k = 0; k < 2; ++k) hcz[k].resize(k < cz_terms ? m : 0);
  }
};

// out[x] = sum_i w[i] in[x + R - i], for the ow outputs of one row: taps in order -r .. r,
// so every output's sum has a fixed order; the loop over x inside keeps it vectorisable.
void convolve_row(const double* in, int pad, int ow, const Kernel1d& k, double* out) {
  for (int x = 0; x < ow; ++x) out[x] = 0;
  for (int i = -k.radius; i <= k.radius; ++i) {
    const double w = k.w[size_t(i + k.radius)];
    const double* src = in + pad - i;
    for (int x = 0; x < ow; ++x) out[x] += w * src[x];
  }
}

// The vertical pass at output row `row` (padded row index row + pad) of a plane of `ow`
// columns: sum_j w[j] plane[row + pad - j].
void convolve_column(const std::vector<double>& plane, int ow, int row, int pad, const Kernel1d& k,
                     double scale, double* out, bool accumulate) {
  if (!accumulate)
    for (int x = 0; x < ow; ++x) out[x] = 0;
  for (int j = -k.radius; j <= k.radius; ++j) {
    const double w = k.w[size_t(j + k.radius)] * scale;
    const double* src = plane.data() + size_t(row + pad - j) * size_t(ow);
    for (int x = 0; x < ow; ++x) out[x] += w * src[x];
  }
}

struct Pipeline {
  const image::Image& reference;
  const image::Image& test;
  Rgb cref, ctest;
  Mode mode;
  CsfFilters csf;
  FeatureFilters features;
  int pad = 0;  // the larger radius
  double cmax = 0;
  ToneMapper tone = ToneMapper::aces();

  // Display-linear RGB in [0, 1] of image pixel (x, y) at exposure scale `scale` (kHdr).
  Vec3 display_rgb(const image::Image& im, const Rgb& c, int x, int y, double scale) const {
    const double v[3] = {im.at(x, y, c.r), im.at(x, y, c.g), im.at(x, y, c.b)};
    Vec3 out;
    for (int k = 0; k < 3; ++k) {
      switch (mode) {
        case Mode::kSrgb:
          out[size_t(k)] = srgb_to_linear(v[k]);
          break;
        case Mode::kDisplayLinear:
          out[size_t(k)] = clamp01(v[k]);
          break;
        case Mode::kHdr:
          out[size_t(k)] = clamp01(tone(scale * v[k]));
          break;
      }
    }
    return out;
  }

  // Fills `p` for the tile [x0, x0 + ow) x [y0, y0 + oh) of image `im`.
  void prepare(const image::Image& im, const Rgb& c, int x0, int y0, int ow, int oh, double scale,
               TilePlanes& p) const {
    p.resize(ow + 2 * pad, oh + 2 * pad, ow, csf.cz.gaussians.size());
    for (int py = 0; py < p.ph; ++py) {
      const int y = std::clamp(y0 - pad + py, 0, im.height - 1);
      for (int px = 0; px < p.pw; ++px) {
        const int x = std::clamp(x0 - pad + px, 0, im.width - 1);
        const Vec3 ycc = xyz_to_ycxcz(linear_rgb_to_xyz(display_rgb(im, c, x, y, scale)));
        const size_t i = size_t(py) * size_t(p.pw) + size_t(px);
        for (size_t k = 0; k < 3; ++k) p.ycc[k][i] = ycc[k];
        // FLIP, feature pipeline: the achromatic channel normalised to [0, 1], (Y + 16) / 116.
        p.lum[i] = (ycc[0] + 16.0) / 116.0;
      }
    }
    for (int py = 0; py < p.ph; ++py) {
      const size_t in = size_t(py) * size_t(p.pw), out = size_t(py) * size_t(ow);
      convolve_row(p.ycc[0].data() + in, pad, ow, csf.y.gaussians[0], p.hy.data() + out);
      convolve_row(p.ycc[1].data() + in, pad, ow, csf.cx.gaussians[0], p.hcx.data() + out);
      for (size_t k = 0; k < csf.cz.gaussians.size(); ++k)
        convolve_row(p.ycc[2].data() + in, pad, ow, csf.cz.gaussians[k], p.hcz[k].data() + out);
      convolve_row(p.lum.data() + in, pad, ow, features.gaussian, p.hg.data() + out);
      convolve_row(p.lum.data() + in, pad, ow, features.edge, p.he.data() + out);
      convolve_row(p.lum.data() + in, pad, ow, features.point, p.hp.data() + out);
    }
  }

  // The vertical pass of output row `row`: the filtered YCxCz and the feature magnitudes.
  struct RowResult {
    std::vector<double> y, cx, cz, ex, ey, px, py;
    void resize(int ow) {  // convolve_column clears or overwrites what it accumulates
      for (auto* v : {&y, &cx, &cz, &ex, &ey, &px, &py}) v->resize(size_t(ow));
    }
  };

  void vertical(const TilePlanes& p, int row, RowResult& r) const {
    const int ow = p.ow;
    r.resize(ow);
    convolve_column(p.hy, ow, row, pad, csf.y.gaussians[0], csf.y.scales[0], r.y.data(), false);
    convolve_column(p.hcx, ow, row, pad, csf.cx.gaussians[0], csf.cx.scales[0], r.cx.data(), false);
    for (size_t k = 0; k < csf.cz.gaussians.size(); ++k)
      convolve_column(p.hcz[k], ow, row, pad, csf.cz.gaussians[k], csf.cz.scales[k], r.cz.data(),
                      k > 0);
    // Separated detectors (note, eqs. 25-27): x-derivatives are the horizontal derivative
    // pass followed by the Gaussian, y-derivatives the horizontal Gaussian followed by the
    // derivative.
    convolve_column(p.he, ow, row, pad, features.gaussian, 1.0, r.ex.data(), false);
    convolve_column(p.hg, ow, row, pad, features.edge, 1.0, r.ey.data(), false);
    convolve_column(p.hp, ow, row, pad, features.gaussian, 1.0, r.px.data(), false);
    convolve_column(p.hg, ow, row, pad, features.point, 1.0, r.py.data(), false);
  }

  // The Hunt-adjusted CIELAB of a filtered YCxCz value (FLIP, colour pipeline: back to linear
  // RGB, clamped to [0, 1] since the filters can leave the gamut, then CIELAB).
  static Vec3 filtered_lab(double y, double cx, double cz) {
    Vec3 rgb = xyz_to_linear_rgb(ycxcz_to_xyz({y, cx, cz}));
    for (double& v : rgb) v = clamp01(v);
    return hunt_adjust(xyz_to_lab(linear_rgb_to_xyz(rgb)));
  }

  // FLIP, colour pipeline: the HyAB distance raised to q_c, mapped to [0, 1].
  double colour_error(const Vec3& a, const Vec3& b) const {
    const double d = std::pow(hyab(a, b), kQc);
    if (d < kPc * cmax) return kPt / (kPc * cmax) * d;
    return kPt + (d - kPc * cmax) / (cmax - kPc * cmax) * (1.0 - kPt);
  }

  // One tile at one exposure: writes max(error, existing) into the error map.
  void tile(int x0, int y0, int ow, int oh, double scale, int exposure_index, TilePlanes& pr,
            TilePlanes& pt, RowResult& rr, RowResult& rt, std::vector<float>& error,
            std::vector<uint16_t>* index) const {
    prepare(reference, cref, x0, y0, ow, oh, scale, pr);
    prepare(test, ctest, x0, y0, ow, oh, scale, pt);
    for (int row = 0; row < oh; ++row) {
      vertical(pr, row, rr);
      vertical(pt, row, rt);
      for (int x = 0; x < ow; ++x) {
        const size_t i = size_t(x);
        const double dc = colour_error(filtered_lab(rr.y[i], rr.cx[i], rr.cz[i]),
                                       filtered_lab(rt.y[i], rt.cx[i], rt.cz[i]));
        const double edge_r = std::sqrt(rr.ex[i] * rr.ex[i] + rr.ey[i] * rr.ey[i]);
        const double edge_t = std::sqrt(rt.ex[i] * rt.ex[i] + rt.ey[i] * rt.ey[i]);
        const double point_r = std::sqrt(rr.px[i] * rr.px[i] + rr.py[i] * rr.py[i]);
        const double point_t = std::sqrt(rt.px[i] * rt.px[i] + rt.py[i] * rt.py[i]);
        // FLIP, feature pipeline: the feature difference, normalised by sqrt 2 (the largest
        // magnitude the normalised detectors give), raised to q_f.
        const double df = std::pow(
            std::max(std::fabs(edge_r - edge_t), std::fabs(point_r - point_t)) / std::sqrt(2.0),
            kQf);
        // FLIP, the final error: the colour error raised to 1 - feature error.
        const float e = static_cast<float>(std::pow(dc, 1.0 - df));
        const size_t at = size_t(y0 + row) * size_t(reference.width) + size_t(x0 + x);
        if (exposure_index == 0 || e > error[at]) {
          error[at] = e;
          if (index) (*index)[at] = uint16_t(exposure_index);
        }
      }
    }
  }
};

// The first NaN or infinity in R, G, B, row-major, as a phrase; "" when none.
std::string first_nonfinite(const image::Image& im, const Rgb& c, const char* which) {
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      for (const int ch : {c.r, c.g, c.b}) {
        const float v = im.at(x, y, ch);
        if (std::isfinite(v)) continue;
        return std::string(std::isnan(v) ? "a NaN" : "an infinity") + " at (" + std::to_string(x) +
               ", " + std::to_string(y) + ") in channel " + im.channels[size_t(ch)] + " of the " +
               which + " image";
      }
  return "";
}

}  // namespace

const char* mode_name(Mode mode) {
  switch (mode) {
    case Mode::kSrgb:
      return "LDR-FLIP (sRGB input)";
    case Mode::kDisplayLinear:
      return "LDR-FLIP (display-linear input)";
    default:
      return "HDR-FLIP";
  }
}

void validate(const ExposureRange& r) {
  auto bad = [&](const std::string& why) {
    throw std::invalid_argument("exposure range " + format_number(r.start, 6) + "," +
                                format_number(r.stop, 6) + "," + std::to_string(r.count) + ": " +
                                why);
  };
  if (!std::isfinite(r.start) || !std::isfinite(r.stop)) bad("start and stop must be finite");
  if (std::fabs(r.start) > kMaxExposure || std::fabs(r.stop) > kMaxExposure)
    bad("start and stop must lie within +-" + format_number(kMaxExposure, 6) + " stops");
  if (r.start > r.stop) bad("start must not exceed stop");
  if (r.count < 1 || r.count > kMaxCount)
    bad("count must be in [1, " + std::to_string(kMaxCount) + "]");
  if (r.count == 1 && r.start != r.stop) bad("one exposure needs start = stop");
}

std::vector<double> ExposureSchedule::exposures() const {
  std::vector<double> c(size_t(range.count));
  for (int i = 0; i < range.count; ++i)
    c[size_t(i)] = range.count == 1
                       ? range.start
                       : range.start + (range.stop - range.start) * i / double(range.count - 1);
  return c;
}

ExposureSchedule exposure_schedule(const image::Image& reference, const image::Image& test) {
  ExposureSchedule s;
  std::vector<double> y = luminances(reference);
  const char* source = "reference";
  double y_max = y.empty() ? 0 : *std::max_element(y.begin(), y.end());
  if (!(y_max > 0)) {
    y = luminances(test);
    y_max = y.empty() ? 0 : *std::max_element(y.begin(), y.end());
    if (!(y_max > 0)) {
      s.range = {0, 0, 1};
      s.note = "neither image has a pixel with luminance > 0: one exposure, 0";
      return s;
    }
    source = "test";
    s.note = "the reference has no pixel with luminance > 0: the range is the test image's";
  }
  double y_median = lower_median(y);
  if (!(y_median > 0)) {
    std::vector<double> lit;
    for (const double v : y)
      if (v > 0) lit.push_back(v);
    y_median = lower_median(lit);
    s.note += std::string(s.note.empty() ? "" : "; ") + "the " + source +
              "'s median luminance is 0 (" + count_phrase(y.size() - lit.size(), y.size()) +
              " pixels black): the stop exposure is from the median of its " +
              std::to_string(lit.size()) + " pixels with luminance > 0";
  }
  const double x_t = ToneMapper::aces().inverse(kToneTarget);
  s.range.start = std::log2(x_t / y_max);
  s.range.stop = std::log2(x_t / y_median);
  s.range.count = std::max(2, int(std::ceil(s.range.stop - s.range.start)));
  return s;
}

Figures pool(const std::vector<float>& error, int width) {
  Figures f;
  if (error.empty()) return f;
  double total = 0;
  for (size_t i = 0; i < error.size(); ++i) {
    total += error[i];
    if (error[i] > f.max)
      f.max = error[i], f.max_x = int(i % size_t(width)), f.max_y = int(i / size_t(width));
  }
  const double n = double(error.size());
  f.mean = total / n;
  std::vector<float> sorted = error;
  std::sort(sorted.begin(), sorted.end());
  auto rank = [&](double p) {  // nearest rank: the ceil(p n)-th smallest
    const size_t k = size_t(std::ceil(p * n));
    return double(sorted[std::clamp<size_t>(k, 1, sorted.size()) - 1]);
  };
  f.p95 = rank(0.95);
  f.p99 = rank(0.99);
  // The running sum in sorted order, as the reference implementation's weighted percentile.
  double running = 0;
  for (const float v : sorted) {
    running += v;
    if (running > 0.5 * total) {
      f.weighted_median = v;
      break;
    }
  }
  return f;
}

Result compare(const image::Image& reference, const image::Image& test, const Options& options,
               ThreadPool& pool_) {
  if (!(options.ppd >= kMinPpd && options.ppd <= kMaxPpd))
    throw std::invalid_argument("pixels per degree must be in [" + format_number(kMinPpd, 6) +
                                ", " + format_number(kMaxPpd, 6) + "], got " +
                                format_number(options.ppd, 6));
  if (options.exposure) {
    if (options.mode != Mode::kHdr)
      throw std::invalid_argument("an exposure range is for HDR-FLIP only");
    validate(*options.exposure);
  }
  Result r;
  r.mode = options.mode;
  r.ppd = options.ppd;
  if (reference.width != test.width || reference.height != test.height) {
    r.comparable = false;
    r.reason = "sizes differ: " + std::to_string(reference.width) + "x" +
               std::to_string(reference.height) + " against " + std::to_string(test.width) + "x" +
               std::to_string(test.height);
    return r;
  }
  if (reference.width < 1 || reference.height < 1) {
    r.comparable = false;
    r.reason = "the images have no pixels";
    return r;
  }
  const Rgb cref = rgb_channels(reference), ctest = rgb_channels(test);
  for (const auto& [c, im, which] :
       {std::tuple{cref, &reference, "reference"}, std::tuple{ctest, &test, "test"}})
    if (c.r < 0 || c.g < 0 || c.b < 0) {
      std::string names;
      for (const auto& n : im->channels) names += (names.empty() ? "" : ",") + n;
      r.comparable = false;
      r.reason = std::string("FLIP compares R, G, B; the ") + which + " image has " + names;
      return r;
    }
  for (const auto& [c, im, which] :
       {std::tuple{cref, &reference, "reference"}, std::tuple{ctest, &test, "test"}}) {
    const std::string bad = first_nonfinite(*im, c, which);
    if (!bad.empty()) {
      r.reason = bad + ": FLIP is not defined for it";
      return r;
    }
  }

  r.width = reference.width, r.height = reference.height;
  std::vector<double> exposures = {0.0};
  if (options.mode == Mode::kHdr) {
    if (options.exposure) {
      r.schedule.range = *options.exposure;
      r.schedule.automatic = false;
    } else {
      r.schedule = exposure_schedule(reference, test);
    }
    exposures = r.schedule.exposures();
  }

  Pipeline p{reference,
             test,
             cref,
             ctest,
             options.mode,
             csf_filters(options.ppd),
             feature_filters(options.ppd)};
  p.pad = std::max(p.csf.radius, p.features.radius);
  p.cmax = max_colour_distance();

  const size_t n = size_t(r.width) * size_t(r.height);
  r.error.assign(n, 0.0f);
  if (options.mode == Mode::kHdr) r.exposure_index.assign(n, 0);
  const int tiles_x = (r.width + kTileColumns - 1) / kTileColumns;
  const int tiles_y = (r.height + kTileRows - 1) / kTileRows;
  const int count = int(exposures.size());
  // One tile's working set per worker, reused from tile to tile (core/scratch_pool.h: nothing
  // of it reaches a result unwritten).
  struct Scratch {
    TilePlanes pr, pt;
    Pipeline::RowResult rr, rt;
  };
  ScratchPool<Scratch> scratch;
  for (int e = 0; e < count; ++e) {
    const double scale = std::exp2(exposures[size_t(e)]);
    pool_.run(int64_t(tiles_x) * tiles_y, [&](int64_t t) {
      const int tx = int(t % tiles_x), ty = int(t / tiles_x);
      const int x0 = tx * kTileColumns, y0 = ty * kTileRows;
      const int ow = std::min(kTileColumns, r.width - x0), oh = std::min(kTileRows, r.height - y0);
      std::unique_ptr<Scratch> s = scratch.take();
      p.tile(x0, y0, ow, oh, scale, e, s->pr, s->pt, s->rr, s->rt, r.error,
             options.mode == Mode::kHdr ? &r.exposure_index : nullptr);
      scratch.give_back(std::move(s));
    });
    if (options.progress) options.progress(e + 1, count);
  }
  r.figures = pool(r.error, r.width);
  r.computed = true;
  return r;
}

}  // namespace glint::diff::flip
