// glint/diff/flip_report.h -- a FLIP result (flip.h) judged by thresholds, and told as text,
// as JSON and as a picture: what `glint diff --metric flip` prints and the golden reports
// carry.
//
// Verdict (DiffResult::Verdict, so that the exit codes are glint diff's):
//   kMismatch  FLIP could not compare the images: sizes or channel sets differ (exit 3);
//   kFail      a NaN or an infinity in R, G, B (FLIP is not defined for it), or the mean error
//              over `mean`, or the 95th percentile over `p95` (exit 1);
//   kPass      otherwise (no threshold set: FLIP only reports).
// Figures are printed with 6 significant digits; JSON carries them as doubles.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "glint/diff/diff_images.h"
#include "glint/diff/flip.h"
#include "glint/image/image.h"

namespace glint::diff::flip {

struct Thresholds {
  std::optional<double> mean;  // fail when figures.mean > mean
  std::optional<double> p95;   // fail when figures.p95 > p95
};

struct Judgement {
  DiffResult::Verdict verdict = DiffResult::Verdict::kPass;
  std::string reason;  // one line ("" for kPass)
};

Judgement judge(const Result& result, const Thresholds& thresholds);

// The mode, ppd and exposures as one phrase: "HDR-FLIP, 67 ppd, exposures -0.123 to 4.56 in 6
// steps (automatic; <note>)".
std::string describe(const Result& result);

// The figures, one per line, each indented by `indent`: mean, weighted median, 95th and 99th
// percentiles, max (with its pixel), then the thresholds that were set.
std::string figures_text(const Result& result, const Thresholds& thresholds,
                         const std::string& indent = "  ");

// {"metric": "flip", "mode", "ppd", "computed", "reason", "exposures": {"start", "stop",
//  "count", "automatic", "note", "values": [...]} (HDR only), "mean", "weighted_median",
//  "p95", "p99", "max", "max_at": {"x", "y"}, "thresholds": {"mean", "p95"} (null when not
//  set)}.
nlohmann::json to_json(const Result& result, const Thresholds& thresholds);

// The error map in magma (0 black .. 1 at the top) with a colour bar labelled 0, 0.25, 0.5,
// 0.75 and 1 under it (image/heat_map.h). Requires result.computed.
image::Image heat_map(const Result& result);

}  // namespace glint::diff::flip
