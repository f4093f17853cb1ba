// src/cli/diff_flip.h -- `glint diff A B --metric flip`: FLIP (glint/diff/flip.h) in place of
// the per-value thresholds, and what the two metrics of cmd_diff.cpp share.
//
// LDR-FLIP when both inputs are 8-bit sRGB PNGs, HDR-FLIP otherwise (linear EXRs; a PNG
// against an EXR only with --decode srgb, which makes the PNG linear first, as for the
// per-pixel metric). Options: --ppd N (default 67), --exposure START,STOP,COUNT (HDR only),
// --fail-flip-mean X, --fail-flip-p95 Y (fail when over; none: FLIP reports and passes),
// -o heat.png (the error map in magma with a labelled colour bar), --json, --threads N.
// The per-value options (--fail, --warn, --channels, ...) and --heat-scale are refused with
// it. Exit codes are glint diff's: 0 pass, 1 fail (over a threshold, or a NaN or an
// infinity), 2 usage, 3 not comparable (sizes, no R, G, B), 4 file error.
#pragma once

#include <optional>
#include <string>

#include "glint/core/args.h"
#include "glint/image/image.h"

namespace glint::cli {

// Whether `path` ends in `ext` (".png"), in any case.
bool has_extension(const std::string& path, const std::string& ext);

// glint diff's number options: >= 0, "inf" allowed; a usage error names the option.
double parse_number(const Args& args, const std::string& name, double fallback);

// Writes the heat map `heat` (display-referred) as the PNG `path`; *note is the line the
// command prints ("heat map: PATH (WHAT)", or "heat map not written" after the error on
// stderr). False when it could not be written (exit 4).
bool write_heat_map(const std::string& path, const image::Image& heat, const std::string& what,
                    std::string* note);

// With `decode`, a PNG's R, G, B codes become linear values (image/srgb.h); alpha stays.
void decode_for_diff(image::Image& im, const std::string& path, bool decode);

// The flip path of `glint diff` (after cmd_diff.cpp has refused a PNG against a non-PNG
// without --decode and a heat map that would overwrite an input). Returns the exit code.
int run_flip_diff(const Args& args, bool decode, const std::optional<std::string>& heat_path);

}  // namespace glint::cli
