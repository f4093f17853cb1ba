// Tests for glint diff's library: every failure mode on small images made here.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include <nlohmann/json.hpp>

#include "glint/diff/diff_images.h"
#include "glint/diff/diff_report.h"
#include "glint/image/write_image.h"

using glint::diff::DiffResult;
using glint::diff::DiffThresholds;
using glint::image::Image;
using Verdict = DiffResult::Verdict;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// A 4x4 RGB gradient, values in (0, 1).
Image reference(std::vector<std::string> channels = {"R", "G", "B"}, int w = 4, int h = 4) {
  Image img(w, h, std::move(channels));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < img.channel_count(); ++c)
        img.at(x, y, c) = 0.1f + 0.05f * float(x) + 0.1f * float(y) + 0.02f * float(c);
  return img;
}

DiffResult diff(const Image& a, const Image& b, DiffThresholds t = {}) {
  return glint::diff::diff_images(a, b, t);
}

}  // namespace

TEST_CASE("identical images pass with zero error and infinite PSNR") {
  const Image a = reference();
  const DiffResult r = diff(a, a);
  CHECK(r.verdict == Verdict::kPass);
  CHECK(r.reason.empty());
  CHECK(r.max_error == 0);
  CHECK(r.mean_error == 0);
  CHECK(std::isinf(r.psnr));
  CHECK(r.max_x == -1);
  CHECK(r.pixels == 16);
  CHECK(r.pixels_over_fail == 0);
  CHECK(glint::diff::exit_code(r.verdict) == 0);
}

TEST_CASE("one pixel off: fails, located by pixel and channel name") {
  const Image a = reference();
  Image b = a;
  b.at(2, 3, 1) += 0.1f;  // G at (2, 3)
  const DiffResult r = diff(a, b);
  CHECK(r.verdict == Verdict::kFail);
  CHECK(r.pixels_over_fail == 1);
  CHECK(r.max_error == doctest::Approx(0.1).epsilon(1e-6));
  CHECK(r.max_x == 2);
  CHECK(r.max_y == 3);
  CHECK(r.max_channel == "G");
  CHECK(r.max_a == a.at(2, 3, 1));
  CHECK(r.max_b == b.at(2, 3, 1));
  // mean over all 16 * 3 values, RMS likewise, PSNR with peak 1
  CHECK(r.mean_error == doctest::Approx(0.1 / 48).epsilon(1e-5));
  CHECK(r.rms_error == doctest::Approx(std::sqrt(0.01 / 48)).epsilon(1e-5));
  CHECK(r.psnr == doctest::Approx(20 * std::log10(1 / std::sqrt(0.01 / 48))).epsilon(1e-5));
  CHECK(r.pixel_error[3 * 4 + 2] == doctest::Approx(0.1).epsilon(1e-6));
  CHECK(r.pixel_error[0] == 0.0f);

  SUBCASE("failpercent: 1 of 16 pixels is 6.25%: allowed by 10%, warn still runs") {
    DiffThresholds t;
    t.failpercent = 10;
    const DiffResult p = diff(a, b, t);
    CHECK(p.verdict == Verdict::kWarn);  // idiff would say PASS here: it skips warn checks
    CHECK(p.pixels_over_warn == 1);
    t.failpercent = 6.25;  // "more than P%": exactly 6.25% is allowed
    CHECK(diff(a, b, t).verdict == Verdict::kWarn);
    t.failpercent = 6.2;
    CHECK(diff(a, b, t).verdict == Verdict::kFail);
  }
  SUBCASE("hardfail overrides failpercent") {
    DiffThresholds t;
    t.failpercent = 50;
    t.hardfail = 0.05;
    const DiffResult h = diff(a, b, t);
    CHECK(h.verdict == Verdict::kFail);
    CHECK(h.pixels_over_hardfail == 1);
    CHECK(h.reason.find("hardfail") != std::string::npos);
    t.hardfail = 0.2;
    CHECK(diff(a, b, t).verdict == Verdict::kWarn);
  }
  SUBCASE("warn thresholds alone") {
    DiffThresholds t;
    t.fail = 0.5;
    t.warn = 0.2;
    CHECK(diff(a, b, t).verdict == Verdict::kPass);
    t.hardwarn = 0.05;
    CHECK(diff(a, b, t).verdict == Verdict::kWarn);
    t.hardwarn = DiffThresholds::kInf;
    t.warn = 0.05;
    t.warnpercent = 10;
    CHECK(diff(a, b, t).verdict == Verdict::kPass);
    t.warnpercent = 5;
    CHECK(diff(a, b, t).verdict == Verdict::kWarn);
  }
}

