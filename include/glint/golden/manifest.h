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
// "image" holds DiffThresholds fields by name (fail, failrel, failpercent, hardfail, warn,
// warnrel, warnpercent, hardwarn: numbers >= 0 or the string "inf"; channels: [names];
// allow_nonfinite: bool). "json" holds {"abs": A, "rel": R, "fields": {"KEY": {"abs", "rel"}}}
// for the per-stage JSON documents (json_compare.h). A scene's entry overrides the default
// field by field; a field absent everywhere keeps the built-in default below. NAME is the
// scene file's stem (scenes/knot_gouraud.json -> "knot_gouraud"). Unknown keys are errors.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "glint/diff/diff_images.h"
#include "glint/golden/json_compare.h"

namespace glint {

struct GoldenTolerances {
  // Built-in default: same-binary output is bit-identical, so the image may differ by no
  // more than 1e-6 absolute anywhere (a few float ulps of libm at values <= 4; a one-pixel
  // coverage change or a 1/255 shade change is 1e3 times larger) with no pixel allowed
  // over; any difference at all warns (warn = 0).
  DiffThresholds image = [] {
    DiffThresholds t;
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

}  // namespace glint
