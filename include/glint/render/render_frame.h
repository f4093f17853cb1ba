// glint/render/render_frame.h -- one frame of a scene, top to bottom.
//
// prepare_scene() does the one-time work a scene needs (load or build the mesh; for scenes
// with highlights: adjacency, curvature, textures); render_frame() then renders any frame of
// it: base pass, AOV passes, highlight passes, resolve. A scene that does not ask for a
// stage does not run it. Nothing is kept between frames except what prepare_scene() made.
#pragma once

#include <string>
#include <vector>

#include "glint/core/parallel.h"
#include "glint/image/image.h"
#include "glint/mesh/load_mesh.h"
#include "glint/mesh/triangle_mesh.h"
#include "glint/raster/pipeline.h"
#include "glint/scene/scene.h"

namespace glint {

struct PreparedScene {
  TriangleMesh mesh;
  MeshLoadReport load_report;
  double load_ms = 0;        // reading or building the mesh
  double preprocess_ms = 0;  // adjacency, curvature, textures (0 when not needed)
};

PreparedScene prepare_scene(const Scene& scene, ThreadPool& pool);

// AOV names: "Z" (view-space depth along -z, scene units; far where nothing is drawn),
// "N" (world normal, channels N.x N.y N.z; 0 where nothing is drawn).
struct FrameRequest {
  int frame = 0;
  int width = 0, height = 0;  // 0: the scene's size
  std::vector<std::string> aovs;
};

// Milliseconds per stage of one frame (glint bench reports medians of these).
struct FrameTimes {
  double base_pass = 0, aov_passes = 0, resolve = 0, total = 0;
};

struct FrameResult {
  Image image;  // channels R, G, B, A, then the AOVs' channels in request order
  FrameTimes times;
  raster::DrawStats stats;  // of the base pass
};

// Renders frames of one prepared scene. It owns the raster::Renderer and every frame-sized
// buffer, and reuses them from frame to frame: on this class of machine a fresh 16 MB
// allocation per frame costs more in page faults than drawing it. Every buffer is cleared
// at the start of a frame, so no frame sees anything of the one before.
class FrameRenderer {
 public:
  FrameRenderer(const Scene& scene, const PreparedScene& prepared, ThreadPool& pool);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // The result stays valid until the next call. Throws InputError for an unknown AOV name.
  const FrameResult& render(const FrameRequest& request);

 private:
  struct Buffers;
  const Scene& scene_;
  const PreparedScene& prepared_;
  raster::Renderer renderer_;
  Buffers* buffers_;
  FrameResult result_;
};

// One frame, with buffers of its own (tests, one-off renders).
FrameResult render_frame(const Scene& scene, const PreparedScene& prepared,
                         const FrameRequest& request, ThreadPool& pool);

}  // namespace glint
