// glint/golden/port_check.h -- judging a port's outputs against the goldens
// (`glint port check`; docs/porting.md, tier 3).
//
// A candidate folder is laid out like golden/ (and like `glint render --dump DIR`):
//   CANDIDATE/NAME/image.exr         frame 0 at the scene's size, linear float RGBA
//   CANDIDATE/NAME/projectors.json   the projectors document (highlight/projector_set.h)
//   CANDIDATE/NAME/curvature.json    the curvature summary (curvature/curvature_report.h)
// Each file is optional, but every golden scene is counted: a scene folder with none of them
// is MISSING (a failure), a file it lacks is listed as not provided, and a file it gives is
// compared: the image with glint diff's semantics plus the structure checks (manifest.h),
// the documents with compare_json plus the projectors' per-light seed triangles. Other files
// in the folder (a dump's mesh.ply, frame.json, ...) are ignored. Nothing is rendered and
// nothing is written here.
//   CANDIDATE/NAME/port.json         optional: where each file's numbers come from,
//                                    "stages": {"image.exr": "port" | "reference", ...}
//                                    (port/dump.h); without it every file given counts as
//                                    computed by the port. Reported per stage (SceneCheck::
//                                    stages); a port.json that cannot be read FAILS, named.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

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

// Compares CANDIDATE/NAME with GOLDEN/NAME under manifest.for_scene(NAME). Never throws for
// bad candidate files: an unreadable image or document makes the scene FAIL with the
// file's name and the reader's message.
SceneCheck check_candidate(const std::string& name, const std::filesystem::path& candidate_dir,
                           const std::filesystem::path& golden_dir, const GoldenManifest& manifest);

}  // namespace glint::golden
