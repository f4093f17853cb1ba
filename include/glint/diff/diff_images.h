// glint/diff/diff_images.h -- comparing two images with pass/fail logic that a bad image
// cannot slip through. glint's EXRs are ground truth for golden-image CI and GPU ports; this
// is the comparison they are judged by (`glint diff`, and the golden checks).
//
// The figures (mean, RMS, PSNR, maximum error and where) are glint's, summed in the order
// OpenImageIO 2.4's ImageBufAlgo::compare sums them (which computed them before glint stopped
// linking OpenImageIO), so they are the same to the bit; where two finite values are so far
// apart that their float difference overflows (+-3.4e38), that difference is taken in double,
// so the figures stay finite for any two float images. The verdict is glint's own, decided
// in this order (the first that applies wins):
//
//  1. kFileError  (diff_files only) a file is missing or unreadable.
//  2. kMismatch   different width or height; or different channel NAME SETS (channels are
//                 matched by name, never by index: EXR stores them sorted, so "R,G,B" in one
//                 file and "B,G,R" in another are the same channels). With `channels` set,
//                 only those are compared and each must exist in both images (the rest may
//                 differ). An image with no pixels or no compared channel is a mismatch too.
//  3. kFail       a NaN or an infinity in a compared channel of either image -- unless
//                 allow_nonfinite is set AND every one is matched by the same class (NaN,
//                 +Inf, -Inf) at the same pixel and channel of the other image; matched
//                 pairs then count as equal (difference 0).
//                 Or: any pixel over `hardfail`; or more than `failpercent` % of all pixels
//                 over `fail` (with failpercent = 0: any pixel over `fail`).
//  4. kWarn       the same tests with hardwarn, warnpercent, warn and warnrel -- ALWAYS run,
//                 also when no pixel is over the failure threshold.
//  5. kPass.
//
// Exact meaning of "over", for one value pair a (image A), b (image B) of a compared
// channel, d = |a - b| computed in double:
//   over fail      iff  d > fail  and  (failrel == 0  or  d / ((|a| + |b|) / 2) > failrel)
//   over hardfail  iff  d > hardfail
// (the warn analogues likewise). This is OpenImageIO's own definition: the relative error
// is relative to the mean magnitude of the two values, and a relative threshold is an extra
// condition, not an alternative -- so `fail 1e-4, failrel 1e-3` tolerates 1e-3 relative
// error on bright HDR values while still failing a 1e-4 error near zero only when it is also
// 1e-3 relative. To judge by relative error alone, set fail = 0. Counting is PER PIXEL: a
// pixel is over when any of its compared channels is over. Percentages are of all pixels
// (width * height); "more than P %" means 100 * over > P * width * height.
//
// Figures, over all compared values (width * height * #compared channels; value pairs
// holding a NaN or an infinity enter as difference 0, they are counted separately):
//   mean_error = sum d / n,  rms_error = sqrt(sum d^2 / n),
//   psnr = 20 log10(1 / rms_error) dB (peak value 1.0; +inf for identical images),
//   max_error = max d at (max_x, max_y) in channel max_channel (row 0 = top; -1, -1, ""
//   when max_error = 0), with the two values max_a, max_b there.
//
// Compared with OpenImageIO 2.4.7's idiff (Debian 12), run on the same files:
//   kept:   the threshold vocabulary and defaults (fail = warn = 1e-6, failrel = warnrel =
//           0, percent 0, hard = inf), compare's relative-error definition, per-pixel
//           counting, idiff's exit codes 0 pass / 1 warn / 2 fail.
//   fixed:  - NaN or +Inf against a finite image (one value in a 4x4 RGB EXR, either
//             order): idiff exits 0 (PASS). Here it fails.
//           - images of different size: idiff compares the union of the windows, padding
//             with black, so it reports FAILURE (2) and, with -failpercent 30 on a 4x4 vs
//             4x5 image, only WARNING (1). Here: kMismatch (3) whatever the thresholds.
//           - different channel names (R,G,B vs X,Y,Z, same values): idiff exits 0 (PASS),
//             it compares by index. Here: kMismatch; channels are matched by name.
//           - warnings: idiff checks the warn thresholds only when something is over the
//             fail threshold, so -fail 0.01 -warn 0.001 on images 0.005 apart exits 0 (PASS)
//             (and -fail 1e-3 -warn 1e-5 on images 1e-4 apart). Here: kWarn.
//           - an extra channel (RGB vs RGBA): idiff compares the missing one as black and
//             reports FAILURE (2); here kMismatch (3), or compare the common ones with
//             `channels`.
//           - PSNR: OpenImageIO's compare uses the peak max(1, largest value); here the peak
//             is always 1.0, so PSNR depends on the error only.
//   not taken: idiff's -allowfailures, -p (perceptual), subimage/mip comparison.
//
// Deterministic: one thread, fixed order; the same inputs give the same figures bit for bit.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "glint/image/image.h"