TEST_CASE("all pixels slightly off: under, at and over the threshold") {
  const Image a = reference();
  Image b = a;
  for (auto& v : b.pixels) v += 8e-7f;  // under 1e-6 even after rounding (ulp ~6e-8 here)
  CHECK(diff(a, b).verdict == Verdict::kPass);
  for (auto& v : b.pixels) v += 1e-5f;
  const DiffResult r = diff(a, b);
  CHECK(r.verdict == Verdict::kFail);
  CHECK(r.pixels_over_fail == 16);
  CHECK(r.mean_error == doctest::Approx(1.08e-5).epsilon(0.05));
  DiffThresholds loose;
  loose.fail = 1e-4;
  const DiffResult w = diff(a, b, loose);
  CHECK(w.verdict == Verdict::kWarn);
  CHECK(w.pixels_over_warn == 16);
  loose.warn = 1e-4;
  CHECK(diff(a, b, loose).verdict == Verdict::kPass);
}

TEST_CASE("relative threshold: an extra condition, relative to the mean magnitude") {
  Image a(2, 1, {"Y"}), b(2, 1, {"Y"});
  a.at(0, 0, 0) = 100.0f, b.at(0, 0, 0) = 100.01f;  // d ~ 0.01, relative 1e-4
  a.at(1, 0, 0) = 0.0f, b.at(1, 0, 0) = 0.0f;
  DiffThresholds t;
  t.fail = 1e-3;
  t.warn = 1e-3;
  CHECK(diff(a, b, t).verdict == Verdict::kFail);
  t.failrel = 1e-3;
  t.warnrel = 1e-3;
  CHECK(diff(a, b, t).verdict == Verdict::kPass);
  t.failrel = 5e-5;  // relative 1e-4 > 5e-5 and absolute 0.01 > 1e-3: over
  CHECK(diff(a, b, t).verdict == Verdict::kFail);
  // Near zero: 0 vs 0.01 is relative 2 (d / mean(|a|,|b|)).
  b.at(0, 0, 0) = 100.0f;
  b.at(1, 0, 0) = 0.01f;
  t.failrel = 1.9;
  CHECK(diff(a, b, t).verdict == Verdict::kFail);
  t.failrel = 2.1;
  t.warnrel = 2.1;
  CHECK(diff(a, b, t).verdict == Verdict::kPass);
}

TEST_CASE("NaN in one image fails (idiff passes it)") {
  const Image a = reference();
  Image b = a;
  b.at(1, 2, 2) = kNaN;
  const DiffResult r = diff(a, b);
  CHECK(r.verdict == Verdict::kFail);
  CHECK(r.nonfinite_a == 0);
  CHECK(r.nonfinite_b == 1);
  CHECK(r.nonfinite_unmatched == 1);
  CHECK(r.first_nonfinite_x == 1);
  CHECK(r.first_nonfinite_y == 2);
  CHECK(r.first_nonfinite_channel == "B");
  CHECK(std::isinf(r.pixel_error[2 * 4 + 1]));
  CHECK(std::isfinite(r.mean_error));  // the figures stay finite
  // Even with the loosest thresholds and allow_nonfinite (it is unmatched).
  DiffThresholds t;
  t.fail = t.warn = t.hardfail = 1e30;
  t.failpercent = 100;
  t.allow_nonfinite = true;
  CHECK(diff(a, b, t).verdict == Verdict::kFail);
  CHECK(diff(b, a, t).verdict == Verdict::kFail);
}

