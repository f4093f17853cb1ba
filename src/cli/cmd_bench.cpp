// glint bench -- per-stage median milliseconds per frame, as JSON on stdout.
#include <chrono>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/memory_budget.h"
#include "glint/core/parallel.h"
#include "glint/core/stopwatch.h"
#include "glint/render/memory_estimate.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

namespace glint::cli {
namespace {

const CommandSpec kSpec{
    "bench",
    "SCENE [options]",
    "Render frames of a scene and print per-stage median milliseconds per frame as JSON.\n"
    "Loading and one-time preprocessing are reported apart from the frame.",
    1,
    1,
    {
        {"--frames", "N",
         "frames to time (default 20), after untimed warm-up frames (see --warmup-ms)"},
        {"--warmup-ms", "MS",
         "untimed warm-up before the timed frames, at least 2 frames (default 750)"},
        {"--threads", "N",
         "worker threads, fixed (default: one a core, and up to 2 more while other processes "
         "keep cores busy; threads_mean in the output says how many the runs used)"},
        {"--pool-timing", "",
         "also time the thread pool's runs: pool_wall_ms, their wall time a frame, and "
         "pool_tail_ms, the part of it after the first thread found no work left (the pool's "
         "probe: two clock reads a chunk and a few a run)"},
        {"--size", "WxH", "override the scene's image size"},
        {"--isa", "auto|sse2",
         "the per-fragment kernels' instruction set: the best the CPU has (default; AVX2 where "
         "present) or the SSE2 baseline (the same image either way)"},
        {"--max-memory", "BYTES",
         "refuse a run needing more (512M, 8G; default 3/4 of the machine's memory)"},
    }};

int run(const Args& args) {
  const scene::Scene scene = scene::load_scene(
      args.positional()[0], json_limits(scene::scene_json_limits(), memory_budget(args, "bench")));
  const int frames = args.get_int("--frames", 20, 1, 100000);
  const int threads = args.get_int("--threads", 0, 1, 256);
  render::FrameRequest request;
  if (auto size = args.get("--size"))
    std::tie(request.width, request.height) = parse_size("--size", *size);
  ThreadPool pool(threads);
  warn_thread_shortfall(pool, "bench");
  require_within_budget(
      "bench",
      estimate_render_memory(request.width > 0 ? request.width : scene.image.width,
                             request.height > 0 ? request.height : scene.image.height,
                             scene.image.samples, {}, pool.max_size(),  // bench draws no AOV
                             render::estimate_scene_memory(scene, pool.max_size())),
      memory_budget(args, "bench"));
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);

