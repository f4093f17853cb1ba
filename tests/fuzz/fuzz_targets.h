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

// The target called `name` ("off", ...), or nullptr.
using Target = int (*)(const uint8_t*, size_t);
Target find_target(const std::string& name);

}  // namespace glint::fuzz
