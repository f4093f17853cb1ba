// src/render/frame_stages.h -- the layers FrameRenderer::render (render_frame.cpp) calls: the AOVs'
// passes and the tile sinks, which resolve and pack the image tile by tile (aovs.cpp).
// Internal to the render module.
//
// Tile targets (raster::TileCommand::target) of a frame: kColourTarget holds the base and
// highlight passes; each AOV that needs a pass has a target of its own; every target shares
// the tile's depth, which only the base pass writes, so each AOV pass sees the base pass's
// depth exactly (DepthTest::kEqual re-shades every visible pixel, and only those).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "glint/core/parallel.h"
#include "glint/core/vector_isa.h"
#include "glint/highlight/projector_set.h"
#include "glint/image/image.h"
#include "glint/image/row_stores.h"
#include "glint/raster/pipeline.h"
#include "glint/render/frame_inputs.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"
#include "glint/shading/surface_shaders.h"

namespace glint::render {

enum TileTarget : int32_t {
  kColourTarget = 0,
  kNormalTarget = 1,     // Aov::kN
  kMaskTarget = 2,       // Aov::kMask: the maximum over the lights
  kMaskLightTarget = 3,  //   one light's, before it joins the maximum
  kCoverageTarget = 4,   // Aov::kHighlight
};
static_assert(kCoverageTarget < raster::kMaxTileTargets);

// The draws of one frame's `aovs`, after the base (calls[0]) and highlight draws: appended to
// `calls`, their tile commands to `program`. `highlight` is the colour highlight draw, or
// null when the frame has none; its coverage pass is that draw blended premultiplied-over.
// The object holds the AOVs' pixel shaders: keep it (and `aovs`) alive until the frame is
// drawn. append returns the coverage pass's index in `calls` (-1: none), a copy of the
// highlight draw whose geometry is that draw's.
class AovPasses {
 public:
  AovPasses(const FrameInputs& inputs, const PreparedScene& prepared,
            const shading::SurfaceUniforms& uniforms, const raster::VertexShader& surface_vs,
            const std::vector<Aov>& aovs);
  int32_t append(const raster::DrawCall* highlight, std::vector<raster::DrawCall>& calls,
                 std::vector<raster::TileCommand>& program);

 private:
  const PreparedScene& prepared_;
  const raster::VertexShader& surface_vs_;
  const std::vector<Aov>& aovs_;
  shading::NormalAovPixelShader normal_ps_;
  std::vector<shading::SpecularMaskPixelShader> mask_ps_;  // one per light
};

// An RGBA frame of one sample per pixel: each finished tile's colour rows copied into the
// image, and the tile's first non-finite value (row-major, -1 if none) into first_bad[tile],
// so the error names the same pixel on any pool. `stores`: how the rows reach the image
// (image::row_stores_for the image's bytes: streamed into an image larger than the caches,
// with one store_fence a tile).
class ImageTileSink : public raster::TileSink {
 public:
  ImageTileSink(image::Image& image, std::vector<int64_t>& first_bad, VectorIsa isa,
                image::RowStores stores);
  void tile_done(const raster::TileView& t) const override;

 private:
  image::Image& image_;
  std::vector<int64_t>& first_bad_;
  int tiles_x_;
  VectorIsa isa_;            // of the rows' copy and fill (the same bits either way)
  image::RowStores stores_;  // the same bits either way
};

// The image's channels for `aovs`: R, G, B, A, then the AOVs' in request order.
std::vector<std::string> image_channels(const std::vector<Aov>& aovs);

// Any other frame (AOVs, or ss x ss samples per pixel, the scene's "samples"), drawn with
// draw_tiles' tile groups of ss x ss tiles, so that each view the sink gets holds whole output
// pixels (an output tile, kTileSize a side): resolved and packed straight into `image` (sized
// with image_channels): colour and each AOV pass by raster::resolve_box's box filter (the
// samples summed row by row, left to right, then divided by ss^2; at one sample, the values
// themselves), Z as the mean of the samples' view depths; the output tile's first non-finite
// value (row-major, -1 if none) into first_bad[tile], as ImageTileSink's. No target is ever
// stored whole. Each output row is packed on the stack and copied into the image with its
// non-finite scan, its stores as `stores` says (image::row_stores_for the image's bytes).
class ResolveTileSink : public raster::TileSink {
 public:
  ResolveTileSink(const scene::Scene& scene, const std::vector<Aov>& aovs, image::Image& image,
                  std::vector<int64_t>& first_bad, VectorIsa isa, image::RowStores stores);
  void tile_done(const raster::TileView& t) const override;

 private:
  const std::vector<Aov>& aovs_;
  image::Image& image_;
  std::vector<int64_t>& first_bad_;
  int ss_;
  int tiles_x_;  // output tiles per row
  double near_, far_;
  bool ortho_;
  VectorIsa isa_;
  image::RowStores stores_;
};

// Never let a NaN or an infinity reach an output. first_bad: per piece of the image (a tile,
// a band of rows), the index into image.pixels of its first non-finite value, or -1; the
// smallest names the pixel, the same on any pool. Every input the scene loader accepts is
// finite, so an infinity there is an overflow of float by the scene's own magnitudes
// (colours, coefficients, intensities, texture values): bad input, named in the scene file
// (exit 2). A NaN has no such reading and is an internal error.
void throw_if_nonfinite(const std::vector<int64_t>& first_bad, const image::Image& image,
                        const std::filesystem::path& scene_file);

}  // namespace glint::render
