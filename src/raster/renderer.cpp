// Renderer::draw and draw_tiles: the stages in order -- vertex shading, setup, binning, then
// every tile's program (run_tile_program: the one road of both) -- and resolve_box.
#include "glint/raster/renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <limits>
#include <memory>
#include <thread>
#include <vector>

#include <glm/common.hpp>

#include "glint/core/error.h"
#include "glint/core/scratch_pool.h"
#include "glint/core/stopwatch.h"
#include "raster/setup.h"
#include "raster/tile.h"

namespace glint::raster {

// Fixed chunk sizes (they fix which work goes together, never which thread does it).
namespace {
constexpr int64_t kVertexChunk = 256;
constexpr int64_t kSetupChunk = 256;
// A draw's setup chunks run (and are binned) in at most this many groups of consecutive
// chunks: enough tasks to balance two to a few threads, few enough that a tile's walk over
// the groups' bins stays short.
constexpr int64_t kMaxBinGroups = 64;
// The most vertex chunks (of the calls that are not late) a fused vertex-and-setup run takes
// (VertexStageBeside::fuse_setup): the small draws, whose frame the runs' fixed costs and
// the data crossing between threads make up.
constexpr int64_t kMaxFusedVertexChunks = 32;

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}
}  // namespace

// Memory reused across draws: it only grows, so steady-state draws allocate nothing. One per
// draw call of a draw_tiles sequence (draw uses the first).
struct CallScratch {
  std::vector<glm::vec4> clip;  // [vertex_count] vertex shader output positions
  std::vector<float> varyings;  // [vertex_count * layout.count]: VertexShader's packed rows
  detail::PostVertices post;    // [vertex_count] window data
  std::vector<detail::SetupChunk> chunks;
  std::vector<detail::BinGroup> groups;  // [bin_groups]: groups of chunks_per_group chunks
  std::vector<int64_t> tile_fragments;   // [tiles]
  VaryingLayout layout;
  detail::TileJob job;
  // prepare_calls: this call's first chunk in the shared vertex run and first group in the
  // shared setup run, its number of setup chunks and groups, and its setup context.
  int64_t first_vertex_chunk = 0, first_group = 0, setup_chunks = 0;
  std::vector<int> group_order;  // calls[0]'s: the setup run's calls in run order
  int64_t bin_groups = 0, chunks_per_group = 1;
  detail::SetupContext setup;
};

// A tile group's targets (draw_tiles with group > 1): colour target k at color[k * n], depth,
// n = edge * edge pixels; they only grow.
struct GroupBuffers {
  std::vector<glm::vec4> color;
  std::vector<float> depth;
};

struct Renderer::Scratch {
  std::vector<CallScratch> calls;
  ScratchPool<GroupBuffers> groups;          // draw_tiles' tile groups: at most one per thread
  std::vector<DrawStats> stats;              // draw_tiles: per call
  std::vector<TileCommand> default_program;  // draw_tiles without a program: each call in turn
  std::vector<int64_t> tile_cost;            // draw_tiles: per tile (order_tiles)
  std::vector<int32_t> tile_order;           // draw_tiles: chunk -> tile (order_tiles)
};

Renderer::Renderer(ThreadPool& pool) : pool_(pool), scratch_(new Scratch) {}
Renderer::~Renderer() { delete scratch_; }

