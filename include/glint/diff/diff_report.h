// glint/diff/diff_report.h -- a DiffResult as text, as JSON, as an exit code, as a picture.
//
// Used by `glint diff` and by the golden checks so that both say the same thing the same
// way. Numbers are printed with 9 significant digits (round-trips a float, enough for a
// double's use here); JSON writes an infinite PSNR as null.
#pragma once

#include <filesystem>
#include <string>

#include "glint/diff/diff_images.h"
#include "glint/image/image.h"

namespace glint::diff {

// "PASS", "WARN", "FAIL", "MISMATCH", "FILE ERROR".
const char* verdict_name(DiffResult::Verdict verdict);

// The exit codes of `glint diff` (the README's table, shared by every command): 0 pass,
// 1 fail, 3 size or channel mismatch, 4 file error, 5 warn (2 is a usage error, never a
// verdict).
int exit_code(DiffResult::Verdict verdict);

// First line: "<VERDICT>" or "<VERDICT>: <reason>"; then one figure a line (mean, RMS,
// PSNR, max error with pixel, channel and values, counts over thresholds, non-finite
// counts). Ends with a newline.
std::string to_text(const DiffResult& result, const DiffThresholds& thresholds);

// One JSON object: {"verdict": "...", "exit_code": n, "reason": ..., "width", "height",
// "channels": [...], "mean_error", "rms_error", "psnr" (null if +inf), "max_error",
// "max": {"x", "y", "channel", "a", "b"}, "pixels", "pixels_over": {"fail", "hardfail",
// "warn", "hardwarn"}, "nonfinite": {"a", "b", "unmatched"}, "thresholds": {...}}.
std::string to_json(const DiffResult& result, const DiffThresholds& thresholds);

// The heat map of result.pixel_error: 0 at the colour map's bottom, `scale` (> 0) at its
// top (inferno, as OpenImageIO 2.4 draws it: heat_map.h). An R, G, B display-referred image;
// write it with write_png(path, image, PngEncoding::kDisplay). Requires a compared result.
image::Image diff_heat_map(const DiffResult& result, double scale);

// The heat-map scale to use when none is given: max_error when it is finite and > 0,
// else 1.
double default_heat_scale(const DiffResult& result);

}  // namespace glint::diff
