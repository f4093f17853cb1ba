// tests/fuzz/fuzz_targets.h -- the fuzzed entry points, shared by the libFuzzer programs
// (tools/fuzz.sh, clang) and the replay program ctest runs (tests/fuzz/replay.cpp, the
// normal compiler).
//
// Each takes one input's bytes. A well-formed or a refused input (InputError) returns 0;
// anything else -- another exception, a crash, a sanitizer report, a hang, memory past
// libFuzzer's -rss_limit_mb -- is a finding. Mesh and image inputs go through a temporary
// file, as the readers take paths (one per process, rewritten per input).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace glint::fuzz {

int off(const uint8_t* data, size_t size);    // load_mesh on a .off file
int obj(const uint8_t* data, size_t size);    // load_mesh on a .obj file
int ply(const uint8_t* data, size_t size);    // load_mesh on a .ply file
int scene(const uint8_t* data, size_t size);  // parse_scene
int image(const uint8_t* data, size_t size);  // read_image: first byte even .exr, odd .png
// The JSON readers (core/json_file.h) and what reads their documents (issue 26):
// compare_json: the bytes split at the first NUL (none: at the middle) into two documents,
//   each read as `glint diff A.json B.json` reads it, then compared, at abs and rel 1e-6;
// report_part: read_report_part on a part.json, as `glint report merge` loads each part;
// manifest: load_manifest on a manifest.json, then every scene's tolerances and to_json;
// projectors, curvature: a candidate's projectors.json or curvature.json, read under
//   candidate_json_limits (1 GiB of memory) and judged against golden/fig7_knot_cartoon as
//   `glint port check` judges it (judge_outputs, no image); GLINT_FUZZ_GOLDEN names another
//   golden folder holding port-manifest.json and fig7_knot_cartoon/.
int compare_json(const uint8_t* data, size_t size);
int report_part(const uint8_t* data, size_t size);
int manifest(const uint8_t* data, size_t size);
int projectors(const uint8_t* data, size_t size);
int curvature(const uint8_t* data, size_t size);

// Removes this process's temporary folder, which the mesh and image targets write their
// input into (the replay calls it before it exits).
void remove_scratch();

// The target called `name` ("off", ..., "curvature"), or nullptr.
using Target = int (*)(const uint8_t*, size_t);
Target find_target(const std::string& name);

}  // namespace glint::fuzz