namespace {

// The checks of Renderer::draw on a call and a W x H target.
void check_call(const DrawCall& call, int W, int H) {
  GLINT_CHECK(call.vertex_shader != nullptr && call.pixel_shader != nullptr);
  GLINT_CHECK(call.vertex_count >= 0 && call.triangle_count >= 0);
  GLINT_CHECK(call.triangle_count == 0 || call.triangles != nullptr);
  GLINT_CHECK(W > 0 && H > 0 && W <= kMaxTargetSize && H <= kMaxTargetSize);
  const VaryingLayout layout = call.vertex_shader->varyings();
  GLINT_CHECK(layout.count >= 0 && layout.count <= kMaxVaryings);
  // Each triangle's vertex indices are checked by setup, on the pool (setup_triangles).
}

// Vertex stage, setup and binning of calls[0 .. n) for a W x H target, into s[0 .. n); each
// s[c].job is then ready for render_tile but for its pixels. Every call's vertices go in one
// pool run, and every call's setup in the next, in groups of consecutive setup chunks, each
// group binned by the task that set it up: a second call adds no join of its own, and no
// stage of a draw runs on one thread alone. Chunks and groups are fixed per call (by its
// triangle count): the same work goes together whatever the other calls and the pool. The
// shared runs' times go to stats[0]. beside.task is the vertex run's task 0, followed there by
// the late calls' vertex stages (VertexStageBeside); a late call joins the others from setup on.
void prepare_calls(ThreadPool& pool, const DrawCall* calls, int n, int W, int H, VectorIsa isa,
                   CallScratch* s, DrawStats* stats, const VertexStageBeside& beside) {
  const GuardBand guard = guard_band(W, H);
  const int tiles_x = (W + kTileSize - 1) / kTileSize, tiles_y = (H + kTileSize - 1) / kTileSize;
  auto late = [&](int c) {
    return std::find(beside.late.begin(), beside.late.end(), c) != beside.late.end();
  };
  // Call c's scratch, chunk counts and setup context, from the call as it is now.
  auto size_call = [&](int c) {
    CallScratch& sc = s[c];
    sc.layout = calls[c].vertex_shader->varyings();
    const size_t nv = size_t(calls[c].vertex_count);
    if (sc.clip.size() < nv) sc.clip.resize(nv);
    const size_t nvar = size_t(sc.layout.count);
    if (sc.varyings.size() < nv * nvar) sc.varyings.resize(nv * nvar);
    if (sc.post.X.size() < nv) sc.post.resize(nv);
    sc.setup_chunks = (calls[c].triangle_count + kSetupChunk - 1) / kSetupChunk;
    if (int64_t(sc.chunks.size()) < sc.setup_chunks) sc.chunks.resize(size_t(sc.setup_chunks));
    sc.chunks_per_group =
        std::max<int64_t>(1, (sc.setup_chunks + kMaxBinGroups - 1) / kMaxBinGroups);
    sc.bin_groups = (sc.setup_chunks + sc.chunks_per_group - 1) / sc.chunks_per_group;
    if (int64_t(sc.groups.size()) < sc.bin_groups) sc.groups.resize(size_t(sc.bin_groups));
    detail::SetupContext& x = sc.setup;
    x.width = W, x.height = H, x.guard = guard, x.state = calls[c].state;
    x.layout = sc.layout;
    x.vertex_count = calls[c].vertex_count;
    x.clip = sc.clip.data(), x.varyings = sc.varyings.data(), x.post = &sc.post;
  };
  // Vertices [begin, end) of call c: the vertex shader, then their outcodes and window positions.
  auto shade = [&](int c, int64_t begin, int64_t end) {
    CallScratch& sc = s[c];
    calls[c].vertex_shader->shade_vertices(int32_t(begin), int32_t(end), sc.clip.data() + begin,
                                           sc.varyings.data() + begin * sc.layout.count);
    detail::window_vertices(sc.clip.data(), begin, end, guard, W, H, sc.post, isa);
  };
  int64_t vertex_chunks = 0;  // of the calls that are not late
  for (int c = 0; c < n; ++c) {
    CallScratch& sc = s[c];
    if (late(c)) {
      sc.first_vertex_chunk = std::numeric_limits<int64_t>::max();  // no chunk of the run
      continue;
    }
    size_call(c);
    sc.first_vertex_chunk = vertex_chunks;
    vertex_chunks += (calls[c].vertex_count + kVertexChunk - 1) / kVertexChunk;
  }
  // The call that holds chunk g of a shared run (the last whose first chunk is <= g).
  auto call_of = [&](int64_t g, int64_t CallScratch::*first) {
    int c = n - 1;
    while (c > 0 && s[c].*first > g) --c;
    return c;
  };

  // Setup and binning of group j of call c's setup chunks. Setup checks each triangle's
  // vertex indices before it reads them (the pool rethrows the lowest task's error, and a
  // group's chunks run in order, so the message names the draw's first bad triangle; of
  // several bad draws, the first in the run's order).
  auto setup_group = [&](int c, int64_t j) {
    CallScratch& sc = s[c];
    const int64_t k0 = j * sc.chunks_per_group;
    const int64_t k1 = std::min(sc.setup_chunks, k0 + sc.chunks_per_group);
    const int32_t count = calls[c].triangle_count;
    for (int64_t k = k0; k < k1; ++k) {
      const int32_t begin = int32_t(k * kSetupChunk);
      const int32_t end = int32_t(std::min<int64_t>(count, begin + kSetupChunk));
      detail::setup_triangles(sc.setup, calls[c].triangles, begin, end, sc.chunks[size_t(k)]);
    }
    detail::bin_group(sc.chunks.data() + k0, int(k1 - k0), tiles_x, tiles_y, sc.groups[size_t(j)]);
  };
  // Vertex chunk g of the shared vertex run (of the calls that are not late).
  auto shade_chunk = [&](int64_t g) {
    const int c = call_of(g, &CallScratch::first_vertex_chunk);
    const int64_t begin = (g - s[c].first_vertex_chunk) * kVertexChunk;
    shade(c, begin, std::min<int64_t>(calls[c].vertex_count, begin + kVertexChunk));
  };
  // The late calls, after the task: their vertex stages, in late's order.
  auto late_vertices = [&] {
    for (const int32_t c : beside.late) {
      check_call(calls[c], W, H);
      size_call(c);
      for (int64_t begin = 0; begin < calls[c].vertex_count; begin += kVertexChunk)
        shade(c, begin, std::min<int64_t>(calls[c].vertex_count, begin + kVertexChunk));
    }
  };
  std::vector<int>& group_order = s[0].group_order;  // run position -> call
  // The call of a shared setup run's group g (the last in run order whose first group is <= g).
  auto group_call = [&](int64_t g) {
    int k = int(group_order.size()) - 1;
    while (k > 0 && s[group_order[size_t(k)]].first_group > g) --k;
    return group_order[size_t(k)];
  };

  const int64_t side = beside.task ? 1 : 0;
  auto t0 = std::chrono::steady_clock::now();
  if (beside.fuse_setup && side && pool.max_size() > 1 && vertex_chunks <= kMaxFusedVertexChunks) {
    // One run for both stages (VertexStageBeside::fuse_setup): task 0 is the caller's task,
    // then the late calls' vertex stages and their setup groups; tasks 1.. are the other calls'
    // setup groups, each of which first shades whatever vertex chunks are still unclaimed
    // (claimed one at a time from a shared counter) and then waits until every one is done.
    // So while the caller runs its task, the worker shades the vertices and sets up the
    // triangles that read them, from its own caches; the caller takes what setup groups are
    // left once its task is done. No wait can deadlock: a waiter waits only for chunks already
    // claimed, and a vertex chunk waits for nothing. Which thread shades or sets up what never
    // changes a result (each writes only its own outputs).
    group_order.clear();
    for (int c = 0; c < n; ++c)
      if (!late(c)) group_order.push_back(c);
    int64_t bin_groups = 0;
    for (const int c : group_order) {
      s[c].first_group = bin_groups;
      bin_groups += s[c].bin_groups;
    }
    std::atomic<int64_t> next_vertex{0}, vertices_done{0};
    std::atomic<int64_t> vertices_end_ns{0};
    std::exception_ptr vertex_error[kMaxFusedVertexChunks];
    auto ensure_vertices = [&] {
      for (int64_t g; (g = next_vertex.fetch_add(1, std::memory_order_relaxed)) < vertex_chunks;) {
        try {
          shade_chunk(g);
        } catch (...) {  // counted done all the same, so that no waiter waits for it
          vertex_error[g] = std::current_exception();
        }
        if (vertices_done.fetch_add(1, std::memory_order_acq_rel) + 1 == vertex_chunks)
          vertices_end_ns.store(std::chrono::steady_clock::now().time_since_epoch().count(),
                                std::memory_order_relaxed);
      }
      for (int spins = 0; vertices_done.load(std::memory_order_acquire) < vertex_chunks; ++spins)
        spins < 4096 ? cpu_relax() : std::this_thread::yield();
    };
    pool.run(1 + bin_groups, [&](int64_t k) {
      if (k == 0) {
        beside.task();
        late_vertices();
        for (const int32_t c : beside.late)
          for (int64_t j = 0; j < s[c].bin_groups; ++j) setup_group(c, j);
        return;
      }
      ensure_vertices();
      const int c = group_call(k - 1);
      setup_group(c, k - 1 - s[c].first_group);
    });
    // A vertex chunk's error (none of glint's vertex shaders throws), the lowest, once no
    // task's error was rethrown above.
    for (int64_t g = 0; g < vertex_chunks; ++g)
      if (vertex_error[g]) std::rethrow_exception(vertex_error[g]);
    // The vertex stage's time up to its last chunk's end (the caller's task may end later).
    const auto t_vertices = std::chrono::steady_clock::time_point(
        std::chrono::steady_clock::duration(vertices_end_ns.load(std::memory_order_relaxed)));
    const auto t1 = std::chrono::steady_clock::now();
    const auto split = vertex_chunks > 0 ? std::clamp(t_vertices, t0, t1) : t0;
    stats[0].vertex_ms += std::chrono::duration<double, std::milli>(split - t0).count();
    stats[0].setup_ms += std::chrono::duration<double, std::milli>(t1 - split).count();
  } else {
    // Vertex stage, then each vertex's outcode and window position; beside it, the caller's
    // task and then the late calls' vertices, in chunks of the same size.
    pool.run(side + vertex_chunks, [&](int64_t g) {
      if (g < side) {
        beside.task();
        late_vertices();
        return;
      }
      shade_chunk(g - side);
    });
    stats[0].vertex_ms += ms_since(t0);
    // The setup run's groups: the late calls' first, then the others', each call's in order.
    // The late calls' vertices were shaded beside, by the vertex run's chunk 0, which the
    // caller runs (the front of its block); the setup run's front is the caller's too, so
    // their setup reads vertices in its own caches. Last, as they were, the worker set up the
    // highlight draw from the caller's vertices: 10 us against the base groups' 3 (the 128 x
    // 128 sphere at 2 threads; its frame 0.936 of that, session 27).
    group_order.clear();
    for (int c = 0; c < n; ++c)
      if (late(c)) group_order.push_back(c);
    for (int c = 0; c < n; ++c)
      if (!late(c)) group_order.push_back(c);
    int64_t bin_groups = 0;  // of all calls
    for (const int c : group_order) {
      s[c].first_group = bin_groups;
      bin_groups += s[c].bin_groups;
    }
    // Setup and binning, one group of one call's setup chunks per task.
    t0 = std::chrono::steady_clock::now();
    pool.run(bin_groups, [&](int64_t g) {
      const int c = group_call(g);
      setup_group(c, g - s[c].first_group);
    });
    stats[0].setup_ms += ms_since(t0);
  }
  // (The late calls' triangle counts are the task's, so counted once it has run.)
  for (int c = 0; c < n; ++c) {
    ++stats[c].draws;
    stats[c].triangles_in += calls[c].triangle_count;
    for (int64_t k = 0; k < s[c].setup_chunks; ++k) {
      const detail::SetupChunk& chunk = s[c].chunks[size_t(k)];
      stats[c].triangles_culled += chunk.culled;
      stats[c].triangles_clipped += chunk.clipped;
      stats[c].triangles_rasterized += int64_t(chunk.triangles.size());
    }
  }

  t0 = std::chrono::steady_clock::now();
  for (int c = 0; c < n; ++c) {
    CallScratch& sc = s[c];
    sc.tile_fragments.assign(size_t(tiles_x) * tiles_y, 0);
    sc.job = detail::make_tile_job(calls[c], sc.layout, W, H, isa);
  }
  stats[0].raster_ms += ms_since(t0);
}

}  // namespace

