// src/render/frame_stages.h -- the layers FrameRenderer::render (frame.cpp) calls: the
// per-light highlight settings (scene_preparation.cpp), and the AOVs' passes, the tile sinks,
// the resolve and the packing of the image (aovs.cpp). Internal to the render module.
//
// Tile targets (raster::TileCommand::target) of a frame: kColourTarget holds the base and
// highlight passes; each AOV that needs a pass has a target of its own; every target shares
// the tile's depth, which only the base pass writes, so each AOV pass sees the base pass's
// depth exactly (DepthTest::kEqual re-shades every visible pixel, and only those).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "glint/core/parallel.h"
#include "glint/core/vector_isa.h"
#include "glint/highlight/projector_set.h"
#include "glint/image/image.h"
#include "glint/raster/pipeline.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"
#include "glint/shading/surface_shaders.h"

namespace glint::render {

// The settings for light i: the scene-wide ones, its own projector parameters if it has
// them, and the radius bound the scene chose (scene.h, HighlightDesc::RadiusBound).
highlight::HighlightSettings light_settings(const scene::HighlightDesc& desc, size_t light,
                                            const HighlightResources& res);

enum TileTarget : int32_t {
  kColourTarget = 0,
  kNormalTarget = 1,     // Aov::kN
  kMaskTarget = 2,       // Aov::kMask: the maximum over the lights
  kMaskLightTarget = 3,  //   one light's, before it joins the maximum
  kCoverageTarget = 4,   // Aov::kHighlight
};
static_assert(kCoverageTarget < raster::kMaxTileTargets);

// Frame-sized copies of the tile targets, for a frame that has more to do than copy its
// colour into the image (AOVs, or a resolve): the sink writes them, resolve_and_pack reads
// them. Sized (not cleared: every pixel is written) by size_frame_targets.
struct FrameTargets {
  raster::Framebuffer base;                    // colour and depth
  raster::Framebuffer normal, mask, coverage;  // colour; only those the AOVs need
  raster::Framebuffer resolved, resolved_normal, resolved_mask, resolved_coverage;  // ss > 1
  std::vector<float> view_depth;   // Aov::kZ, one sample per pixel
  std::vector<int64_t> first_bad;  // resolve_and_pack's, per band of rows
};

// The draws of one frame's `aovs`, after the base (calls[0]) and highlight draws: appended to
// `calls`, their tile commands to `program`. `highlight` is the colour highlight draw, or
// null when the frame has none; its coverage pass is that draw blended premultiplied-over.
// The object holds the AOVs' pixel shaders: keep it (and `aovs`) alive until the frame is
// drawn.
class AovPasses {
 public:
  AovPasses(const scene::Scene& scene, const PreparedScene& prepared,
            const shading::SurfaceUniforms& uniforms, const raster::VertexShader& surface_vs,
            const std::vector<Aov>& aovs);
  void append(const raster::DrawCall* highlight, std::vector<raster::DrawCall>& calls,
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
// so the error names the same pixel on any pool.
class ImageTileSink : public raster::TileSink {
 public:
  ImageTileSink(image::Image& image, std::vector<int64_t>& first_bad, VectorIsa isa);
  void tile_done(const raster::TileView& t) const override;

 private:
  image::Image& image_;
  std::vector<int64_t>& first_bad_;
  int tiles_x_;
  VectorIsa isa_;  // of the rows' copy and fill (the same bits either way)
};

// Any other frame: each finished tile's targets copied into `targets` (frame-sized, sized by
// size_frame_targets for the same AOVs and size) for resolve_and_pack.
class FrameTargetSink : public raster::TileSink {
 public:
  FrameTargetSink(FrameTargets& targets, const std::vector<Aov>& aovs);
  void tile_done(const raster::TileView& t) const override;

 private:
  FrameTargets& targets_;
  bool normal_ = false, mask_ = false, coverage_ = false;
};

// Sizes the frame targets the sink writes for `aovs` on a width x height target (allocating
// only when the size changes).
void size_frame_targets(FrameTargets& targets, const std::vector<Aov>& aovs, int width, int height);

// The image from the frame targets: box resolve of ss x ss samples (raster::resolve_box), Z
// as the mean of the samples' view depths, and the channels R, G, B, A then the AOVs' in
// request order; throws as throw_if_nonfinite does.
void resolve_and_pack(const scene::Scene& scene, const std::vector<Aov>& aovs, int width,
                      int height, FrameTargets& targets, ThreadPool& pool, VectorIsa isa,
                      image::Image& image);

// Never let a NaN or an infinity reach an output. first_bad: per piece of the image (a tile,
// a band of rows), the index into image.pixels of its first non-finite value, or -1; the
// smallest names the pixel, the same on any pool. Every input the scene loader accepts is
// finite, so an infinity there is an overflow of float by the scene's own magnitudes
// (colours, coefficients, intensities, texture values): bad input, named in the scene file
// (exit 2). A NaN has no such reading and is an internal error.
void throw_if_nonfinite(const std::vector<int64_t>& first_bad, const image::Image& image,
                        const std::filesystem::path& scene_file);

}  // namespace glint::render
