// glint/port/dump.h -- the one writer of the dump schema (docs/porting.md, "One schema"):
// `glint render --dump DIR` and every port's --dump DIR write DIR through it, laid out like
// golden/NAME, so that `glint port check --candidate PARENT` reads DIR as it is.
//
// Files (a frame range's per-frame files get _%04d before the extension: dump_name):
//   mesh.ply        the mesh as the renderer indexes it (face k = triangle id k), binary
//                   float64: x y z, the render normals, and for scenes with highlights the
//                   curvature field (curvature_n*, kappa_max, kappa_min, emax_*, emin_*,
//                   anisotropy_weight)
//   curvature.json  curvature_summary (scenes with highlights)
//   port.json       who wrote the dump and where each stage's numbers come from (below)
//   image.exr       the frame as -o writes it, per frame
//   highlight.exr   the highlight passes' coverage (channel "highlight"), per frame, when the
//                   writer has it (glint does; a port need not)
//   projectors.json projectors_to_json (scenes with highlights), per frame
//   frame.json      the frame's matrices, eye and lights (frame_json), per frame
//
// port.json, the candidate's word on each stage that `glint port check` reports per scene:
//   {"version": 1, "program": "glint-gl", "device": "...",
//    "stages": {"image.exr": "port", "projectors.json": "port", "curvature.json": "reference"}}
// "port": computed by the program; "reference": taken from glint (as the GL port takes the
// curvature field from glint's prepared scene, a real port from the dump's mesh.ply). A
// candidate folder without port.json claims every file it holds as computed by the port.
//
// Object space throughout the documents, as render/frame_inputs.h; matrices are 4 rows of 4
// numbers for column vectors; no absolute path is written.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/core/args.h"
#include "glint/core/atomic_file.h"
#include "glint/highlight/projector_set.h"
#include "glint/image/image.h"
#include "glint/render/frame_inputs.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

namespace glint::port {

// Where a stage's numbers come from (port.json).
enum class Source { kPort, kReference };

struct Provenance {
  std::string program;  // "glint", "glint-gl"
  std::string device;   // the renderer's own name for what it ran on; "" for glint
  Source image = Source::kPort, projectors = Source::kPort, curvature = Source::kPort;
};

// "name.ext", or with a frame range "name_%04d.ext" of `frame`.
std::string dump_name(const std::string& file, bool range, int frame);

// Claims every path a dump of `frames` writes into `dir` ("--dump's frame.json"), to check
// the run's outputs before any work.
void claim_dump(OutputNames& outputs, const std::filesystem::path& dir, const FrameRange& frames);

// Stages the frame-independent files (mesh.ply, curvature.json, port.json) into `outputs`.
void stage_scene_dump(OutputTransaction& outputs, const std::filesystem::path& dir,
                      const render::PreparedScene& prepared, const Provenance& provenance);

// Stages one frame's files. `projectors`: the frame's (written for scenes with highlights);
// `coverage`: the highlight coverage image (one channel "highlight"), or null when the
// writer has none.
void stage_frame_dump(OutputTransaction& outputs, const std::filesystem::path& dir,
                      const scene::Scene& scene, const render::FrameInputs& inputs,
                      const std::vector<highlight::HighlightProjector>& projectors,
                      const image::Image& image, const image::Image* coverage, bool range);

// frame.json: version, scene (relative path), frame, width, height; world_from_object,
// object_from_world, view_from_world, clip_from_view, clip_from_world; eye: orthographic and
// position (perspective) or direction (orthographic), object space, with position_world /
// direction_world; lights: per scene light light, kind (directional: direction; point:
// position), object space, the _world value, color, highlights; for scenes with highlights
// camera_right_object and mesh_radius.
nlohmann::json frame_json(const scene::Scene& scene, const render::FrameInputs& inputs);

}  // namespace glint::port
