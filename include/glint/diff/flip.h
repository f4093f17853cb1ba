// glint/diff/flip.h -- FLIP, the perceptual image difference GPU projects judge renders by:
// LDR-FLIP (Andersson, Nilsson, Akenine-Moller, Oskarsson, Astrom and Fairchild, "FLIP: A
// Difference Evaluator for Alternating Images", Proc. ACM Comput. Graph. Interact. Tech. 3(2),
// HPG 2020) and HDR-FLIP (Andersson, Nilsson, Shirley and Akenine-Moller, "Visualizing Errors
// in Rendered High Dynamic Range Images", Eurographics 2021 short papers), written from the
// papers (flip_colour.h, flip_filters.h name each equation's source).
//
// What it computes, per pixel, an error in [0, 1] for a viewer who flips between the two
// images on a display at `ppd` pixels per degree of visual angle (67: a 0.7 m wide 3840-pixel
// monitor seen from 0.7 m):
//  1. colour: both images to YCxCz, each channel convolved with its contrast sensitivity
//     filter (flip_filters.h), back to linear RGB clamped to [0, 1], to CIELAB with the Hunt
//     adjustment; the HyAB distance between the two, raised to q_c = 0.7 and mapped to
//     [0, 1] piecewise linearly: below p_c c_max with slope p_t / (p_c c_max), above it from
//     p_t to 1 (p_c = 0.4, p_t = 0.95, c_max = flip_colour.h's max_colour_distance()).
//  2. features: on each image's luminance Y / Yn (unfiltered), the edge and point detectors'
//     response magnitudes sqrt(rx^2 + ry^2); the feature error is
//     (max(|edge_ref - edge_test|, |point_ref - point_test|) / sqrt 2)^q_f, q_f = 0.5.
//  3. error = colour_error^(1 - feature_error): a feature difference raises a small colour
//     difference towards 1.
// Borders: every convolution repeats the edge pixels (clamp to edge).
//
// Inputs (Mode):
//  - kSrgb: LDR-FLIP on sRGB-encoded values in [0, 1] (an 8-bit PNG as read): decoded with
//    the sRGB curve first (values outside [0, 1] are clamped).
//  - kDisplayLinear: LDR-FLIP on display-linear values in [0, 1] (clamped): what a tone
//    mapper puts out; HDR-FLIP's per-exposure step.
//  - kHdr: HDR-FLIP on linear scene-referred values (an EXR): for each exposure c of the
//    schedule, both images are scaled by 2^c, tone mapped (flip_colour.h's ToneMapper,
//    ACES), clamped to [0, 1] and compared with LDR-FLIP as kDisplayLinear; the error is the
//    per-pixel maximum over the exposures, and exposure_index says which exposure gave it
//    (the lowest such index on ties). Negative values count as 0 (black).
// Only R, G, B are compared (found by name); alpha and other channels are not: a premultiplied
// render is compared as it shows over black.
//
// The exposure schedule (HDR-FLIP, "Computing Start and Stop Exposures"): from the reference's
// luminance Y = 0.2126 R + 0.7152 G + 0.0722 B (linear), c_start = log2(x_t / Y_max) and c_stop =
// log2(x_t / Y_median), x_t the tone mapper's input that maps to t = 0.85: the start exposure
// brings the brightest pixel just below white, the stop exposure the median one. count = max(2,
// ceil(c_stop - c_start)), the exposures evenly spaced from start to stop (count 1: start only).
// Y_median is the lower median (element floor((n - 1) / 2) of the sorted values). Where the paper's
// range does not exist, a stated fallback (ExposureSchedule::note says which; never a NaN, never a
// silent 0):
//  - the median luminance is 0 (more than half of the reference is black, as a render on a
//    black background often is): c_stop is computed from the median of the pixels whose
//    luminance is > 0;
//  - the reference has no pixel with luminance > 0: the range is computed from the test
//    image instead; when neither has one, a single exposure c = 0 (both images are black
//    at every exposure).
// An image with no value above 1 is not degenerate: its range simply starts above 0.
//
// Pooled figures over all pixels' errors (Figures): the mean; the weighted median (the
// reference implementation's weighted percentile: the smallest error e, in sorted order,
// at which the running sum of the sorted errors exceeds half of their total: half of the
// error mass lies in pixels with error <= e); the 95th and 99th percentiles (nearest rank,
// unweighted: the smallest e such that at least 95 % (99 %) of the pixels have error <= e);
// the maximum and its first pixel in row-major order. Sums in double in row-major order.
//
// Determinism and bounds: the image is processed in bands of rows, each band by one thread
// with its own halo of rows, each output pixel computed from its neighbourhood alone in a
// fixed order: the result is bit-identical for any thread count. Memory beyond the inputs:
// the error map (4 bytes a pixel), the exposure map (2 bytes a pixel, HDR), one sorted copy
// of the errors for the figures and per band O(width x (band + 2 radius)) doubles. Time is
// linear in pixels x exposures x kernel width.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "glint/core/parallel.h"
#include "glint/image/image.h"

