// glint/render/render_frame.h -- one frame of a scene, top to bottom.
//
// prepare_scene() (render/scene_preparation.h) does the one-time work a scene needs;
// FrameRenderer::render() (render_frame.cpp) then renders any frame of it: its inputs
// (render/frame_inputs.h), projectors, then every pass (base, highlight, the AOVs of
// render/aovs.h) tile by tile, each tile resolved into the image as it is finished. A scene
// that does not ask for a stage does not run it. Nothing is kept between frames except what
// prepare_scene() made. The AOVs' passes and the tile sinks, which resolve and pack, are
// aovs.cpp's (src/render/frame_stages.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "glint/core/parallel.h"
#include "glint/highlight/projector_set.h"
#include "glint/image/image.h"
#include "glint/raster/renderer.h"
#include "glint/render/aovs.h"
#include "glint/render/scene_preparation.h"
#include "glint/scene/scene.h"

namespace glint::shading {
struct SurfaceUniforms;
class HighlightVertexShader;
class HighlightPixelShader;
}  // namespace glint::shading

namespace glint::render {

struct FrameInputs;

struct FrameRequest {
  int frame = 0;
  int width = 0, height = 0;  // 0: the scene's size
  std::vector<Aov> aovs;      // their channels follow R, G, B, A in this order
  // false: only the projectors (specular points, frames, walks) are computed and no pass is
  // drawn; `image` is left empty (glint coherence).
  bool draw = true;
};

// Milliseconds per stage of one frame (glint bench reports medians of these).
struct FrameTimes {
  double specular_points = 0;  // halfway vectors per vertex and the eq. 6 solves, all lights
  double halfway = 0, point_search = 0;  // its two parts (SpecularPointStats), all lights
  // Frames, frusta and the restriction walks: in a drawn frame they run beside the base
  // pass's vertex stage (render_frame.cpp), so base_pass and its vertex stage hold them too.
  double projectors = 0;
  // base_pass: every pass of the frame, drawn together tile by tile (base, highlights, AOVs),
  // with each tile's copy into the image, or its resolve and packing (supersampled frames and
  // AOVs); resolve: what is left after the tiles, the image's NaN and infinity check.
  // highlight_passes and aov_passes are 0: their passes are drawn with the base pass (the
  // fields stay for glint bench).
  double base_pass = 0, highlight_passes = 0, aov_passes = 0, resolve = 0, total = 0;
};

struct FrameResult {
  image::Image image;  // channels R, G, B, A, then the AOVs' channels in request order
  FrameTimes times;
  raster::DrawStats stats;                                // of the base pass
  raster::DrawStats highlight_stats;                      // of the highlight draw (or zero)
  std::vector<highlight::HighlightProjector> projectors;  // light by light, seed order
  int64_t triangles_visited = 0;                          // by all restriction walks
};

// Renders frames of one prepared scene. It owns the raster::Renderer and every frame-sized
// buffer, and reuses them from frame to frame: on this class of machine a fresh 16 MB
// allocation per frame costs more in page faults than drawing it. Every buffer is cleared
// at the start of a frame, so no frame sees anything of the one before.
class FrameRenderer {
 public:
  FrameRenderer(const scene::Scene& scene, const PreparedScene& prepared, ThreadPool& pool);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // The result stays valid until the next call.
  const FrameResult& render(const FrameRequest& request);

  // The per-fragment kernels' instruction set (raster::Renderer::set_isa): the same image
  // either way; for timing the two and for ports that want the baseline's loops.
  void set_isa(VectorIsa isa) { renderer_.set_isa(isa); }
  VectorIsa isa() const { return renderer_.isa(); }

 private:
  struct Buffers;
  // Specular points of every light, in object space, into the buffers
  // (highlight::frame_specular_points), then their projectors into result_
  // (highlight::projectors_from_points, on `pool`): frame_inputs.h's frame_projectors in two.
  void find_points(const FrameInputs& inputs, ThreadPool& pool);
  void make_projectors(const FrameInputs& inputs, ThreadPool& pool);
  // The highlight draw's vertices and triangles (every projector of result_.projectors, in
  // order, over its kept triangles) into the buffers; false when there are none.
  bool collect_highlight_geometry(const shading::SurfaceUniforms& uniforms);
  // The highlight draw, blended with `blend`, with no geometry until set_highlight_geometry
  // gives it the collected one.
  static raster::DrawCall highlight_call(const shading::HighlightVertexShader& vs,
                                         const shading::HighlightPixelShader& ps,
                                         raster::BlendMode blend);
  void set_highlight_geometry(raster::DrawCall& call) const;

  const scene::Scene& scene_;
  const PreparedScene& prepared_;
  ThreadPool& pool_;
  raster::Renderer renderer_;
  Buffers* buffers_;
  FrameResult result_;
};

// One frame, with buffers of its own (tests, one-off renders).
FrameResult render_frame(const scene::Scene& scene, const PreparedScene& prepared,
                         const FrameRequest& request, ThreadPool& pool);

}  // namespace glint::render
