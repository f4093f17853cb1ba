// glint/port/frame_source.h -- what a port takes from glint per frame, and the seam where its
// own point search goes in.
//
// A port keeps on the CPU what the paper keeps there: the scene, the prepared mesh (render
// normals), the curvature field, the highlight texture and, per frame, the restriction walks
// and the one-per-region filter (glint's). It does itself: every draw; every projector's
// frame, size and matrices (port/projector.h, always the port's own); and, when it has one,
// the search for the maximum specular points (a compute shader: PointSearch), whose
// candidates glint finishes exactly as it finishes its own (highlight::finish_specular_points:
// the merge, the frame at each point, the facing test).
//
// FrameSource::frame(k, width, height) gives frame k's inputs (render/frame_inputs.h:
// matrices, eye, lights in world and object space with their settings) and its projectors,
// light by light, each light's in increasing seed triangle order. Object space throughout.
#pragma once

#include <memory>
#include <stdexcept>
#include <vector>

#include "glint/core/error.h"
#include "glint/core/parallel.h"
#include "glint/highlight/projector_set.h"
#include "glint/highlight/specular_points.h"
#include "glint/render/frame_inputs.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

namespace glint::port {

// A scene feature the port lacks, named ("scenes/x.json: the port does not support ..."):
// thrown before any device work. Bad input for this port, so an InputError: the port exits 2
// (port/command_line.h).
struct Unsupported : InputError {
  explicit Unsupported(const std::string& message) : InputError("", "", message) {}
};

// A port's own search for candidate points (docs/method.md §2, eqs. 4-6): for one light,
// every triangle whose solve passes the rank, residual and barycentric tests, appended to
// `out` in increasing triangle order. Lights and eye in object space.
class PointSearch {
 public:
  PointSearch() = default;
  PointSearch(const PointSearch&) = delete;  // a search owns device objects
  PointSearch& operator=(const PointSearch&) = delete;
  virtual ~PointSearch() = default;
  virtual void find_candidates(const highlight::ObjectLight& light, const highlight::ObjectEye& eye,
                               const highlight::SpecularPointOptions& options,
                               std::vector<highlight::PointCandidate>& out) = 0;
};

// One frame as a port draws it.
struct Frame {
  render::FrameInputs inputs;
  std::vector<highlight::HighlightProjector> projectors;  // empty without highlights
};

class FrameSource {
 public:
  // Prepares the scene (render::prepare_scene: mesh, and for highlights adjacency,
  // curvature, texture) on `pool`, which must outlive this.
  FrameSource(const scene::Scene& scene, ThreadPool& pool);
  ~FrameSource();
  FrameSource(const FrameSource&) = delete;
  FrameSource& operator=(const FrameSource&) = delete;

  const scene::Scene& scene() const { return scene_; }
  const render::PreparedScene& prepared() const { return prepared_; }

  // From the next frame on, the points come from `search` (not owned; null: glint's own
  // find_specular_points).
  void use_point_search(PointSearch* search) { search_ = search; }
  bool own_points() const { return search_ != nullptr; }

  // Frame `frame` at width x height pixels; valid until the next call.
  const Frame& frame(int frame, int width, int height);

 private:
  const scene::Scene& scene_;
  ThreadPool& pool_;
  const render::PreparedScene prepared_;
  PointSearch* search_ = nullptr;
  highlight::RestrictionWorkspaces walks_;
  std::vector<highlight::PointCandidate> candidates_;
  Frame frame_;
};

}  // namespace glint::port
