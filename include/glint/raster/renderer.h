// glint/raster/renderer.h -- the emulated GPU's driver: Renderer runs draw calls and tile
// programs (raster/pipeline.h: the contract, its conventions and what it does not do) on a
// ThreadPool the caller owns, stage by stage (renderer.cpp: setup, binning, coverage, the
// fragment batch), and resolve_box filters a supersampled target down. Output is
// bit-identical for any ThreadPool size.
#pragma once

#include <cstdint>
#include <span>

#include <glm/vec4.hpp>

#include "glint/core/function_ref.h"
#include "glint/core/parallel.h"
#include "glint/core/vector_isa.h"
#include "glint/raster/pipeline.h"

namespace glint::raster {

// Counters and per-stage times of the draws since the last reset (for glint bench).
//  triangles_culled: dropped whole -- back/front-face culling, zero area after snapping,
//    outside the view volume or the target, or a non-finite clip position;
//  triangles_clipped: triangles that crossed a clip plane (near, far, w, guard band);
//  triangles_rasterized: triangles that reached the rasterizer (a clipped triangle counts
//    once per triangle of its fan); fragments_shaded: fragments given to the pixel shader
//    (those that passed the early depth test, see src/raster/fragment_batch.cpp).
struct DrawStats {
  int64_t draws = 0, triangles_in = 0, triangles_culled = 0, triangles_clipped = 0,
          triangles_rasterized = 0, fragments_shaded = 0;
  double vertex_ms = 0, setup_ms = 0, raster_ms = 0;  // raster_ms: binning + tiles + shading

  DrawStats& operator+=(const DrawStats& o) {
    draws += o.draws, triangles_in += o.triangles_in, triangles_culled += o.triangles_culled;
    triangles_clipped += o.triangles_clipped, triangles_rasterized += o.triangles_rasterized;
    fragments_shaded += o.fragments_shaded;
    vertex_ms += o.vertex_ms, setup_ms += o.setup_ms, raster_ms += o.raster_ms;
    return *this;
  }
};

// Work of the caller's that draw_tiles runs beside its vertex stage, and the calls it completes
// (draw_tiles' `beside`). `task` runs once, as the first task of the pool run that shades the
// vertices of every call not in `late` (task 0, the start of the calling thread's block: it runs
// there unless the schedule moves it). It must not use draw_tiles' pool (that run is under way).
// It may set, of each call in `late`, the vertex and triangle counts, the triangles and what the
// call's shaders read, all of which draw_tiles reads only after it (and checks then); each late
// call's vertex stage runs after the task, in the same task, in late's order, and its setup and
// tiles with the other calls'. The same pixels as draw_tiles of the calls as the task leaves
// them. calls[0] is never late.
struct VertexStageBeside {
  FunctionRef<void()> task;       // empty: nothing beside, no call late
  std::span<const int32_t> late;  // indices into the calls, each at most once
  // Whether a small draw (at most 32 chunks of 256 vertices, the calls not late together) on
  // a pool of more than one thread shades its vertices and sets up its triangles in one pool
  // run with the task: task 0 is the task, then the late calls' vertex stages and their setup;
  // the other tasks are the other calls' setup groups, each of which first shades what vertex
  // chunks nobody has claimed yet and waits for the rest. So the worker shades the vertices
  // and sets up the triangles that read them, in its own caches, while the caller runs the
  // task, and no run ends between the stages (the 128 x 128 sphere at 2 threads: 0.961 of
  // the frame in two runs, docs/performance.md, session 29). false, or a larger draw: a run
  // each (the vertex run with the task as its task 0, then the setup run). The same pixels
  // either way; the stage times split where the last vertex chunk ends.
  bool fuse_setup = true;
};

// Executes draw calls on a ThreadPool the caller owns. Holds scratch memory reused across
// draws (no allocation per triangle or pixel), and no state that changes the image.
class Renderer {
 public:
  explicit Renderer(ThreadPool& pool);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws into `target` (the viewport is the whole target); complete on return.
  // Throws std::out_of_range for a vertex index outside [0, vertex_count), std::logic_error
  // (GLINT_CHECK) for missing shaders, a varying count outside [0, kMaxVaryings], or a target
  // that is empty, inconsistent, or larger than kMaxTargetSize (raster/fixed_point.h) a side.
  void draw(const DrawCall& call, Framebuffer& target);

  // calls[0 .. call_count) drawn into a width x height target that is never stored whole:
  // every tile runs `program` (TileCommand) in tile-sized buffers, one per colour target it
  // names, and is then handed to `sink`; the buffers stay in the drawing core's cache. An
  // empty program draws each call in turn into target 0. calls[0].clear_first must be set:
  // it clears target 0 and the depth before calls[0] draws (put it first); any other target
  // holds unspecified values until the program clears it. The same pixels, bit for bit, as
  // running the program on frame-sized targets with Renderer::draw (every pixel sees the
  // same fragments in the same order; tiles are independent). call_stats (if set):
  // [call_count], each call's counters; the calls' vertex stages run together, then their
  // setups and binning (one pool run each, or one for both: VertexStageBeside::fuse_setup),
  // and then the tiles, so those times all go to the first call's vertex_ms, setup_ms and
  // raster_ms. The tile buffers (80 KiB for one
  // target, 400 KiB for more) live on the stack of each thread that draws a tile, the calling
  // thread included: call it from a thread with at least a MiB of stack (the main thread's
  // and std::thread's defaults are megabytes).
  // group (1 .. kMaxTileGroup): with g > 1 the sink is handed groups of g x g tiles instead
  // (TileView), each group's tiles run by one thread, row by row, in place in a group-sized
  // buffer per target (g * kTileSize a side, reused: a ScratchPool of at most one per
  // thread): the same pixels again, since every tile is independent. A supersampled frame of
  // g x g samples per pixel draws so that every group holds whole output pixels (kTileSize
  // of them a side), which its sink resolves at once: no target is ever stored whole.
  // beside: work run beside the vertex stage, which may complete calls (VertexStageBeside).
  void draw_tiles(const DrawCall* calls, int call_count, int width, int height,
                  const TileSink& sink, DrawStats* call_stats = nullptr,
                  std::span<const TileCommand> program = {}, int group = 1,
                  const VertexStageBeside& beside = {});

  // Sets every pixel of `target` to clear_color and its depth to clear_depth, on the pool
  // (fixed chunks of pixels; the same result as std::fill, faster on a large target).
  void clear(Framebuffer& target, glm::vec4 clear_color, float clear_depth = 1.0f);

  // The instruction set of the batch loops: best_vector_isa() unless set (tests set
  // kBaseline to check that both give the same image). A request the CPU cannot honour
  // falls back to kBaseline.
  VectorIsa isa() const { return isa_; }
  void set_isa(VectorIsa isa) { isa_ = isa == VectorIsa::kAvx2 ? best_vector_isa() : isa; }

  const DrawStats& stats() const { return stats_; }
  void reset_stats() { stats_ = {}; }

 private:
  struct Scratch;
  ThreadPool& pool_;
  Scratch* scratch_;
  DrawStats stats_;
  VectorIsa isa_ = best_vector_isa();
};

// Box-filters an N x N supersampled target (width and height multiples of `factor`) down to
// one sample per pixel: the ordered-grid anti-aliasing resolve. Averages colour in linear
// space (samples summed row by row, then divided by N^2); the resolved depth is the nearest
// (smallest) sample's. Throws std::logic_error when the sizes are not multiples of factor.
Framebuffer resolve_box(const Framebuffer& supersampled, int factor);

}  // namespace glint::raster