namespace glint::diff {

struct DiffThresholds {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double fail = 1e-6;      // absolute error a value may have before its pixel is "over fail"
  double failrel = 0;      // extra relative condition (see above); 0 = off
  double failpercent = 0;  // % of pixels that may be over `fail` without failing
  double hardfail = kInf;  // any pixel over this fails, whatever failpercent says
  double warn = 1e-6, warnrel = 0, warnpercent = 0, hardwarn = kInf;  // the same, for kWarn
  std::vector<std::string> channels;  // names to compare; empty = all (the sets must match)
  bool allow_nonfinite = false;       // matched NaN/Inf pairs are equal instead of failing
};

// Throws std::invalid_argument naming the field when a threshold is NaN or negative, a
// percentage is over 100, or `channels` holds an empty or repeated name.
void validate(const DiffThresholds& thresholds);

struct DiffResult {
  enum class Verdict { kPass, kWarn, kFail, kMismatch, kFileError };
  Verdict verdict = Verdict::kPass;
  std::string reason;  // one line: why this verdict ("" for kPass)

  int width = 0, height = 0;          // of the compared images (0 on mismatch/file error)
  std::vector<std::string> channels;  // compared channel names, in image A's order

  // Figures (see above); all 0 and max_* = -1 / "" when the images were not compared.
  double mean_error = 0, rms_error = 0, max_error = 0;
  double psnr = 0;
  int max_x = -1, max_y = -1;
  std::string max_channel;
  double max_a = 0, max_b = 0;

  // Counts of pixels (not values) over each threshold.
  int64_t pixels = 0;  // width * height
  int64_t pixels_over_fail = 0, pixels_over_hardfail = 0;
  int64_t pixels_over_warn = 0, pixels_over_hardwarn = 0;
  // Counts of non-finite VALUES in the compared channels, and of those not matched by the
  // same class at the same place in the other image. first_nonfinite_* locates the first
  // unmatched one in row-major order (-1, -1, "" when none).
  int64_t nonfinite_a = 0, nonfinite_b = 0, nonfinite_unmatched = 0;
  int first_nonfinite_x = -1, first_nonfinite_y = -1;
  std::string first_nonfinite_channel;

  // height * width, row 0 = top: per pixel, the largest d over its compared channels
  // (+inf for an unmatched NaN/Inf). Empty when the images were not compared.
  std::vector<float> pixel_error;
};

// Compares `a` (the reference, by convention) with `b` under `thresholds` (validated
// first). Never returns kFileError.
DiffResult diff_images(const image::Image& a, const image::Image& b,
                       const DiffThresholds& thresholds);

// Reads both files (image::read_image: the stored values, no colour conversion) and
// compares them; a missing or unreadable file gives kFileError with the reader's message.
DiffResult diff_files(const std::filesystem::path& a, const std::filesystem::path& b,
                      const DiffThresholds& thresholds);

}  // namespace glint::diff