namespace glint::diff::flip {

enum class Mode { kSrgb, kDisplayLinear, kHdr };

// "LDR-FLIP (sRGB input)", "LDR-FLIP (display-linear input)", "HDR-FLIP".
const char* mode_name(Mode mode);

struct ExposureRange {
  double start = 0, stop = 0;  // exposure compensations c (the images are scaled by 2^c)
  int count = 1;               // >= 1; count 1 uses start only
};

// Exposures must be finite, within +-kMaxExposure, start <= stop, 1 <= count <= kMaxCount,
// and count 1 only with start == stop.
constexpr double kMaxExposure = 200;
constexpr int kMaxCount = 1000;
// Throws std::invalid_argument with a one-line reason.
void validate(const ExposureRange& range);

struct ExposureSchedule {
  ExposureRange range;
  bool automatic = true;                  // false: given by the caller
  std::string note;                       // "" or the fallback taken, one line
  std::vector<double> exposures() const;  // range.count values, start .. stop
};

// HDR-FLIP's automatic schedule for `reference` (and `test`, used only by the fallback
// above). Both must hold R, G, B with finite values.
ExposureSchedule exposure_schedule(const image::Image& reference, const image::Image& test);

struct Options {
  double ppd = 67;  // pixels per degree, in [kMinPpd, kMaxPpd]
  Mode mode = Mode::kHdr;
  std::optional<ExposureRange> exposure;  // kHdr: none = automatic
  // Called after each exposure (HDR) or once (LDR) with (done, total); may print progress.
  std::function<void(int, int)> progress;
};
constexpr double kMinPpd = 1, kMaxPpd = 1000;

struct Figures {
  double mean = 0, weighted_median = 0, p95 = 0, p99 = 0, max = 0;
  int max_x = -1, max_y = -1;  // -1 when max is 0
};

// The pooled figures of an error map (height * width values in [0, 1], row 0 = top).
Figures pool(const std::vector<float>& error, int width);

struct Result {
  // False when FLIP could not be computed; `reason` says why (sizes differ, no R, G, B
  // channels, a NaN or an infinity at a named pixel); every figure is then 0.
  bool computed = false;
  bool comparable = true;  // false: sizes or channel sets differ (computed is false too)
  std::string reason;
  int width = 0, height = 0;
  Mode mode = Mode::kHdr;
  double ppd = 67;
  ExposureSchedule schedule;  // kHdr only
  Figures figures;
  std::vector<float> error;              // height * width, [0, 1], row 0 = top
  std::vector<uint16_t> exposure_index;  // kHdr: index into schedule.exposures()
};

// FLIP of `test` against `reference` under `options` (ppd and the exposure range are
// validated first: std::invalid_argument). Never throws for bad image content: a size or
// channel mismatch or a non-finite value gives computed = false with the reason.
Result compare(const image::Image& reference, const image::Image& test, const Options& options,
               ThreadPool& pool);

}  // namespace glint::diff::flip
