// Renderer::draw and draw_tiles: the stages in order -- vertex shading, setup, binning, tiles --
// and resolve_box.
#include <algorithm>
#include <chrono>
#include <limits>
#include <string>

#include "glint/core/error.h"
#include "glint/raster/pipeline.h"
#include "raster/setup.h"
#include "raster/tile.h"

namespace glint::raster {

// Fixed chunk sizes (they fix which work goes together, never which thread does it).
namespace {
constexpr int64_t kVertexChunk = 256;
constexpr int64_t kSetupChunk = 256;

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

// Memory reused across draws: it only grows, so steady-state draws allocate nothing. One per
// draw call of a draw_tiles sequence (draw uses the first).
struct CallScratch {
  std::vector<glm::vec4> clip;  // [vertex_count] vertex shader output positions
  std::vector<float> varyings;  // [vertex_count * kMaxVaryings]
  detail::PostVertices post;    // [vertex_count] window data
  std::vector<detail::SetupChunk> chunks;
  std::vector<detail::Bin> bins;        // [tiles]
  std::vector<int64_t> tile_fragments;  // [tiles]
  VaryingLayout layout;
  detail::TileJob job;
};

struct Renderer::Scratch {
  std::vector<CallScratch> calls;
  std::vector<DrawStats> stats;  // draw_tiles: per call
};

VectorIsa best_vector_isa() {
#if defined(GLINT_HAVE_AVX2_PATH)
  if (__builtin_cpu_supports("avx2")) return VectorIsa::kAvx2;
#endif
  return VectorIsa::kBaseline;
}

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
  for (int32_t i = 0; i < call.triangle_count; ++i)
    for (int32_t v : call.triangles[i])
      if (v < 0 || v >= call.vertex_count)
        throw std::out_of_range("glint::raster::Renderer::draw: triangle " + std::to_string(i) +
                                " has vertex index " + std::to_string(v) + " out of range");
}

// Vertex stage, setup and binning of one call for a W x H target, into s; s.job is then
// ready for render_tile but for its pixels.
void prepare_call(ThreadPool& pool, const DrawCall& call, int W, int H, VectorIsa isa,
                  CallScratch& s, DrawStats& stats) {
  const GuardBand guard = guard_band(W, H);
  ++stats.draws;
  stats.triangles_in += call.triangle_count;
  s.layout = call.vertex_shader->varyings();

  // Vertex stage, then each vertex's outcode and window position.
  auto t0 = std::chrono::steady_clock::now();
  const size_t nv = size_t(call.vertex_count);
  if (s.clip.size() < nv) s.clip.resize(nv);
  if (s.varyings.size() < nv * kMaxVaryings) s.varyings.resize(nv * kMaxVaryings);
  if (s.post.X.size() < nv) s.post.resize(nv);
  parallel_for(pool, call.vertex_count, kVertexChunk, [&](int64_t begin, int64_t end) {
    call.vertex_shader->shade_vertices(int32_t(begin), int32_t(end), s.clip.data() + begin,
                                       s.varyings.data() + begin * kMaxVaryings);
    for (int64_t v = begin; v < end; ++v) {
      const uint8_t code = detail::outcode(s.clip[v], guard);
      s.post.outcode[v] = code;
      if (code == 0)
        detail::to_window(s.clip[v], W, H, s.post.X[v], s.post.Y[v], s.post.z[v], s.post.inv_w[v]);
    }
  });
  stats.vertex_ms += ms_since(t0);

  // Setup, one fixed chunk of triangles per task.
  t0 = std::chrono::steady_clock::now();
  const int chunk_count = int((call.triangle_count + kSetupChunk - 1) / kSetupChunk);
  if (int(s.chunks.size()) < chunk_count) s.chunks.resize(chunk_count);
  detail::SetupContext ctx;
  ctx.width = W, ctx.height = H, ctx.guard = guard, ctx.state = call.state;
  ctx.layout = s.layout;
  ctx.clip = s.clip.data(), ctx.varyings = s.varyings.data(), ctx.post = &s.post;
  pool.run(chunk_count, [&](int64_t c) {
    const int32_t begin = int32_t(c * kSetupChunk);
    const int32_t end = int32_t(std::min<int64_t>(call.triangle_count, begin + kSetupChunk));
    detail::setup_triangles(ctx, call.triangles, begin, end, s.chunks[c]);
  });
  for (int c = 0; c < chunk_count; ++c) {
    stats.triangles_culled += s.chunks[c].culled;
    stats.triangles_clipped += s.chunks[c].clipped;
    stats.triangles_rasterized += int64_t(s.chunks[c].triangles.size());
  }
  stats.setup_ms += ms_since(t0);

  // Binning in submission order (counted with the tiles, in raster_ms).
  t0 = std::chrono::steady_clock::now();
  const int tiles_x = (W + kTileSize - 1) / kTileSize, tiles_y = (H + kTileSize - 1) / kTileSize;
  detail::bin_triangles(s.chunks, chunk_count, tiles_x, tiles_y, s.bins);
  s.tile_fragments.assign(size_t(tiles_x) * tiles_y, 0);
  s.job = {};
  s.job.layout = &s.layout, s.job.shader = call.pixel_shader, s.job.state = call.state;
  s.job.width = W, s.job.height = H;
  s.job.soa = call.pixel_shader->varying_storage() == VaryingStorage::kSoA;
  s.job.clear_first = call.clear_first;
  s.job.isa = isa;
  stats.raster_ms += ms_since(t0);
}

}  // namespace

