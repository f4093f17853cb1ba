#include "glint/diff/diff_report.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "glint/core/error.h"
#include "glint/core/format_number.h"
#include "glint/image/heat_map.h"

namespace glint::diff {

namespace {

using Verdict = DiffResult::Verdict;

std::string count_line(const char* what, double threshold, int64_t n, int64_t total) {
  std::ostringstream s;
  s.precision(4);
  s << "  over " << what << " " << format_number(threshold, 9) << ": " << n
    << (n == 1 ? " pixel" : " pixels") << " (" << (total > 0 ? 100.0 * n / total : 0.0) << "%)\n";
  return s.str();
}

// JSON has no infinity: +-inf and NaN become null.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

bool compared(const DiffResult& r) {
  return r.verdict != Verdict::kMismatch && r.verdict != Verdict::kFileError;
}

}  // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::kPass:
      return "PASS";
    case Verdict::kWarn:
      return "WARN";
    case Verdict::kFail:
      return "FAIL";
    case Verdict::kMismatch:
      return "MISMATCH";
    case Verdict::kFileError:
      return "FILE ERROR";
  }
  return "?";
}

int exit_code(Verdict v) {
  switch (v) {
    case Verdict::kPass:
      return 0;
    case Verdict::kWarn:
      return 5;
    case Verdict::kFail:
      return 1;
    case Verdict::kMismatch:
      return 3;
    case Verdict::kFileError:
      return 4;
  }
  return 1;
}

std::string to_text(const DiffResult& r, const DiffThresholds& t) {
  std::ostringstream s;
  s << verdict_name(r.verdict) << (r.reason.empty() ? "" : ": " + r.reason) << "\n";
  if (!compared(r)) return s.str();
  std::string names;
  for (const auto& c : r.channels) names += (names.empty() ? "" : ",") + c;
  s << "  compared:   " << r.width << "x" << r.height << ", channels " << names << "\n";
  s << "  mean error: " << format_number(r.mean_error, 9) << "\n";
  s << "  RMS error:  " << format_number(r.rms_error, 9) << "\n";
  s << "  PSNR:       "
    << (std::isinf(r.psnr) ? "inf (identical)" : format_number(r.psnr, 9) + " dB") << "\n";
  s << "  max error:  " << format_number(r.max_error, 9);
  if (r.max_x >= 0)
    s << " at (" << r.max_x << ", " << r.max_y << ") channel " << r.max_channel
      << ": A = " << format_number(r.max_a, 9) << ", B = " << format_number(r.max_b, 9);
  s << "\n";
  s << count_line("fail", t.fail, r.pixels_over_fail, r.pixels);
  if (std::isfinite(t.hardfail))
    s << count_line("hardfail", t.hardfail, r.pixels_over_hardfail, r.pixels);
  s << count_line("warn", t.warn, r.pixels_over_warn, r.pixels);
  if (std::isfinite(t.hardwarn))
    s << count_line("hardwarn", t.hardwarn, r.pixels_over_hardwarn, r.pixels);
  s << "  non-finite: A " << r.nonfinite_a << ", B " << r.nonfinite_b << ", unmatched "
    << r.nonfinite_unmatched << "\n";
  return s.str();
}

std::string to_json(const DiffResult& r, const DiffThresholds& t) {
  nlohmann::json j;
  j["verdict"] = verdict_name(r.verdict);
  j["exit_code"] = exit_code(r.verdict);
  j["reason"] = r.reason;
  j["thresholds"] = {{"fail", number(t.fail)},       {"failrel", t.failrel},
                     {"failpercent", t.failpercent}, {"hardfail", number(t.hardfail)},
                     {"warn", number(t.warn)},       {"warnrel", t.warnrel},
                     {"warnpercent", t.warnpercent}, {"hardwarn", number(t.hardwarn)},
                     {"channels", t.channels},       {"allow_nonfinite", t.allow_nonfinite}};
  if (compared(r)) {
    j["width"] = r.width;
    j["height"] = r.height;
    j["channels"] = r.channels;
    j["mean_error"] = r.mean_error;
    j["rms_error"] = r.rms_error;
    j["psnr"] = number(r.psnr);
    j["max_error"] = r.max_error;
    j["max"] = {{"x", r.max_x},
                {"y", r.max_y},
                {"channel", r.max_channel},
                {"a", number(r.max_a)},
                {"b", number(r.max_b)}};
    j["pixels"] = r.pixels;
    j["pixels_over"] = {{"fail", r.pixels_over_fail},
                        {"hardfail", r.pixels_over_hardfail},
                        {"warn", r.pixels_over_warn},
                        {"hardwarn", r.pixels_over_hardwarn}};
    j["nonfinite"] = {{"a", r.nonfinite_a},
                      {"b", r.nonfinite_b},
                      {"unmatched", r.nonfinite_unmatched},
                      {"first",
                       {{"x", r.first_nonfinite_x},
                        {"y", r.first_nonfinite_y},
                        {"channel", r.first_nonfinite_channel}}}};
  }
  // A channel name comes from the file and need not be UTF-8: such bytes become U+FFFD rather
  // than a type_error that ends the run.
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

image::Image diff_heat_map(const DiffResult& r, double scale) {
  GLINT_CHECK(compared(r));
  GLINT_CHECK(r.pixel_error.size() == static_cast<std::size_t>(r.width) * r.height);
  return image::heat_map(r.pixel_error, r.width, r.height, scale);
}

double default_heat_scale(const DiffResult& r) {
  return std::isfinite(r.max_error) && r.max_error > 0 ? r.max_error : 1.0;
}

}  // namespace glint::diff
