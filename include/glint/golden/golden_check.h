// glint/golden/golden_check.h -- golden checks: render a scene, compare everything it
// produces with the files in golden/, or rewrite those files (`glint golden check|update`).
//
// Layout of a golden folder (GOLDEN, by default golden/ in the source tree):
//   GOLDEN/manifest.json             tolerances (manifest.h)
//   GOLDEN/NAME/image.exr            the frame: float32 RGBA, ZIP (image/write_image.h)
//   GOLDEN/NAME/highlight.exr        scenes with highlights: the highlight passes' coverage
//                                    of frame 0 (one float32 channel "highlight", in
//                                    [0, 1]: the `highlight` AOV), the mask inside which a
//                                    port is judged more tightly (manifest.h, structure)
//   GOLDEN/NAME/<document>.json      per-stage data the renderer provides for the scene
//                                    (stage_documents below: "projectors.json" and
//                                    "curvature.json" for scenes with highlights)
// NAME is the scene file's stem; every scenes/*.json is a golden scene, whatever its name.
// A scene renders frame 0 at the scene's own size with the caller's pool (the output does
// not depend on the thread count).
//
// A check fails when anything is missing: a golden for a scene (with the command to make
// it), a document the renderer provides but the golden lacks, or one the golden holds and
// the renderer no longer provides. Nothing here writes outside GOLDEN or the report folder,
// and every file is written under a temporary name and renamed (core/atomic_file.h).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/core/parallel.h"
#include "glint/diff/clusters.h"
#include "glint/diff/diff_images.h"
#include "glint/diff/flip.h"
#include "glint/golden/json_compare.h"
#include "glint/golden/manifest.h"
#include "glint/image/image.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

