// A FLIP result judged, told and drawn (see flip_report.h).
#include "glint/diff/flip_report.h"

#include <sstream>

#include "glint/core/error.h"
#include "glint/core/format_number.h"
#include "glint/image/heat_map.h"

namespace glint::diff::flip {

namespace {

std::string num(double v) { return format_number(v, 6); }

}  // namespace

Judgement judge(const Result& r, const Thresholds& t) {
  using V = DiffResult::Verdict;
  if (!r.computed) {
    // A NaN or an infinity is a failed comparison, as in the per-pixel diff; sizes or
    // channels FLIP cannot compare are a mismatch.
    return {r.comparable ? V::kFail : V::kMismatch, r.reason};
  }
  std::string why;
  if (t.mean && r.figures.mean > *t.mean)
    why = "FLIP mean " + num(r.figures.mean) + " over " + num(*t.mean);
  if (t.p95 && r.figures.p95 > *t.p95)
    why += (why.empty() ? "" : "; ") + std::string("FLIP 95th percentile ") + num(r.figures.p95) +
           " over " + num(*t.p95);
  if (!why.empty()) return {V::kFail, why};
  return {V::kPass, ""};
}

std::string describe(const Result& r) {
  std::ostringstream s;
  s << mode_name(r.mode) << ", " << num(r.ppd) << " ppd";
  if (r.mode == Mode::kHdr && r.computed) {
    const ExposureRange& e = r.schedule.range;
    if (e.count == 1)
      s << ", one exposure " << num(e.start);
    else
      s << ", exposures " << num(e.start) << " to " << num(e.stop) << " in " << e.count << " steps";
    s << " (" << (r.schedule.automatic ? "automatic" : "given")
      << (r.schedule.note.empty() ? "" : "; " + r.schedule.note) << ")";
  }
  return s.str();
}

std::string figures_text(const Result& r, const Thresholds& t, const std::string& indent) {
  std::ostringstream s;
  s << indent << "FLIP:            " << describe(r) << "\n";
  if (!r.computed) return s.str();
  const Figures& f = r.figures;
  s << indent << "mean:            " << num(f.mean) << "\n";
  s << indent << "weighted median: " << num(f.weighted_median) << "\n";
  s << indent << "95th percentile: " << num(f.p95) << "\n";
  s << indent << "99th percentile: " << num(f.p99) << "\n";
  s << indent << "max:             " << num(f.max);
  if (f.max_x >= 0) s << " at (" << f.max_x << ", " << f.max_y << ")";
  s << "\n";
  if (t.mean) s << indent << "fail if mean >   " << num(*t.mean) << "\n";
  if (t.p95) s << indent << "fail if p95 >    " << num(*t.p95) << "\n";
  return s.str();
}

nlohmann::json to_json(const Result& r, const Thresholds& t) {
  auto optional = [](const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  };
  nlohmann::json j = {
      {"metric", "flip"},   {"mode", mode_name(r.mode)},
      {"ppd", r.ppd},       {"computed", r.computed},
      {"reason", r.reason}, {"thresholds", {{"mean", optional(t.mean)}, {"p95", optional(t.p95)}}}};
  if (r.mode == Mode::kHdr && r.computed) {
    const ExposureRange& e = r.schedule.range;
    j["exposures"] = {{"start", e.start},        {"stop", e.stop},
                      {"count", e.count},        {"automatic", r.schedule.automatic},
                      {"note", r.schedule.note}, {"values", r.schedule.exposures()}};
  }
  if (r.computed) {
    const Figures& f = r.figures;
    j["width"] = r.width;
    j["height"] = r.height;
    j["mean"] = f.mean;
    j["weighted_median"] = f.weighted_median;
    j["p95"] = f.p95;
    j["p99"] = f.p99;
    j["max"] = f.max;
    j["max_at"] = {{"x", f.max_x}, {"y", f.max_y}};
  }
  return j;
}

image::Image heat_map(const Result& r) {
  GLINT_CHECK(r.computed);
  return image::with_colour_bar(
      image::heat_map(r.error, r.width, r.height, 1.0, "magma"), "magma",
      {{0.0, "0"}, {0.25, "0.25"}, {0.5, "0.5"}, {0.75, "0.75"}, {1.0, "1"}});
}

}  // namespace glint::diff::flip