  render::FrameRenderer renderer(scene, prepared, pool);
  const std::string isa = args.get("--isa").value_or("auto");
  if (isa != "auto" && isa != "sse2")
    throw UsageError("glint bench: --isa takes 'auto' or 'sse2', got '" + isa + "'");
  if (isa == "sse2") renderer.set_isa(VectorIsa::kBaseline);
  std::vector<double> total, draw, base, aov, resolve, vertex, setup, raster, points, halfway,
      search, projectors, highlight, regions, visited, base_fragments, base_triangles,
      highlight_fragments, highlight_triangles;
  // Untimed warm-up: at least 2 frames and --warmup-ms of them (frame 0). A process that starts
  // in milliseconds reaches its first frames on a CPU that has not been busy: on this 2-core
  // VM the frames of the first ~0.5 s ran 2-2.5x slower than the steady state (table_knot,
  // 512 x 512, 2 threads: a median of 3.3 ms over 50 frames after 2 warm-up frames against
  // 1.45 ms over 400), whatever the code; half a second of library start-up (OpenImageIO,
  // before issue 17) used to hide it. The timed frames are the steady state.
  const double warmup_ms = args.get_int("--warmup-ms", 750, 0, 60000);
  request.frame = 0;
  const Stopwatch warm_up;
  for (int w = 0; w < 2 || (warm_up.ms() < warmup_ms && w < 1000000); ++w) renderer.render(request);
  // --pool-timing: the pool's probe on every timed frame, its runs' times summed frame by frame
  // (between frames, outside the frame's own timing); the lists sized first from one traced
  // warm-up frame, their pages touched, so that no timed frame's event allocates.
  const bool pool_timing = args.has("--pool-timing");
  PoolTrace trace;
  PoolTrace::Times pool_times;
  if (pool_timing) {
    trace.events.resize(size_t(pool.max_size()));
    pool.set_trace(&trace);
    renderer.render(request);
    pool.set_trace(nullptr);
    size_t per_frame = 0;
    for (const auto& list : trace.events) per_frame += list.size();
    for (auto& list : trace.events) list.resize(2 * per_frame + 4096), list.clear();
  }
  const ThreadPool::Use use_before = pool.use();
  for (int i = 0; i < frames; ++i) {
    request.frame = i % scene.animation.frames;
    if (pool_timing) trace.clear(), pool.set_trace(&trace);
    const render::FrameResult& r = renderer.render(request);
    if (pool_timing) {
      pool.set_trace(nullptr);
      const PoolTrace::Times t = trace.times();
      pool_times.runs += t.runs, pool_times.wall_ns += t.wall_ns, pool_times.tail_ns += t.tail_ns;
    }
    total.push_back(r.times.total);
    draw.push_back(r.times.total - r.times.resolve);
    base.push_back(r.times.base_pass);
    aov.push_back(r.times.aov_passes);
    resolve.push_back(r.times.resolve);
    vertex.push_back(r.stats.vertex_ms);
    setup.push_back(r.stats.setup_ms);
    raster.push_back(r.stats.raster_ms);
    points.push_back(r.times.specular_points);
    halfway.push_back(r.times.halfway);
    search.push_back(r.times.point_search);
    projectors.push_back(r.times.projectors);
    highlight.push_back(r.times.highlight_passes);
    regions.push_back(double(r.projectors.size()));
    visited.push_back(double(r.triangles_visited));
    base_fragments.push_back(double(r.stats.fragments_shaded));
    base_triangles.push_back(double(r.stats.triangles_rasterized));
    highlight_fragments.push_back(double(r.highlight_stats.fragments_shaded));
    highlight_triangles.push_back(double(r.highlight_stats.triangles_rasterized));
  }
  nlohmann::ordered_json j;
  j["scene"] = scene.path.string();
  j["width"] = request.width ? request.width : scene.image.width;
  j["height"] = request.height ? request.height : scene.image.height;
  j["threads"] = pool.size();
  // The adaptive pool's extra threads: the most a run may use, and the mean the timed frames'
  // pooled runs used (threads when none ran pooled).
  j["threads_max"] = pool.max_size();
  {
    const ThreadPool::Use u = pool.use();
    const int64_t runs = u.runs - use_before.runs;
    j["threads_mean"] = runs > 0 ? double(u.participants - use_before.participants) / double(runs)
                                 : double(pool.size());
    if (pool_timing) {
      j["pool_wall_ms"] = pool_times.wall_ns / 1e6 / frames;
      j["pool_tail_ms"] = pool_times.tail_ns / 1e6 / frames;
    }
  }
  j["vector_isa"] = renderer.isa() == VectorIsa::kAvx2 ? "avx2" : "sse2";
  j["frames"] = frames;
  j["triangles"] = prepared.mesh.triangle_count();
  j["vertices"] = prepared.mesh.vertex_count();
  j["load_ms"] = prepared.load_ms;
  j["preprocess_ms"] = prepared.preprocess_ms;
  if (prepared.highlights) {
    const auto& h = *prepared.highlights;
    j["preprocess_stages_ms"] = {{"adjacency", h.adjacency_ms},
                                 {"search_clusters", h.clusters_ms},
                                 {"curvature", h.curvature_ms},
                                 {"texture", h.texture_ms}};
  }
  j["frame_ms"] = median(total);
  // The frame without its last stage, resolve (the image's NaN/Inf check; each tile's copy or
  // resolve into the image is drawn with the tiles): what a GPU's "draw" is (clear, passes,
  // resolve, finish), its read-back not included.
  j["draw_ms"] = median(draw);
  // Base-pass raster stages (vertex, setup, raster_and_shade) add up to base_pass; the
  // highlight stages run only for scenes with highlights; halfway_per_vertex and point_search
  // are the two parts of specular_points. "tiled_passes": every frame is drawn tile by tile
  // (render/render_frame.h, FrameTimes): base_pass holds the base and highlight passes and
  // each tile's copy or resolve into the image; highlight_passes is then 0.
  j["tiled_passes"] = true;
  j["stages_ms"] = {{"vertex", median(vertex)},
                    {"setup", median(setup)},
                    {"raster_and_shade", median(raster)},
                    {"base_pass", median(base)},
                    {"specular_points", median(points)},
                    {"halfway_per_vertex", median(halfway)},
                    {"point_search", median(search)},
                    {"projectors_and_walk", median(projectors)},
                    {"highlight_passes", median(highlight)},
                    {"aov_passes", median(aov)},
                    {"resolve", median(resolve)}};
  j["highlight_regions"] = median(regions);
  j["triangles_visited"] = median(visited);
  // Per pass: triangles that reached the rasterizer (after culling and clipping) and
  // fragments that passed the early depth test and were shaded.
  j["counts"] = {{"base_triangles_rasterized", median(base_triangles)},
                 {"base_fragments_shaded", median(base_fragments)},
                 {"highlight_triangles_rasterized", median(highlight_triangles)},
                 {"highlight_fragments_shaded", median(highlight_fragments)}};
  j["fps"] = median(total) > 0 ? 1000.0 / median(total) : 0.0;
  std::cout << j.dump(2) << "\n";
  return 0;
}

}  // namespace
const Command kBenchCommand{&kSpec, run};
}  // namespace glint::cli