TEST_CASE("Inf fails, matched NaN/Inf pass only with allow_nonfinite") {
  const Image a0 = reference();
  Image a = a0, b = a0;
  a.at(0, 0, 0) = kInf, b.at(0, 0, 0) = kInf;
  a.at(3, 3, 1) = kNaN, b.at(3, 3, 1) = kNaN;
  const DiffResult strict = diff(a, b);
  CHECK(strict.verdict == Verdict::kFail);
  CHECK(strict.nonfinite_a == 2);
  CHECK(strict.nonfinite_unmatched == 0);
  DiffThresholds t;
  t.allow_nonfinite = true;
  const DiffResult allowed = diff(a, b, t);
  CHECK(allowed.verdict == Verdict::kPass);
  CHECK(allowed.max_error == 0);
  // NaN against Inf at the same place is not "the same".
  b.at(3, 3, 1) = kInf;
  CHECK(diff(a, b, t).verdict == Verdict::kFail);
  // +Inf against -Inf neither.
  b.at(3, 3, 1) = kNaN;
  b.at(0, 0, 0) = -kInf;
  CHECK(diff(a, b, t).verdict == Verdict::kFail);
  // Inf in A only, against a finite B.
  Image c = a0;
  c.at(2, 0, 0) = kInf;
  CHECK(diff(c, a0).verdict == Verdict::kFail);
}

TEST_CASE("different size is a mismatch, whatever the thresholds") {
  const Image a = reference({"R", "G", "B"}, 4, 4), b = reference({"R", "G", "B"}, 4, 5);
  DiffThresholds t;
  t.fail = t.warn = 1e30;
  t.failpercent = t.warnpercent = 100;
  const DiffResult r = diff(a, b, t);
  CHECK(r.verdict == Verdict::kMismatch);
  CHECK(r.reason.find("4x4") != std::string::npos);
  CHECK(r.reason.find("4x5") != std::string::npos);
  CHECK(glint::diff::exit_code(r.verdict) == 3);
  CHECK(r.pixel_error.empty());
}

TEST_CASE("channels are matched by name, never by index") {
  const Image rgb = reference({"R", "G", "B"});
  SUBCASE("other names, same values: mismatch (idiff passes it)") {
    Image xyz = rgb;
    xyz.channels = {"X", "Y", "Z"};
    const DiffResult r = diff(rgb, xyz);
    CHECK(r.verdict == Verdict::kMismatch);
    CHECK(r.reason.find("only in A: R,G,B") != std::string::npos);
  }
  SUBCASE("same channels in another order: compared by name, pass") {
    Image bgr(4, 4, {"B", "G", "R"});
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x)
        for (int c = 0; c < 3; ++c) bgr.at(x, y, 2 - c) = rgb.at(x, y, c);
    CHECK(diff(rgb, bgr).verdict == Verdict::kPass);
    Image swapped = bgr;  // same order of names as rgb would be if compared by index
    swapped.channels = {"R", "G", "B"};
    CHECK(diff(rgb, swapped).verdict == Verdict::kFail);
  }
  SUBCASE("an extra channel in B: mismatch; --channels selects") {
    Image rgba = reference({"R", "G", "B", "A"});
    CHECK(diff(rgb, rgba).verdict == Verdict::kMismatch);
    DiffThresholds t;
    t.channels = {"R", "G", "B"};
    const DiffResult r = diff(rgb, rgba, t);
    CHECK(r.verdict == Verdict::kPass);
    CHECK(r.channels == t.channels);
    t.channels = {"A"};
    CHECK(diff(rgb, rgba, t).verdict == Verdict::kMismatch);
    // A NaN outside the compared channels does not count.
    rgba.at(0, 0, 3) = kNaN;
    t.channels = {"G"};
    CHECK(diff(rgb, rgba, t).verdict == Verdict::kPass);
  }
}

TEST_CASE("thresholds are validated") {
  const Image a = reference();
  DiffThresholds t;
  t.fail = -1;
  CHECK_THROWS_AS(diff(a, a, t), std::invalid_argument);
  t = {};
  t.failpercent = 101;
  CHECK_THROWS_AS(diff(a, a, t), std::invalid_argument);
  t = {};
  t.warn = std::nan("");
  CHECK_THROWS_AS(diff(a, a, t), std::invalid_argument);
  t = {};
  t.channels = {"R", "R"};
  CHECK_THROWS_AS(diff(a, a, t), std::invalid_argument);
}

