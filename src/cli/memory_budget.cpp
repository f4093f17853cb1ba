#include "cli/memory_budget.h"

#include <algorithm>
#include <iostream>

#include "glint/core/args.h"

namespace glint::cli {

RenderMemory estimate_render_memory(int width, int height, int samples,
                                    const std::vector<std::string>& aovs, int threads,
                                    const render::SceneMemory& scene) {
  const std::uint64_t pixels = std::uint64_t(width) * std::uint64_t(height);
  auto has = [&](const char* name) {
    return std::find(aovs.begin(), aovs.end(), name) != aovs.end();
  };
  std::uint64_t channels = 4;  // R G B A
  for (const auto& a : aovs) channels += a == "N" ? 3 : 1;
  const std::uint64_t image = pixels * channels * 4;  // float
  RenderMemory m;
  // Every frame is drawn tile by tile into the image: no frame-sized buffer. A supersampled
  // frame's tiles are drawn in groups of s x s tiles (64 s samples a side), in a group buffer
  // per thread: colour per tile target (the highest the AOVs use, render/frame_stages.h's
  // TileTarget, plus one) and depth.
  // Tiles on the stack (64 x 64 x 20 bytes per target) and the rasterizer's scratch: at most
  // 0.1 MiB resident per thread measured on a 512 x 512 frame; 1 MiB allowed.
  std::uint64_t per_thread = 1u << 20;
  if (samples > 1) {
    const int targets = has("highlight") ? 5 : has("mask") ? 4 : has("N") ? 2 : 1;
    const std::uint64_t edge = 64 * std::uint64_t(samples);
    constexpr std::uint64_t kColour = 16, kDepth = 4;  // glm::vec4, float
    per_thread += edge * edge * (std::uint64_t(targets) * kColour + kDepth);
  }
  // The image and the PNG's 8-bit codes (R, G, B, A): the EXR is written chunk by chunk
  // (16 scanlines at a time through OpenEXR's core), so it holds no copy of the image.
  m.image = image + pixels * 4;
  m.threads = std::uint64_t(std::max(threads, 1)) * per_thread;
  m.geometry = scene.peak();
  m.scene = scene;
  // The program, its libraries and stacks, the scene and the small per-run state: a render of
  // a tiny scene peaks at about 5 MiB resident.
  m.fixed = 8u << 20;
  return m;
}

void warn_thread_shortfall(const ThreadPool& pool, const std::string& command) {
  if (pool.start_failure().empty()) return;
  std::cerr << "glint " << command << ": warning: " << pool.start_failure() << "; running on "
            << pool.size() << ", the output is the same\n";
}

MemoryBudget memory_budget(const Args& args, const std::string& command) {
  const auto text = args.get("--max-memory");
  if (!text) return default_memory_budget();
  const auto v = parse_memory_size(*text);
  if (!v || *v == 0)
    throw UsageError("glint " + command +
                     ": --max-memory: expected a size such as 512M or 8G, got '" + *text + "'");
  return {*v, "--max-memory"};
}

JsonLimits json_limits(JsonLimits limits, const MemoryBudget& budget, std::uint64_t held) {
  limits.max_memory = budget.bytes - std::min(budget.bytes, held);
  limits.memory_source = "the memory budget of " + format_bytes(budget.bytes) + " (" +
                         budget.source + ")" +
                         (held ? " less the " + std::to_string(held) + " bytes the run holds" : "");
  return limits;
}

void require_within_budget(const std::string& command, const RenderMemory& need,
                           const MemoryBudget& budget) {
  if (need.total() <= budget.bytes) return;
  const render::SceneMemory& g = need.scene;
  throw UsageError(
      "glint " + command + ": this run needs about " + format_bytes(need.total()) + " (" +
      std::to_string(need.total()) + " bytes; image " + format_bytes(need.image) + ", threads " +
      format_bytes(need.threads) + ", geometry " + format_bytes(need.geometry) + " for a mesh of " +
      std::to_string(g.counts.vertices) + " vertices and " + std::to_string(g.counts.triangles) +
      " triangles" + (g.highlights ? " with highlights" : "") + "), over the memory budget of " +
      format_bytes(budget.bytes) + " (" + budget.source + ")");
}

}  // namespace glint::cli
