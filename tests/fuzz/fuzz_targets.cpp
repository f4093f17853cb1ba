#include "fuzz_targets.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "glint/core/error.h"
#include "glint/core/json_file.h"
#include "glint/golden/json_compare.h"
#include "glint/golden/manifest.h"
#include "glint/golden/port_check.h"
#include "glint/golden/report_part.h"
#include "glint/image/read_image.h"
#include "glint/mesh/load_mesh.h"
#include "glint/scene/scene.h"

namespace glint::fuzz {

namespace {

namespace fs = std::filesystem;

// This process's scratch folder (remove_scratch takes it away).
fs::path scratch_dir() {
  return fs::temp_directory_path() / ("glint_fuzz_" + std::to_string(::getpid()));
}

// This process's scratch folder, holding a file of the given name with the input.
fs::path scratch_named(const char* name, const uint8_t* data, size_t size) {
  const fs::path dir = scratch_dir();
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

// This process's scratch file with the given extension, holding the input.
fs::path scratch(const char* extension, const uint8_t* data, size_t size) {
  return scratch_named(("input" + std::string(extension)).c_str(), data, size);
}

// Runs f; InputError is the expected answer to bad input, anything else a finding.
template <class F>
int guarded(const char* what, F&& f) {
  try {
    f();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glint fuzz %s: unexpected exception: %s\n", what, e.what());
    std::abort();
  }
  return 0;
}

int mesh(const char* extension, const uint8_t* data, size_t size) {
  const fs::path p = scratch(extension, data, size);
  return guarded(extension, [&] { mesh::load_mesh(p); });
}

}  // namespace

int off(const uint8_t* data, size_t size) { return mesh(".off", data, size); }
int obj(const uint8_t* data, size_t size) { return mesh(".obj", data, size); }
int ply(const uint8_t* data, size_t size) { return mesh(".ply", data, size); }

int scene(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return guarded("scene", [&] { scene::parse_scene(text, "fuzz.json"); });
}

int image(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const fs::path p = scratch(data[0] % 2 ? ".png" : ".exr", data + 1, size - 1);
  return guarded("image", [&] { image::read_image(p); });
}

namespace {

// What a port check reads a candidate's document under: its caps, 1 GiB of memory.
JsonLimits document_limits() {
  JsonLimits limits = golden::candidate_json_limits();
  limits.max_memory = std::uint64_t(1) << 30;
  return limits;
}

// A candidate's document judged as port check judges it, against a golden scene that has
// both documents.
int candidate_document(const char* file, const uint8_t* data, size_t size) {
  // GLINT_FUZZ_GOLDEN: another golden folder (a long run keeps its own copy, so that the
  // tree it was built from may change under it).
  static const fs::path golden = std::getenv("GLINT_FUZZ_GOLDEN")
                                     ? fs::path(std::getenv("GLINT_FUZZ_GOLDEN"))
                                     : fs::path(GLINT_SOURCE_DIR) / "golden";
  static const golden::GoldenManifest manifest =
      golden::load_manifest(golden / "port-manifest.json");
  const std::string text(reinterpret_cast<const char*>(data), size);
  return guarded(file, [&] {
    golden::SceneCheck c;
    c.name = "fig7_knot_cartoon";
    c.tolerances = manifest.for_scene(c.name);
    golden::CandidateOutputs candidate;
    candidate.documents[file] = parse_json(text, file, document_limits());
    golden::judge_outputs(c, golden, candidate, true);
  });
}

}  // namespace

int compare_json(const uint8_t* data, size_t size) {
  const auto* begin = reinterpret_cast<const char*>(data);
  const char* nul = static_cast<const char*>(std::memchr(begin, 0, size));
  const size_t split = nul ? size_t(nul - begin) : size / 2;
  const std::string a(begin, split), b(begin + split + (nul ? 1 : 0), begin + size);
  return guarded("compare_json", [&] {
    JsonLimits limits;
    limits.max_bytes = kStageJsonBytes;
    limits.max_memory = std::uint64_t(1) << 30;
    golden::JsonTolerance t;
    t.number = {1e-6, 1e-6};
    const golden::JsonDiff d =
        golden::compare_json(parse_json(a, "a.json", limits), parse_json(b, "b.json", limits), t);
    if (d.difference_count < int64_t(d.differences.size())) std::abort();
  });
}

int report_part(const uint8_t* data, size_t size) {
  const fs::path p = scratch_named("part.json", data, size);
  return guarded("report_part", [&] { golden::read_report_part(p); });
}

int manifest(const uint8_t* data, size_t size) {
  const fs::path p = scratch_named("manifest.json", data, size);
  return guarded("manifest", [&] {
    const golden::GoldenManifest m = golden::load_manifest(p);
    for (const auto& [name, overrides] : m.scenes) golden::to_json(m.for_scene(name));
    golden::to_json(m.for_scene("table_knot"));
  });
}

int projectors(const uint8_t* data, size_t size) {
  return candidate_document("projectors.json", data, size);
}
int curvature(const uint8_t* data, size_t size) {
  return candidate_document("curvature.json", data, size);
}

void remove_scratch() {
  std::error_code ec;  // nothing to remove, or already gone: nothing to do
  fs::remove_all(scratch_dir(), ec);
}

Target find_target(const std::string& name) {
  if (name == "off") return off;
  if (name == "obj") return obj;
  if (name == "ply") return ply;
  if (name == "scene") return scene;
  if (name == "image") return image;
  if (name == "compare_json") return compare_json;
  if (name == "report_part") return report_part;
  if (name == "manifest") return manifest;
  if (name == "projectors") return projectors;
  if (name == "curvature") return curvature;
  return nullptr;
}

}  // namespace glint::fuzz