void Renderer::draw(const DrawCall& call, Framebuffer& target) {
  const int W = target.width, H = target.height;
  check_call(call, W, H);
  GLINT_CHECK(target.color.size() == size_t(W) * H && target.depth.size() == target.color.size());
  if (scratch_->calls.empty()) scratch_->calls.resize(1);
  CallScratch& s = scratch_->calls[0];
  prepare_call(pool_, call, W, H, isa_, s, stats_);

  // Every tile whole by one thread, in place in the target.
  const auto t0 = std::chrono::steady_clock::now();
  const int tiles_x = (W + kTileSize - 1) / kTileSize, tiles_y = (H + kTileSize - 1) / kTileSize;
  pool_.run(int64_t(tiles_x) * tiles_y, [&](int64_t tile) {
    if (s.bins[tile].empty() && !call.clear_first) return;
    detail::TileJob job = s.job;
    job.pixels = {target.color.data(), target.depth.data(), size_t(W), 0, 0};
    s.tile_fragments[tile] =
        detail::render_tile(job, int(tile % tiles_x), int(tile / tiles_x), s.bins[tile]);
  });
  for (int64_t f : s.tile_fragments) stats_.fragments_shaded += f;
  stats_.raster_ms += ms_since(t0);
}

void Renderer::draw_tiles(const DrawCall* calls, int call_count, int width, int height,
                          const TileSink& sink, DrawStats* call_stats) {
  GLINT_CHECK(call_count >= 1 && calls[0].clear_first != nullptr);
  for (int c = 0; c < call_count; ++c) check_call(calls[c], width, height);
  Scratch& sc = *scratch_;
  if (int(sc.calls.size()) < call_count) sc.calls.resize(size_t(call_count));
  std::vector<DrawStats>& stats = sc.stats;
  stats.assign(size_t(call_count), DrawStats{});
  for (int c = 0; c < call_count; ++c)
    prepare_call(pool_, calls[c], width, height, isa_, sc.calls[size_t(c)], stats[size_t(c)]);

  // Every tile whole by one thread, every call in turn, in a tile-sized buffer on that
  // thread's stack (the same memory tile after tile: it stays in the core's cache), then to
  // the sink. A tile that no call's triangle reaches holds only the clear: it goes to the
  // sink as such, neither cleared nor drawn.
  const auto t0 = std::chrono::steady_clock::now();
  const int tiles_x = (width + kTileSize - 1) / kTileSize;
  const int tiles_y = (height + kTileSize - 1) / kTileSize;
  pool_.run(int64_t(tiles_x) * tiles_y, [&](int64_t tile) {
    const int tx = int(tile % tiles_x), ty = int(tile / tiles_x);
    const int32_t x0 = tx * kTileSize, y0 = ty * kTileSize;
    TileView view;
    view.x0 = x0, view.y0 = y0;
    view.x1 = std::min(x0 + kTileSize, width), view.y1 = std::min(y0 + kTileSize, height);
    bool drawn = false;
    for (int c = 0; c < call_count; ++c) drawn = drawn || !sc.calls[size_t(c)].bins[tile].empty();
    if (!drawn) {
      view.uniform = calls[0].clear_first;
      sink.tile_done(view);
      return;
    }
    alignas(64) glm::vec4 color[kTileSize * kTileSize];
    alignas(64) float depth[kTileSize * kTileSize];
    for (int c = 0; c < call_count; ++c) {
      CallScratch& s = sc.calls[size_t(c)];
      if (s.bins[tile].empty() && c > 0) continue;
      detail::TileJob job = s.job;
      job.pixels = {color, depth, size_t(kTileSize), x0, y0};
      s.tile_fragments[tile] = detail::render_tile(job, tx, ty, s.bins[tile]);
    }
    view.color = color, view.depth = depth, view.stride = size_t(kTileSize);
    sink.tile_done(view);
  });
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
