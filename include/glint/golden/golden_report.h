// glint/golden/golden_report.h -- the `--report DIR` of `glint golden check`: an HTML page
// for people and the same figures as JSON for CI.
//
// DIR/index.html   plain HTML and CSS, no script: a summary line at the top (counts per
//                  status, total render time), a table of every scene's status, render
//                  time and errors, then one section per scene, failures first
//                  (ERROR, MISSING, FAIL, WARN, PASS; by name within a status): the new
//                  image, the golden, the heat map of the per-pixel error, and the error
//                  figures beside the render time (prepare and frame, milliseconds).
// DIR/report.json  {"summary": {...}, "scenes": [...]} in the same order, each scene with
//                  "status", "message", "prepare_ms", "frame_ms", "image" (diff_report's
//                  to_json), "documents" and "tolerances".
// DIR/NAME/new.png, golden.png, heat.png   the pictures (sRGB PNG of the linear EXRs; the
//                  heat map is inferno from 0 to the scene's max error, see diff_report.h).
// Every file is written atomically; DIR is created when missing.
#pragma once

#include <filesystem>
#include <vector>

#include "glint/golden/golden_check.h"

namespace glint {

// Orders `checks` failures first (see above) and writes the report. Throws
// std::runtime_error when a file cannot be written.
void write_golden_report(const std::filesystem::path& dir, std::vector<SceneCheck> checks);

}  // namespace glint