namespace {

// Where a tile's targets live: colour target k at color[k], every target sharing `depth`;
// the whole target (origin 0, stride its width) or tile-sized buffers (origin the tile's
// top-left pixel, stride kTileSize).
struct TileTargets {
  glm::vec4* color[kMaxTileTargets] = {};
  float* depth = nullptr;
  size_t stride = 0;
  int32_t x0 = 0, y0 = 0;
};

// Runs `program` on tile (tile_x, tile_y) of a W x H target: the one road of draw and
// draw_tiles. A draw whose bin is empty and that clears nothing is skipped (it would change
// no pixel of the tile).
void run_tile_program(const DrawCall* calls, CallScratch* s, const TileCommand* program,
                      int command_count, int tile_x, int tile_y, int W, int H,
                      const TileTargets& t) {
  const int64_t tile = int64_t(tile_y) * ((W + kTileSize - 1) / kTileSize) + tile_x;
  const int32_t x0 = tile_x * kTileSize, y0 = tile_y * kTileSize;
  const int32_t x1 = std::min(x0 + kTileSize, W), y1 = std::min(y0 + kTileSize, H);
  auto row = [&](int32_t target, int32_t y) {
    return t.color[target] + size_t(y - t.y0) * t.stride + size_t(x0 - t.x0);
  };
  for (int k = 0; k < command_count; ++k) {
    const TileCommand& cmd = program[k];
    switch (cmd.op) {
      case TileCommand::Op::kDraw: {
        CallScratch& sc = s[cmd.call];
        const detail::TileBin bin{sc.groups.data(), int(sc.bin_groups), size_t(tile)};
        if (bin.empty() && !calls[cmd.call].clear_first) break;
        detail::TileJob job = sc.job;
        job.pixels = {t.color[cmd.target], t.depth, t.stride, t.x0, t.y0};
        sc.tile_fragments[size_t(tile)] += detail::render_tile(job, tile_x, tile_y, bin);
        break;
      }
      case TileCommand::Op::kClear:
        for (int32_t y = y0; y < y1; ++y) std::fill_n(row(cmd.target, y), x1 - x0, cmd.color);
        break;
      case TileCommand::Op::kMax:
        for (int32_t y = y0; y < y1; ++y) {
          glm::vec4* dst = row(cmd.target, y);
          const glm::vec4* src = row(cmd.source, y);
          for (int32_t x = 0; x < x1 - x0; ++x) dst[x] = glm::max(dst[x], src[x]);
        }
        break;
    }
  }
}

// draw_tiles' tile: `program` in tile-sized buffers for targets [0, kTargets) on this
// thread's stack (the same memory tile after tile: it stays in the core's cache), then to
// the sink. kTargets is 1 or kMaxTileTargets, so that a one-target frame's stack holds one.
template <int kTargets>
void draw_tile_buffers(const DrawCall* calls, CallScratch* s, const TileCommand* program,
                       int command_count, int target_count, int tile_x, int tile_y, int W, int H,
                       TileView& view, const TileSink& sink) {
  alignas(64) glm::vec4 color[kTargets][kTileSize * kTileSize];
  alignas(64) float depth[kTileSize * kTileSize];
  TileTargets t;
  for (int k = 0; k < kTargets; ++k) t.color[k] = color[k];
  t.depth = depth, t.stride = size_t(kTileSize), t.x0 = view.x0, t.y0 = view.y0;
  run_tile_program(calls, s, program, command_count, tile_x, tile_y, W, H, t);
  view.color = color[0], view.depth = depth, view.stride = size_t(kTileSize);
  view.target_count = target_count;
  for (int k = 0; k < target_count; ++k) view.targets[k] = color[k];
  sink.tile_done(view);
}

// The tiles' order in the pool's run (order[chunk] = tile), from each tile's cost. The pool
// hands each of its n participants a contiguous block of chunks, run from the front, and a
// participant that runs dry takes the others' chunks from their backs; the run ends when its
// last tile does. Each block keeps its tiles in row order -- whole rows of tiles, so that a
// thread keeps its part of the image, and (where the mesh's order follows the screen, as
// setup's blocks of groups do the mesh's) the tiles whose triangles it set up -- but runs them
// heaviest first: what is left at a block's back for a thief is its lightest tiles (in row
// order the 512 x 512 sphere's tile run at 2 threads ended 34 us of 458 after the worker ran
// dry, taking the heavy centre rows from its back one at a time). The order is a function of
// the costs alone (ties by tile index), and each tile's output is its own: any order gives
// the same bits. Not dealt by cost where there are few tiles a participant (4a4f0b9 to
// 481edae): the 128 x 128 sphere's 4 tiles at 2 threads went to the threads crosswise (the
// caller tiles 1 and 2), so that each thread read the records the other set up, wrote rows of
// the image the other wrote, and the frame took 0.184 ms against 0.142 in row blocks (session
// 27, docs/performance.md), the balance it bought (a tail of 9-12 us against 21-28 us) being
// the smaller part.
void order_tiles(const std::vector<int64_t>& cost, int n, std::vector<int32_t>& order) {
  const int64_t count = int64_t(cost.size());
  order.resize(size_t(count));
  for (int64_t t = 0; t < count; ++t) order[size_t(t)] = int32_t(t);
  n = int(std::clamp<int64_t>(n, 1, std::max<int64_t>(count, 1)));
  auto heavier = [&](int32_t a, int32_t b) { return cost[size_t(a)] > cost[size_t(b)]; };
  for (int w = 0; w < n; ++w)  // block w is [count w / n, count (w + 1) / n), as run() splits
    std::stable_sort(order.begin() + count * w / n, order.begin() + count * (w + 1) / n, heavier);
}

}  // namespace

