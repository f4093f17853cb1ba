// glint/render/render_frame.h -- one frame of a scene, top to bottom.
//
// prepare_scene() does the one-time work a scene needs (load or build the mesh; for scenes
// with highlights: adjacency, curvature, textures); render_frame() then renders any frame of
// it: projectors, then every pass (base, highlight, AOVs) tile by tile, each tile resolved
// into the image as it is finished. A scene that does not ask for a stage does not run it.
// Nothing is kept between frames except what prepare_scene() made.
//
// The code is split by layer: src/render/scene_preparation.cpp (prepare_scene), frame.cpp
// (FrameRenderer::render: the frame from top to bottom), aovs.cpp (the AOVs' passes and the
// tile sinks, which resolve and pack).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "glint/core/parallel.h"
#include "glint/curvature/curvature_tensor.h"
#include "glint/highlight/principal_frames.h"
#include "glint/highlight/projector_set.h"
#include "glint/image/image.h"
#include "glint/mesh/adjacency.h"
#include "glint/mesh/load_mesh.h"
#include "glint/mesh/triangle_mesh.h"
#include "glint/raster/pipeline.h"
#include "glint/raster/sampler.h"
#include "glint/scene/scene.h"

namespace glint::shading {
struct SurfaceUniforms;
class HighlightVertexShader;
class HighlightPixelShader;
}  // namespace glint::shading

namespace glint::render {

struct FrameInputs;

// What a scene with highlights needs once: adjacency for the walks, the curvature field in
// object space (it holds under the object's rigid motion), and the highlight texture.
struct HighlightResources {
  mesh::MeshAdjacency adjacency;
  curvature::CurvatureField
      curvature;  // also the highlight stages' frames (highlight/principal_frames.h)
  raster::Texture texture;
  double mesh_radius = 0;  // bounding-sphere radius about the bounding box's centre, object space
  double adjacency_ms = 0, curvature_ms = 0, texture_ms = 0;
};

struct PreparedScene {
  mesh::TriangleMesh mesh;
  mesh::MeshLoadReport load_report;
  std::optional<HighlightResources> highlights;  // only when the scene has highlights
  double load_ms = 0;                            // reading or building the mesh
  double preprocess_ms = 0;  // adjacency, curvature, textures (0 when not needed)
};

PreparedScene prepare_scene(const scene::Scene& scene, ThreadPool& pool);

// The AOVs a frame may add to its RGBA, parsed once from their names (parse_aovs):
//  kZ          "Z": view-space depth along -z, scene units (far where nothing is drawn);
//              channel Z
//  kN          "N": world normal, channels N.x N.y N.z (0 where nothing is drawn)
//  kMask       "mask": 1 where the thresholded Blinn-Phong highlight N.H >= s_t of any light
//              is, per pixel (the truth a circle highlight is measured against; s_t is that
//              light's projector threshold); channel mask
//  kHighlight  "highlight": the coverage (alpha) of the highlight passes alone; channel
//              highlight
enum class Aov : uint8_t { kZ, kN, kMask, kHighlight };

// The AOVs named in `names`, in order. Throws InputError("--aov", name, ...) for a name that
// is none of Z, N, mask, highlight.
std::vector<Aov> parse_aovs(const std::vector<std::string>& names);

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
  double projectors = 0;                 // frames, frusta and the restriction walks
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
  // Specular points and projectors of every light, in object space, into result_
  // (frame_inputs.h: frame_projectors).
  void find_projectors(const FrameInputs& inputs);
  // The highlight draw's vertices and triangles (every projector of result_.projectors, in
  // order, over its kept triangles) into the buffers; false when there are none.
  bool collect_highlight_geometry(const shading::SurfaceUniforms& uniforms);
  // The highlight draw over the collected geometry, blended with `blend`.
  raster::DrawCall highlight_call(const shading::HighlightVertexShader& vs,
                                  const shading::HighlightPixelShader& ps,
                                  raster::BlendMode blend) const;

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
