// glint/golden/manifest.h -- the tolerances each scene's goldens are checked with
// (golden/manifest.json; docs/porting.md says what the numbers mean and why they are what
// they are).
//
// Scene files stay strict (they describe a picture, not a test), so tolerances live beside
// the goldens:
//   {
//     "comment": "...",                                   (optional, ignored)
//     "default": {"image": {...}, "json": {...}},
//     "scenes": {"NAME": {"image": {...}, "json": {...}}, ...}
//   }
// "structure" holds the checks that a pixel count cannot make (StructureTolerances below:
// max_cluster, highlight_fail, highlight_failpercent, and their WARN levels warn_cluster and
// highlight_warnpercent; absent = off) and the sub-pixel position a port may be off by
// (position, in pixels; absent = 0: every figure of the image is of the raw difference).
// "flip" turns on FLIP (diff/flip.h) for every compared image: {"ppd": 67, "exposure":
// [START, STOP, COUNT] (absent: HDR-FLIP's automatic range), "fail_mean": X, "fail_p95": Y}
// (FlipTolerances below; without fail_* the figures are reported and gate nothing).
// "image" holds DiffThresholds fields by name (fail, failrel, failpercent, hardfail, warn,
// warnrel, warnpercent, hardwarn: numbers >= 0 or the string "inf"; channels: [names];
// allow_nonfinite: bool). "json" holds {"abs": A, "rel": R, "fields": {"KEY": {"abs", "rel"}},
// "ignore": ["KEY", ...]}
// for the per-stage JSON documents (json_compare.h), and "warn": F (0 < F <= 1) to WARN
// when a float uses more than F of its tolerance (JsonDiff::max_tolerance_used). A scene's entry
// overrides the default field by field; a field absent everywhere keeps the built-in default below.
// NAME is the scene file's stem (scenes/knot_gouraud.json -> "knot_gouraud"). Unknown keys are
// errors.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "glint/diff/diff_images.h"
#include "glint/diff/flip.h"
#include "glint/golden/json_compare.h"

namespace glint::golden {

// Structural checks of an image comparison (docs/porting.md, tier 3). Both are off by
// default: the same build is judged bit for bit anyway.
struct StructureTolerances {
  // The largest 8-connected component of pixels over image.fail (diff/clusters.h) may hold
  // at most this many pixels; more fails, whatever image.failpercent allows. 0 = off.
  int64_t max_cluster = 0;
  // Inside the golden's highlight coverage (GOLDEN/NAME/highlight.exr, coverage > 0), a
  // pixel is over when a value differs by more than highlight_fail; more than
  // highlight_failpercent % of the covered pixels over fails. highlight_fail < 0 = off.
  double highlight_fail = -1;
  double highlight_failpercent = 0;
  // WARN levels of the same two figures (docs/porting.md, "What WARN means"): a largest
  // cluster of more than warn_cluster pixels (0 = off), more than highlight_warnpercent % of
  // the covered pixels over highlight_fail (< 0 = off), each while within its fail threshold.
  int64_t warn_cluster = 0;
  double highlight_warnpercent = -1;
  // A position error of up to `position` pixels (in [0, 1]) that every figure of the image
  // forgives (golden_check.h, position_tolerated): a GPU's sampler and rasterizer place a
  // texture ramp or an edge a fraction of a pixel off (8-bit filter weights: 1/(512 m) px on
  // a texture magnified m times), which is not a fault. 0 = off: the raw difference.
  double position = 0;
  bool enabled() const { return max_cluster > 0 || highlight_fail >= 0; }
};

// FLIP of the golden against the candidate image (HDR-FLIP: the goldens are linear EXRs). Off
// by default; "flip": {...} in a manifest turns it on, and the gates only fail a scene when
// given (fail_mean: the mean error over it fails; fail_p95: the 95th percentile over it).
struct FlipTolerances {
  bool enabled = false;
  double ppd = 67;
  std::optional<diff::flip::ExposureRange> exposure;  // none: automatic
  std::optional<double> fail_mean, fail_p95;          // in [0, 1]
};

struct GoldenTolerances {
  // Built-in default: same-binary output is bit-identical, so the image may differ by no
  // more than 1e-6 absolute anywhere (a few float ulps of libm at values <= 4; a one-pixel
  // coverage change or a 1/255 shade change is 1e3 times larger) with no pixel allowed
  // over; any difference at all warns (warn = 0).
  diff::DiffThresholds image = [] {
    diff::DiffThresholds t;
    t.fail = 1e-6;
    t.warn = 0;
    return t;
  }();
  // Per-stage data in double precision: 1e-9 absolute or relative.
  JsonTolerance json = [] {
    JsonTolerance t;
    t.number = {1e-9, 1e-9};
    return t;
  }();
  StructureTolerances structure;
  FlipTolerances flip;
};

struct GoldenManifest {
  nlohmann::json document;  // as read (kept so that tolerances are reported as written)
  GoldenTolerances defaults;
  std::map<std::string, nlohmann::json> scenes;  // raw per-scene overrides

  // The tolerances of scene `name`: built-in default <- "default" <- "scenes"/name.
  GoldenTolerances for_scene(const std::string& name) const;
};

// Reads `path`; a missing file gives the built-in defaults (so a fresh golden/ works).
// Throws InputError(path, JSON pointer, message) on bad content.
GoldenManifest load_manifest(const std::filesystem::path& path);
// The same from a parsed document; `name` stands for the file in messages.
GoldenManifest parse_manifest(const nlohmann::json& document, const std::string& name);

// The tolerances as JSON in the manifest's own vocabulary (reports print these).
nlohmann::json to_json(const GoldenTolerances& tolerances);

}  // namespace glint::golden
