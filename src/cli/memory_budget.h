// src/cli/memory_budget.h -- what a render will allocate, known before it allocates it.
//
// A run's memory is dominated by its image, whose size follows from the request alone: W x H
// pixels, the AOVs' channels; every frame is drawn tile by tile into it, a supersampled one
// (s x s samples per pixel, the scene's "samples") in groups of s x s tiles with a group
// buffer per thread, so no frame-sized buffer exists. estimate_render_memory() adds up what
// render/render_frame.cpp sizes for one frame (buffers are reused from frame to frame) plus what
// writing the EXR and PNG copies; the mesh and its per-frame geometry are bounded by the
// mesh file's size and not counted.
// The command line compares the estimate with the budget (--max-memory, or
// default_memory_budget()) and refuses a run over it with exit 2 before any work.
// Sizes are in bytes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glint/core/args.h"

namespace glint::cli {

struct RenderMemory {
  std::uint64_t image = 0;    // the packed output image and the writers' copies
  std::uint64_t threads = 0;  // per-thread tiles, tile groups (s > 1) and scratch
  std::uint64_t fixed = 0;    // the program, libraries, the prepared scene's small parts
  std::uint64_t total() const { return image + threads + fixed; }
};

// width, height: output pixels; samples: per axis (1..8); aovs: as given to --aov;
// threads: the pool's size.
RenderMemory estimate_render_memory(int width, int height, int samples,
                                    const std::vector<std::string>& aovs, int threads);

// 3/4 of the machine's physical memory (sysconf: _SC_PHYS_PAGES x _SC_PAGE_SIZE), or of the
// cgroup's limit (/sys/fs/cgroup/memory.max) when that is lower.
std::uint64_t default_memory_budget();

// "512M", "8G", "1048576" (bytes; K, M, G, T are powers of 1024); nothing when unreadable.
std::optional<std::uint64_t> parse_memory_size(const std::string& text);

// The budget from --max-memory when given (UsageError when unreadable or 0), else
// default_memory_budget().
std::uint64_t memory_budget(const Args& args, const std::string& command);

// "1.5 GiB"
std::string format_bytes(std::uint64_t bytes);

// Throws UsageError (exit 2, one line naming the command) when `need` exceeds `budget`.
void require_within_budget(const std::string& command, const RenderMemory& need,
                           std::uint64_t budget, bool budget_given);

}  // namespace glint::cli
