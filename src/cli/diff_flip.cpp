// glint diff --metric flip (see diff_flip.h).
#include "cli/diff_flip.h"

#include <charconv>
#include <iostream>

#include <nlohmann/json.hpp>

#include "glint/core/error.h"
#include "glint/core/format_number.h"
#include "glint/core/parallel.h"
#include "glint/diff/diff_report.h"
#include "glint/diff/flip.h"
#include "glint/diff/flip_report.h"
#include "glint/image/read_image.h"

namespace glint::cli {

namespace {

double parse_double(const std::string& option, const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || p != end || text.empty())
    throw UsageError("glint diff: " + option + ": '" + text + "' is not a number");
  return v;
}

// START,STOP,COUNT.
diff::flip::ExposureRange parse_exposure(const std::string& text) {
  const auto c1 = text.find(','), c2 = c1 == std::string::npos ? c1 : text.find(',', c1 + 1);
  if (c2 == std::string::npos || text.find(',', c2 + 1) != std::string::npos)
    throw UsageError("glint diff: --exposure takes START,STOP,COUNT (e.g. -2,6,9), got '" + text +
                     "'");
  diff::flip::ExposureRange r;
  r.start = parse_double("--exposure", text.substr(0, c1));
  r.stop = parse_double("--exposure", text.substr(c1 + 1, c2 - c1 - 1));
  const std::string count = text.substr(c2 + 1);
  long long n = 0;
  auto [p, ec] = std::from_chars(count.data(), count.data() + count.size(), n);
  if (ec != std::errc() || p != count.data() + count.size() || count.empty() || n < 1 ||
      n > diff::flip::kMaxCount)
    throw UsageError("glint diff: --exposure: COUNT must be an integer in [1, " +
                     std::to_string(diff::flip::kMaxCount) + "], got '" + count + "'");
  r.count = int(n);
  try {
    diff::flip::validate(r);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("glint diff: --exposure: ") + e.what());
  }
  return r;
}

std::optional<double> fraction_option(const Args& args, const std::string& name) {
  if (!args.has(name)) return std::nullopt;
  const double v = parse_number(args, name, 0);
  if (!(v <= 1))
    throw UsageError("glint diff: " + name + " is a FLIP error, in [0, 1]; got " + *args.get(name));
  return v;
}

}  // namespace

int run_flip_diff(const Args& args, bool decode, const std::optional<std::string>& heat_path) {
  for (const char* pixel_only :
       {"--fail", "--failrel", "--failpercent", "--hardfail", "--warn", "--warnrel",
        "--warnpercent", "--hardwarn", "--channels", "--allow-nonfinite", "--heat-scale"})
    if (args.has(pixel_only))
      throw UsageError(std::string("glint diff: ") + pixel_only +
                       " is for the per-pixel metric; with --metric flip the thresholds are "
                       "--fail-flip-mean and --fail-flip-p95 (FLIP's map is always 0 .. 1)");
  const auto& files = args.positional();
  const bool png_a = has_extension(files[0], ".png"), png_b = has_extension(files[1], ".png");
  diff::flip::Options options;
  options.mode = png_a && png_b
                     ? (decode ? diff::flip::Mode::kDisplayLinear : diff::flip::Mode::kSrgb)
                     : diff::flip::Mode::kHdr;
  if (auto ppd = args.get("--ppd")) {
    options.ppd = parse_double("--ppd", *ppd);
    if (!(options.ppd >= diff::flip::kMinPpd && options.ppd <= diff::flip::kMaxPpd))
      throw UsageError("glint diff: --ppd must be in [" + format_number(diff::flip::kMinPpd, 6) +
                       ", " + format_number(diff::flip::kMaxPpd, 6) + "], got '" + *ppd + "'");
  }
  if (auto e = args.get("--exposure")) {
    if (options.mode != diff::flip::Mode::kHdr)
      throw UsageError("glint diff: --exposure is for HDR-FLIP; " + files[0] + " and " + files[1] +
                       " are sRGB PNGs, compared with LDR-FLIP");
    options.exposure = parse_exposure(*e);
  }
  diff::flip::Thresholds thresholds;
  thresholds.mean = fraction_option(args, "--fail-flip-mean");
  thresholds.p95 = fraction_option(args, "--fail-flip-p95");
  const bool json = args.has("--json");
  ThreadPool pool(args.get_int("--threads", 0, 1, 256));

  try {
    diff::flip::Result r;
    diff::flip::Judgement verdict;
    try {
      image::ImagePair images = image::read_image_pair(files[0], files[1]);
      decode_for_diff(images.a, files[0], decode);
      decode_for_diff(images.b, files[1], decode);
      // Long comparisons say how far they are (a 4K HDR pair takes seconds an exposure).
      const int64_t pixels = int64_t(images.a.width) * images.a.height;
      if (pixels >= (int64_t(1) << 22))
        options.progress = [](int done, int total) {
          std::cerr << "glint diff: FLIP " << done << " of " << total << " exposure(s)\n";
        };
      r = diff::flip::compare(images.a, images.b, options, pool);
      verdict = diff::flip::judge(r, thresholds);
    } catch (const InputError& e) {
      verdict = {diff::DiffResult::Verdict::kFileError, e.what()};
    }
    int code = diff::exit_code(verdict.verdict);

    std::string heat_note;
    bool heat_written = false;
    if (heat_path) {
      if (!r.computed) {
        heat_note = "no heat map: FLIP was not computed";
      } else {
        heat_written = write_heat_map(
            *heat_path, diff::flip::heat_map(r),
            "FLIP error, magma: 0 at black .. 1 at the top; colour bar under it", &heat_note);
        if (!heat_written) code = diff::exit_code(diff::DiffResult::Verdict::kFileError);
      }
    }

    if (json) {
      nlohmann::json j = diff::flip::to_json(r, thresholds);
      j["verdict"] = diff::verdict_name(verdict.verdict);
      j["exit_code"] = code;
      j["reason"] = verdict.reason;
      if (heat_path)
        j["heat_map"] = {
            {"path", *heat_path}, {"written", heat_written}, {"map", "magma"}, {"scale", 1.0}};
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << diff::verdict_name(verdict.verdict)
                << (verdict.reason.empty() ? "" : ": " + verdict.reason) << "\n";
      if (r.computed)
        std::cout << "  compared:        " << r.width << "x" << r.height
                  << ", R, G, B (alpha and other channels are not FLIP's)\n";
      if (verdict.verdict != diff::DiffResult::Verdict::kFileError)
        std::cout << diff::flip::figures_text(r, thresholds);
      if (!heat_note.empty()) std::cout << "  " << heat_note << "\n";
    }
    return code;
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("glint diff: ") + e.what());
  } catch (const std::exception& e) {
    std::cerr << "glint diff: error: " << e.what() << "\n";
    return 1;  // never a pass
  }
}

}  // namespace glint::cli