TEST_CASE("diff_files: a missing or unreadable file is a file error") {
  const auto dir = std::filesystem::path(GLINT_BINARY_DIR) / "test-scratch" / "diff";
  std::filesystem::create_directories(dir);
  const auto good = dir / "good.exr";
  glint::image::write_exr(good, reference());
  CHECK(glint::diff::diff_files(good, good, {}).verdict == Verdict::kPass);
  const DiffResult r = glint::diff::diff_files(good, dir / "missing.exr", {});
  CHECK(r.verdict == Verdict::kFileError);
  CHECK(r.reason.find("missing.exr") != std::string::npos);
  CHECK(glint::diff::exit_code(r.verdict) == 4);
}

TEST_CASE("report: text starts with the verdict, JSON parses and has the figures") {
  const Image a = reference();
  Image b = a;
  b.at(1, 1, 0) += 0.25f;
  DiffThresholds t;
  const DiffResult r = diff(a, b, t);
  const std::string text = glint::diff::to_text(r, t);
  CHECK(text.rfind("FAIL: 1 pixel (6.25%) over fail 1e-06\n", 0) == 0);
  CHECK(text.find("at (1, 1) channel R") != std::string::npos);
  const auto j = nlohmann::json::parse(glint::diff::to_json(r, t));
  CHECK(j["verdict"] == "FAIL");
  CHECK(j["exit_code"] == 1);
  CHECK(j["max"]["x"] == 1);
  CHECK(j["max"]["channel"] == "R");
  CHECK(j["pixels_over"]["fail"] == 1);
  CHECK(j["max_error"].get<double>() == doctest::Approx(0.25).epsilon(1e-6));
  CHECK(j["thresholds"]["hardfail"].is_null());  // inf is not JSON
  const auto same = nlohmann::json::parse(glint::diff::to_json(diff(a, a, t), t));
  CHECK(same["psnr"].is_null());
  CHECK(same["verdict"] == "PASS");

  const Image heat = glint::diff::diff_heat_map(r, glint::diff::default_heat_scale(r));
  CHECK(heat.width == 4);
  const auto lum = [&](int x, int y) {
    return heat.at(x, y, 0) + heat.at(x, y, 1) + heat.at(x, y, 2);
  };
  CHECK(lum(1, 1) > 2.0f);   // the worst pixel at the top of inferno (pale yellow)
  CHECK(lum(0, 0) < 0.05f);  // no error: black
}

// glint diff leaves the per-pixel errors out when no heat map is asked for; nothing else may
// change. Over one batch of the figures' sums (4096 pixels), with a matched NaN, channels in
// another order in B, and errors of every size.
TEST_CASE("PixelErrors::kSkip: the same verdict and figures, no per-pixel errors") {
  Image a = reference({"R", "G", "B", "A"}, 90, 50);
  Image b(90, 50, {"A", "B", "G", "R"});
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < 90; ++x)
      for (int c = 0; c < 4; ++c) {
        const float v = a.at(x, y, c);
        b.at(x, y, 3 - c) = (x * 7 + y * 3 + c) % 5 == 0 ? v + 1e-3f * float((x + y) % 9) : v;
      }
  a.at(17, 44, 2) = kNaN;
  b.at(17, 44, 1) = kNaN;  // B of B, matched
  DiffThresholds t;
  t.allow_nonfinite = true;
  t.failpercent = 30;
  t.warn = 1e-4;
  const DiffResult keep = glint::diff::diff_images(a, b, t, glint::diff::PixelErrors::kKeep);
  const DiffResult skip = glint::diff::diff_images(a, b, t, glint::diff::PixelErrors::kSkip);
  CHECK(keep.pixel_error.size() == 90 * 50);
  CHECK(skip.pixel_error.empty());
  CHECK(keep.pixels_over_fail > 0);
  CHECK(keep.nonfinite_a == 1);
  CHECK(glint::diff::to_json(keep, t) == glint::diff::to_json(skip, t));
  CHECK(glint::diff::to_text(keep, t) == glint::diff::to_text(skip, t));
}