namespace glint::golden {

struct GoldenScene {
  std::string name;  // file stem
  std::filesystem::path scene_file;
};

// Every *.json directly in `scenes_dir`, sorted by name (byte order). Throws InputError
// when the folder is missing or holds no scene.
std::vector<GoldenScene> list_scenes(const std::filesystem::path& scenes_dir);

// --shard K/N: shard K (1-based) of N takes the scenes whose index in name order is
// congruent to K - 1 modulo N. Deterministic, needs nothing but the scene list, and the N
// shards together take every scene exactly once (round-robin keeps them within one scene of
// each other in size).
struct Shard {
  int index = 1, count = 1;
};
// Parses "K/N" with 1 <= K <= N; throws std::invalid_argument with a one-line reason.
Shard parse_shard(const std::string& text);
std::vector<GoldenScene> select_shard(const std::vector<GoldenScene>& scenes, Shard shard);

// What a golden scene produces: the image and the per-stage documents, by file name.
struct GoldenOutputs {
  image::Image image;
  image::Image highlight;  // one channel "highlight" (scenes with highlights), else empty
  std::map<std::string, nlohmann::json> documents;
  double prepare_ms = 0;  // prepare_scene: mesh load/build, curvature, textures
  double frame_ms = 0;    // render_frame: FrameTimes::total
};

// The per-stage documents of a rendered frame, by golden file name: for a scene with
// highlights, "curvature.json" (curvature_summary of the prepared curvature field) and
// "projectors.json" (projectors_to_json of the frame's projectors); none otherwise.
std::map<std::string, nlohmann::json> stage_documents(const render::PreparedScene& prepared,
                                                      const render::FrameResult& frame);

GoldenOutputs render_golden_outputs(const scene::Scene& scene, ThreadPool& pool);

struct DocumentCheck {
  enum class Status { kPass, kFail, kMissingGolden, kMissingNew };
  std::string file;  // "projectors.json"
  Status status = Status::kPass;
  JsonDiff diff;  // for kPass and kFail
};

struct SceneCheck {
  enum class Status { kPass, kWarn, kFail, kMissing, kError };
  std::string name;
  Status status = Status::kError;
  std::string message;  // one line: why this status ("" for pass)
  // What failed or warned, in a word or two each, in the order of the message: "count"
  // (pixels over fail), "hardfail", "non-finite", "size or channels", "cluster", "coverage",
  // "highlight.exr", "FILE POINTER" (a JSON document's first difference: the field),
  // "FILE seeds" (projector counts or seed triangles), "missing FILE", "unreadable FILE",
  // "error"; for a WARN the same words of the figures over their warn level.
  std::vector<std::string> reasons;
  GoldenTolerances tolerances;
  diff::DiffResult image;  // golden = A, new = B; verdict kFileError when not compared
  std::vector<DocumentCheck> documents;
  double prepare_ms = 0, frame_ms = 0;
  image::Image rendered, golden;  // kept for the report (empty when not available)
  // Structure (tolerances.structure, when enabled and the images were compared): the
  // 8-connected components of the pixels over image.fail, and inside the golden's highlight
  // coverage the covered pixels and those over structure.highlight_fail.
  diff::ClusterSummary clusters;
  int64_t highlight_pixels = 0, highlight_over = 0;
  bool structure_checked = false;
  // Where the compared files are (as given, for reports); "" when not read from a file.
  std::string golden_file, new_file;
  // Files a port did not provide (port checks only): "projectors.json", ...
  std::vector<std::string> not_provided;
  // FLIP of golden against new (tolerances.flip, when enabled and the images were compared):
  // its figures and error map; it fails the scene only over tolerances.flip's gates.
  diff::flip::Result flip;
  bool flip_checked = false;
  // Port checks: each of port_files() with where it came from, by the candidate's own word
  // (port.json, port/dump.h): "computed by the port", "taken from the reference" or "not
  // provided". In the scene's line, its figures (JUnit, report) and report.json's "stages".
  std::vector<std::pair<std::string, std::string>> stages;
};

// The candidate side of a comparison: what a renderer (or a port) produced for one scene.
struct CandidateOutputs {
  const image::Image* image = nullptr;              // nullptr: not provided
  std::map<std::string, nlohmann::json> documents;  // by golden file name
  const image::Image* highlight = nullptr;          // glint's own coverage (golden check only)
};

// Compares `candidate` with GOLDEN/NAME (c.name, c.tolerances set by the caller) and sets
// c's figures, status and message. `port`: documents are optional (one the golden holds
// and the candidate lacks is listed in c.not_provided, not a failure) and glint's own
// highlight.exr is not expected; otherwise every document must be on both sides. Adds the
// structure checks (manifest.h), FLIP where the tolerances enable it (on `pool`, or on the
// calling thread alone when null) and, for projectors.json, the number of projectors per
// light and their seed triangles. Throws on unreadable golden files.
void judge_outputs(SceneCheck& c, const std::filesystem::path& golden_dir,
                   const CandidateOutputs& candidate, bool port, ThreadPool* pool = nullptr);

// What a port's image is judged by when the tolerances allow a sub-pixel position error
// (StructureTolerances::position = delta, in pixels): `candidate` with, per pixel p and
// compared channel (`channels`, empty = all of the golden's), its difference d = c - g from
// `golden` shrunk towards 0 by delta G(p), G(p) the largest |g(n) - g(p)| over p's 8
// neighbours n inside the image (finite values only): a candidate that is the golden seen
// delta pixels off differs by at most about delta G, which this forgives, while a wrong value
// on a flat area keeps its whole error. A value within delta G of the golden becomes the
// golden's exactly; a non-finite value on either side is left as it is (the comparison fails
// it). Images of another size, or lacking a compared channel, come back unchanged (the
// comparison says why they mismatch). delta = 0: `candidate` itself.
image::Image position_tolerated(const image::Image& golden, const image::Image& candidate,
                                const std::vector<std::string>& channels, double delta);

const char* status_name(SceneCheck::Status status);  // "PASS", "WARN", "FAIL", ...

// Renders `scene` and compares it with GOLDEN/NAME under the manifest's tolerances for it.
// Never throws for a bad scene or golden: the error becomes kError with its message.
SceneCheck check_scene(const GoldenScene& scene, const std::filesystem::path& golden_dir,
                       const GoldenManifest& manifest, ThreadPool& pool);

struct FileChange {
  enum class Kind { kUnchanged, kCreated, kChanged, kRemoved };
  std::string file;  // relative to GOLDEN ("knot_gouraud/image.exr")
  Kind kind = Kind::kUnchanged;
  std::string how_much;  // for kChanged: "max error 0.0123 at (4, 9), 17 pixels differ"
};

struct SceneUpdate {
  std::string name;
  std::vector<FileChange> files;
};

// Renders `scene` and rewrites only the golden files whose content differs (an image with
// any value not bit-identical, a document not equal as JSON), each atomically; removes
// documents the renderer no longer provides. Throws on a bad scene.
SceneUpdate update_scene(const GoldenScene& scene, const std::filesystem::path& golden_dir,
                         ThreadPool& pool);

}  // namespace glint::golden
