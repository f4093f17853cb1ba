// glint/golden/port_check.h -- judging a port's outputs against the goldens
// (`glint port check`; docs/porting.md, tier 3).
//
// A candidate folder is laid out like golden/ (and like `glint render --dump DIR`):
//   CANDIDATE/NAME/image.exr         frame 0 at the scene's size, linear float RGBA
//   CANDIDATE/NAME/projectors.json   the projectors document (highlight/projector_set.h)
//   CANDIDATE/NAME/curvature.json    the curvature summary (curvature/curvature_report.h)
// Every golden scene is counted. The image is the main output: a scene folder without
// image.exr is MISSING (a failure), whatever else it holds, and the files it gave are listed.
// The documents are optional: one it lacks is listed as not provided. A file it gives is
// compared: the image with glint diff's semantics plus the structure checks (manifest.h),
// the documents with compare_json plus the projectors' per-light seed triangles. Other files
// in the folder (a dump's mesh.ply, frame.json, ...) are ignored. Nothing is rendered and
// nothing is written here.
//   CANDIDATE/NAME/port.json         optional: where each file's numbers come from,
//                                    "stages": {"image.exr": "port" | "reference", ...}
//                                    (port/dump.h); without it every file given counts as
//                                    computed by the port. Reported per stage (SceneCheck::
//                                    stages); a port.json that cannot be read FAILS, named.
//
// A candidate is a port's output, never the goldens themselves: golden_aliases lists the
// candidate files that are golden files (a symlink into GOLDEN, a scene folder linked to
// GOLDEN/NAME, a hard link, a candidate folder that is GOLDEN or inside it), which
// `glint port check` refuses before it compares anything (exit 2: docs/porting.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "glint/core/json_file.h"
#include "glint/golden/golden_check.h"
#include "glint/golden/manifest.h"

namespace glint::golden {

// The files of a candidate scene folder that are compared, in the order they are read.
inline const std::vector<std::string>& port_files() {
  static const std::vector<std::string> files = {"image.exr", "projectors.json", "curvature.json"};
  return files;
}

// Every folder GOLDEN/NAME holding an image.exr, as GoldenScene (scene_file empty), sorted
// by name. Throws InputError when GOLDEN is missing or holds no golden scene.
std::vector<GoldenScene> list_golden_scenes(const std::filesystem::path& golden_dir);

// The limits a candidate's documents are read under (core/json_file.h: 1 GiB of text, depth
// 64); the command sets max_memory from its memory budget.
inline JsonLimits candidate_json_limits() {
  JsonLimits limits;
  limits.max_bytes = kStageJsonBytes;
  return limits;
}

// The candidate paths of `scenes` that are golden files, each with the reason ("resolves to
// GOLDEN/table_knot/image.exr, inside the golden folder GOLDEN"): CANDIDATE itself when it is
// GOLDEN or lies inside it (then nothing else), else every CANDIDATE/NAME/FILE of port_files()
// that exists and whose real path (every symlink resolved) lies inside GOLDEN's, or that is
// the same file as a file in GOLDEN/*/ (a hard link: the same device and inode). Empty: none.
struct GoldenAlias {
  std::filesystem::path file;  // as the candidate names it
  std::string reason;
};
std::vector<GoldenAlias> golden_aliases(const std::filesystem::path& candidate_dir,
                                        const std::filesystem::path& golden_dir,
                                        const std::vector<GoldenScene>& scenes);

// Compares CANDIDATE/NAME with GOLDEN/NAME under manifest.for_scene(NAME) (FLIP, where the
// manifest enables it, on `pool`; on the calling thread when null). Never throws for bad
// candidate files: an unreadable image or document (not a regular file, not JSON, over a
// limit of core/json_file.h) makes the scene FAIL with the file's name and the reader's
// message. A document over document_limits.max_memory throws MemoryBudgetError: the run, not
// the port, is over its budget.
SceneCheck check_candidate(const std::string& name, const std::filesystem::path& candidate_dir,
                           const std::filesystem::path& golden_dir, const GoldenManifest& manifest,
                           ThreadPool* pool = nullptr,
                           const JsonLimits& document_limits = candidate_json_limits());

}  // namespace glint::golden
