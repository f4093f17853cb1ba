// src/raster/tile.h -- binning into tiles (binning.cpp) and per-tile rasterization: the
// coverage scans (coverage.cpp) feeding the fragment batch's interpolation, depth test, pixel
// shading and output merge (fragment_batch.h). Internal to the raster module.
//
// Binning runs with setup, one group of consecutive setup chunks per task, and each tile then
// takes its triangles from the groups in order, so every tile lists its triangles in
// submission order whatever the pool did. A tile is then rendered whole by one thread: for each
// triangle of its bin, in order, the pixels of the triangle's bounding box inside the tile are
// tested with incremental 64-bit edge functions (Direct3D 11 top-left rule; a wide box finds each
// row's span from the edges' crossings, exactly), gathered into batches of up to kFragmentBatch,
// depth-tested, shaded, and merged, in submission order (consecutive small triangles share a
// batch, and a full batch waits until the next one fills: coverage.cpp's BatchQueue;
// make_tile_job says why that is exact). Varyings reach the shader AoS or SoA, as it asks.
// Shortcuts that change no result: a row span whose stored depths all lie in front of the
// triangle is skipped before its fragments are made; spans whose edge values fit in int32 lanes
// (raster/fixed_point.h, kLaneEdgeLimit) are made four fragments at a time; the depth test runs
// four at a time into a bit mask. With VectorIsa::kAvx2, a box whose edge values fit in int32
// lanes (every triangle of a few dozen pixels) is instead scanned eight pixels at a time in
// int32 lanes: the same fragments, in the same order, less the spans that the span scan's
// occlusion test drops (the depth test rejects their fragments anyway).
#pragma once

#include <utility>
#include <vector>

#include "raster/setup.h"

// The AVX2 builds of the batch loops and the small-box scan (fragment_batch.cpp,
// coverage.cpp) need GCC or Clang on x86-64.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define GLINT_HAVE_AVX2_PATH 1
#endif

namespace glint::raster::detail {

// One group of consecutive setup chunks binned (bin_group, run with the group's setup on the
// pool): its triangles sorted by tile, each tile's in submission order. Cache-line aligned,
// as SetupChunk is: neighbouring groups are binned by different threads at once.
struct alignas(64) BinGroup {
  std::vector<const SetupTriangle*> triangles;
  std::vector<int32_t> first;  // [tiles + 1]: tile t's triangles are [first[t], first[t + 1])
  std::vector<std::pair<int32_t, const SetupTriangle*>> staged;  // bin_group's scratch
};

// Bins the triangles of chunks[0 .. chunk_count) (in order) into the tiles they may cover.
// Every output is overwritten: the group's buffers are reused from draw to draw.
void bin_group(const SetupChunk* chunks, int chunk_count, int tiles_x, int tiles_y, BinGroup& out);

// A tile's triangles over a draw's groups in group order: the draw's submission order.
struct TileBin {
  const BinGroup* groups = nullptr;
  int group_count = 0;
  size_t tile = 0;
  bool empty() const {
    for (int g = 0; g < group_count; ++g)
      if (groups[g].first[tile + 1] > groups[g].first[tile]) return false;
    return true;
  }
  int64_t triangles() const {
    int64_t n = 0;
    for (int g = 0; g < group_count; ++g) n += groups[g].first[tile + 1] - groups[g].first[tile];
    return n;
  }
};

// Where the pixels of the tile being rendered live: the whole target (origin 0, stride =
// its width) or a tile-sized buffer (origin = the tile's top-left pixel, stride kTileSize).
struct TilePixels {
  glm::vec4* color = nullptr;
  float* depth = nullptr;
  size_t stride = 0;
  int32_t x0 = 0, y0 = 0;
  // Offset of target pixel (x, y).
  size_t index(int32_t x, int32_t y) const { return size_t(y - y0) * stride + size_t(x - x0); }
};

struct TileJob {
  const VaryingLayout* layout = nullptr;
  const PixelShader* shader = nullptr;
  PipelineState state;
  int32_t width = 0, height = 0;  // the target's size in pixels
  TilePixels pixels;              // set per tile
  bool soa = false;  // shader->varying_storage() == kSoA: fill FragmentBatch::varyings_soa
  const TargetClear* clear_first = nullptr;  // DrawCall::clear_first
  VectorIsa isa = VectorIsa::kBaseline;      // Renderer::isa(): which build of the batch loops
  // A batch holds each pixel at most once (make_tile_job).
  bool one_per_pixel = false;
};

// The job of a draw: its state, shader, layout and target size. A batch holds the fragments
// of consecutive triangles (fragment_batch.h), tested, shaded and merged together; that is
// exact where the draw writes and tests depth only if the batch holds each pixel at most
// once: then the depth a fragment is tested against is the one a late test would see, as
// nothing else writes its pixel until the batch is merged, and a fragment the shader discards
// writes nothing, exactly as after a late test. (A triangle whose pixels meet the batch's
// starts a batch of its own: coverage.cpp's BatchQueue.) Without a depth write, or without a
// test, no fragment's test depends on another's, and the merge applies colours in order.
TileJob make_tile_job(const DrawCall& call, const VaryingLayout& layout, int32_t width,
                      int32_t height, VectorIsa isa);

// Renders tile (tile_x, tile_y) of the target job.pixels points into from `bin` (after
// clearing the tile when job.clear_first is set); returns the fragments shaded.
int64_t render_tile(const TileJob& job, int tile_x, int tile_y, const TileBin& bin);

}  // namespace glint::raster::detail
