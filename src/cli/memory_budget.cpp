#include "cli/memory_budget.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>

#include "glint/core/args.h"

namespace glint::cli {

RenderMemory estimate_render_memory(int width, int height, int samples,
                                    const std::vector<std::string>& aovs, int threads) {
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
  std::uint64_t per_thread = 4u << 20;  // tiles on the stack and the rasterizer's scratch
  if (samples > 1) {
    const int targets = has("highlight") ? 5 : has("mask") ? 4 : has("N") ? 2 : 1;
    const std::uint64_t edge = 64 * std::uint64_t(samples);
    constexpr std::uint64_t kColour = 16, kDepth = 4;  // glm::vec4, float
    per_thread += edge * edge * (std::uint64_t(targets) * kColour + kDepth);
  }
  // The image, the writer's converted copy (EXR), and the PNG's 8-bit codes with its copy.
  m.image = 2 * image + 2 * pixels * 4;
  m.threads = std::uint64_t(std::max(threads, 1)) * per_thread;
  m.fixed = 128u << 20;
  return m;
}

std::uint64_t default_memory_budget() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  std::uint64_t total =
      pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : std::uint64_t(4) << 30;
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");
  std::string limit;
  if (cgroup >> limit && limit != "max") {
    std::uint64_t v = 0;
    auto [p, ec] = std::from_chars(limit.data(), limit.data() + limit.size(), v);
    if (ec == std::errc() && v > 0) total = std::min(total, v);
  }
  return total / 4 * 3;
}

std::optional<std::uint64_t> parse_memory_size(const std::string& text) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || p == text.data()) return std::nullopt;
  int shift = 0;
  if (p != end) {
    const char unit = *p++;
    if (p != end && (*p == 'i' || *p == 'B')) ++p;  // "Mi", "MB", "MiB" read as M
    if (p != end && *p == 'B') ++p;
    if (p != end) return std::nullopt;
    switch (unit) {
      case 'K':
      case 'k':
        shift = 10;
        break;
      case 'M':
      case 'm':
        shift = 20;
        break;
      case 'G':
      case 'g':
        shift = 30;
        break;
      case 'T':
      case 't':
        shift = 40;
        break;
      default:
        return std::nullopt;
    }
  }
  if (v > (UINT64_MAX >> shift)) return std::nullopt;
  return v << shift;
}

std::uint64_t memory_budget(const Args& args, const std::string& command) {
  const auto text = args.get("--max-memory");
  if (!text) return default_memory_budget();
  const auto v = parse_memory_size(*text);
  if (!v || *v == 0)
    throw UsageError("glint " + command +
                     ": --max-memory: expected a size such as 512M or 8G, got '" + *text + "'");
  return *v;
}

std::string format_bytes(std::uint64_t bytes) {
  char buf[32];
  const double b = double(bytes);
  if (bytes >= (std::uint64_t(1) << 30))
    std::snprintf(buf, sizeof buf, "%.1f GiB", b / double(1 << 30));
  else if (bytes >= (1u << 20))
    std::snprintf(buf, sizeof buf, "%.1f MiB", b / double(1 << 20));
  else
    std::snprintf(buf, sizeof buf, "%.0f KiB", b / 1024.0);
  return buf;
}

void require_within_budget(const std::string& command, const RenderMemory& need,
                           std::uint64_t budget, bool budget_given) {
  if (need.total() <= budget) return;
  throw UsageError("glint " + command + ": this run needs about " + format_bytes(need.total()) +
                   " (" + std::to_string(need.total()) + " bytes; image " +
                   format_bytes(need.image) + ", threads " + format_bytes(need.threads) +
                   "), over the memory budget of " + format_bytes(budget) +
                   (budget_given ? " (--max-memory)"
                                 : " (3/4 of this machine's memory; raise it with --max-memory)"));
}

}  // namespace glint::cli