void Renderer::draw(const DrawCall& call, Framebuffer& target) {
  const int W = target.width, H = target.height;
  check_call(call, W, H);
  GLINT_CHECK(target.color.size() == size_t(W) * H && target.depth.size() == target.color.size());
  if (scratch_->calls.empty()) scratch_->calls.resize(1);
  CallScratch& s = scratch_->calls[0];
  prepare_calls(pool_, &call, 1, W, H, isa_, &s, &stats_, {});

  // Every tile whole by one thread, in place in the target.
  const auto t0 = std::chrono::steady_clock::now();
  const int tiles_x = (W + kTileSize - 1) / kTileSize, tiles_y = (H + kTileSize - 1) / kTileSize;
  const TileCommand program[1] = {TileCommand::draw(0)};
  TileTargets t;
  t.color[0] = target.color.data(), t.depth = target.depth.data(), t.stride = size_t(W);
  pool_.run(int64_t(tiles_x) * tiles_y, [&](int64_t tile) {
    run_tile_program(&call, &s, program, 1, int(tile % tiles_x), int(tile / tiles_x), W, H, t);
  });
  for (int64_t f : s.tile_fragments) stats_.fragments_shaded += f;
  stats_.raster_ms += ms_since(t0);
}

void Renderer::draw_tiles(const DrawCall* calls, int call_count, int width, int height,
                          const TileSink& sink, DrawStats* call_stats,
                          std::span<const TileCommand> program, int group,
                          const VertexStageBeside& beside) {
  GLINT_CHECK(call_count >= 1 && calls[0].clear_first != nullptr);
  GLINT_CHECK(group >= 1 && group <= kMaxTileGroup);
  GLINT_CHECK(beside.task || beside.late.empty());
  for (size_t k = 0; k < beside.late.size(); ++k) {
    GLINT_CHECK(beside.late[k] > 0 && beside.late[k] < call_count);
    for (size_t j = 0; j < k; ++j) GLINT_CHECK(beside.late[j] != beside.late[k]);
  }
  for (int c = 0; c < call_count; ++c)  // the late calls once the task has completed them
    if (std::find(beside.late.begin(), beside.late.end(), c) == beside.late.end())
      check_call(calls[c], width, height);
  Scratch& sc = *scratch_;
  if (program.empty()) {
    sc.default_program.clear();
    for (int c = 0; c < call_count; ++c) sc.default_program.push_back(TileCommand::draw(c));
    program = sc.default_program;
  }
  int target_count = 1;
  for (const TileCommand& cmd : program) {
    GLINT_CHECK(cmd.target >= 0 && cmd.target < kMaxTileTargets);
    GLINT_CHECK(cmd.op != TileCommand::Op::kDraw || (cmd.call >= 0 && cmd.call < call_count));
    GLINT_CHECK(cmd.op != TileCommand::Op::kMax ||
                (cmd.source >= 0 && cmd.source < kMaxTileTargets));
    target_count = std::max(target_count, cmd.target + 1);
    if (cmd.op == TileCommand::Op::kMax) target_count = std::max(target_count, cmd.source + 1);
  }
  if (int(sc.calls.size()) < call_count) sc.calls.resize(size_t(call_count));
  std::vector<DrawStats>& stats = sc.stats;
  stats.assign(size_t(call_count), DrawStats{});
  prepare_calls(pool_, calls, call_count, width, height, isa_, sc.calls.data(), stats.data(),
                beside);

  // Every tile whole by one thread, its program in tile-sized buffers, then to the sink. A
  // one-target tile that no call's triangle reaches holds only the clear: it goes to the
  // sink as such, neither cleared nor drawn.
  const auto t0 = std::chrono::steady_clock::now();
  const int tiles_x = (width + kTileSize - 1) / kTileSize;
  const int tiles_y = (height + kTileSize - 1) / kTileSize;
  const int command_count = int(program.size());
  // Whether any call's triangles reach tile (tx, ty).
  auto reached = [&](int tx, int ty) {
    const size_t tile = size_t(ty) * size_t(tiles_x) + size_t(tx);
    for (int c = 0; c < call_count; ++c)
      if (!detail::TileBin{sc.calls[size_t(c)].groups.data(), int(sc.calls[size_t(c)].bin_groups),
                           tile}
               .empty())
        return true;
    return false;
  };
  if (group > 1) {
    // Tile groups: every group whole by one thread, its tiles row by row in place in the
    // group's buffers (run_tile_program's road, as draw's into a whole target), then to the
    // sink.
    const int edge = group * kTileSize;
    const int groups_x = (width + edge - 1) / edge, groups_y = (height + edge - 1) / edge;
    pool_.run(int64_t(groups_x) * groups_y, [&](int64_t g) {
      const int gx = int(g % groups_x), gy = int(g / groups_x);
      TileView view;
      view.x0 = gx * edge, view.y0 = gy * edge;
      view.x1 = std::min(view.x0 + edge, width), view.y1 = std::min(view.y0 + edge, height);
      const int tx0 = gx * group, tx1 = std::min(tx0 + group, tiles_x);
      const int ty0 = gy * group, ty1 = std::min(ty0 + group, tiles_y);
      if (target_count == 1) {
        bool drawn = false;
        for (int ty = ty0; ty < ty1 && !drawn; ++ty)
          for (int tx = tx0; tx < tx1 && !drawn; ++tx) drawn = reached(tx, ty);
        if (!drawn) {
          view.uniform = calls[0].clear_first;
          sink.tile_done(view);
          return;
        }
      }
      std::unique_ptr<GroupBuffers> buffers = sc.groups.take();
      const size_t n = size_t(edge) * size_t(edge);
      if (buffers->color.size() < n * size_t(target_count))
        buffers->color.resize(n * size_t(target_count));
      if (buffers->depth.size() < n) buffers->depth.resize(n);
      TileTargets t;
      for (int k = 0; k < target_count; ++k) t.color[k] = buffers->color.data() + size_t(k) * n;
      t.depth = buffers->depth.data(), t.stride = size_t(edge), t.x0 = view.x0, t.y0 = view.y0;
      for (int ty = ty0; ty < ty1; ++ty)
        for (int tx = tx0; tx < tx1; ++tx)
          run_tile_program(calls, sc.calls.data(), program.data(), command_count, tx, ty, width,
                           height, t);
      view.color = t.color[0], view.depth = t.depth, view.stride = t.stride;
      view.target_count = target_count;
      for (int k = 0; k < target_count; ++k) view.targets[k] = t.color[k];
      sink.tile_done(view);
      sc.groups.give_back(std::move(buffers));
    });
  } else {
    // A tile's cost: the triangles binned to it, over every call (one for a tile none reaches:
    // its sink's fill).
    const size_t tiles = size_t(tiles_x) * size_t(tiles_y);
    sc.tile_cost.assign(tiles, 1);
    for (int c = 0; c < call_count; ++c) {
      const CallScratch& cs = sc.calls[size_t(c)];
      for (size_t t = 0; t < tiles; ++t)
        sc.tile_cost[t] += detail::TileBin{cs.groups.data(), int(cs.bin_groups), t}.triangles();
    }
    order_tiles(sc.tile_cost, pool_.size(), sc.tile_order);
    pool_.run(int64_t(tiles), [&](int64_t chunk) {
      const int32_t tile = sc.tile_order[size_t(chunk)];
      const int tx = int(tile % tiles_x), ty = int(tile / tiles_x);
      const int32_t x0 = tx * kTileSize, y0 = ty * kTileSize;
      TileView view;
      view.x0 = x0, view.y0 = y0;
      view.x1 = std::min(x0 + kTileSize, width), view.y1 = std::min(y0 + kTileSize, height);
      if (target_count == 1) {
        if (!reached(tx, ty)) {
          view.uniform = calls[0].clear_first;
          sink.tile_done(view);
          return;
        }
        draw_tile_buffers<1>(calls, sc.calls.data(), program.data(), command_count, 1, tx, ty,
                             width, height, view, sink);
      } else {
        draw_tile_buffers<kMaxTileTargets>(calls, sc.calls.data(), program.data(), command_count,
                                           target_count, tx, ty, width, height, view, sink);
      }
    });
  }
  const double tiles_ms = ms_since(t0);
  for (int c = 0; c < call_count; ++c) {
    DrawStats& st = stats[size_t(c)];
    for (int64_t f : sc.calls[size_t(c)].tile_fragments) st.fragments_shaded += f;
    if (c == 0) st.raster_ms += tiles_ms;  // the tiles run every call at once
    if (call_stats) call_stats[c] = st;
    stats_ += st;
  }
}

void Renderer::clear(Framebuffer& target, glm::vec4 clear_color, float clear_depth) {
  const size_t n = size_t(target.width) * size_t(target.height);
  GLINT_CHECK(target.width >= 0 && target.height >= 0 && target.color.size() == n &&
              target.depth.size() == n);
  constexpr int64_t kClearChunk = 1 << 16;  // pixels per task
  parallel_for(pool_, int64_t(n), kClearChunk, [&](int64_t begin, int64_t end) {
    std::fill(target.color.begin() + begin, target.color.begin() + end, clear_color);
    std::fill(target.depth.begin() + begin, target.depth.begin() + end, clear_depth);
  });
}

Framebuffer resolve_box(const Framebuffer& supersampled, int factor) {
  GLINT_CHECK(factor >= 1 && supersampled.width % factor == 0 && supersampled.height % factor == 0);
  const int w = supersampled.width / factor, h = supersampled.height / factor;
  Framebuffer out(w, h);
  const float n = float(factor * factor);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      // Samples summed row by row, left to right, then divided by N^2 (a fixed order).
      glm::vec4 sum(0.0f);
      float depth = std::numeric_limits<float>::infinity();
      for (int sy = 0; sy < factor; ++sy) {
        for (int sx = 0; sx < factor; ++sx) {
          const size_t p = size_t(y * factor + sy) * supersampled.width + (x * factor + sx);
          sum += supersampled.color[p];
          depth = std::min(depth, supersampled.depth[p]);
        }
      }
      out.color[size_t(y) * w + x] = sum / n;
      out.depth[size_t(y) * w + x] = depth;
    }
  }
  return out;
}

}  // namespace glint::raster
