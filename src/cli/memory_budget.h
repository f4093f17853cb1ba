// src/cli/memory_budget.h -- what a render will allocate, known before it allocates it.
//
// A run's memory is its image and its geometry. The image's size follows from the request
// alone: W x H pixels, the AOVs' channels; every frame is drawn tile by tile into it, a
// supersampled one (s x s samples per pixel, the scene's "samples") in groups of s x s tiles
// with a group buffer per thread, so no frame-sized buffer exists. estimate_render_memory()
// adds up what render/render_frame.cpp sizes for one frame (buffers are reused from frame to
// frame), what writing the EXR and PNG copies, and the geometry: the mesh as it is built or read,
// the highlights' adjacency and curvature, each frame's geometry buffers
// (glint/render/memory_estimate.h, from the mesh's counts before it is read).
// The command line compares the estimate with the budget (--max-memory, or
// core/memory_budget.h's default) and refuses a run over it with exit 2 before any work,
// naming the largest part.
// Sizes are in bytes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glint/core/args.h"
#include "glint/core/json_file.h"
#include "glint/core/memory_budget.h"
#include "glint/core/parallel.h"
#include "glint/render/memory_estimate.h"

namespace glint::cli {

struct RenderMemory {
  std::uint64_t image = 0;     // the packed output image and the writers' copies
  std::uint64_t threads = 0;   // per-thread tiles, tile groups (s > 1) and scratch
  std::uint64_t geometry = 0;  // render::SceneMemory's peak
  std::uint64_t fixed = 0;     // the program, its libraries and stacks, the scene's small parts
  render::SceneMemory scene;   // the geometry's parts and the mesh's counts
  std::uint64_t total() const { return image + threads + geometry + fixed; }
};

// width, height: output pixels; samples: per axis (1..8); aovs: as given to --aov;
// threads: the pool's size; scene: render::estimate_scene_memory's.
RenderMemory estimate_render_memory(int width, int height, int samples,
                                    const std::vector<std::string>& aovs, int threads,
                                    const render::SceneMemory& scene);

// After a pool is made: one warning line on stderr when not every thread could start
// ("glint render: warning: started 19 of 64 threads (Resource temporarily unavailable);
// running on 19, the output is the same"). A run goes on with the threads it has rather
// than fail: a pids limit is a normal CI container's, and no result depends on the count.
void warn_thread_shortfall(const ThreadPool& pool, const std::string& command);
// The budget from --max-memory when given (UsageError when unreadable or 0; source
// "--max-memory"), else core's default_memory_budget() (core/memory_budget.h).
MemoryBudget memory_budget(const Args& args, const std::string& command);

// limits with max_memory set to what `budget` leaves after `held` bytes.
JsonLimits json_limits(JsonLimits limits, const MemoryBudget& budget, std::uint64_t held = 0);

// Throws UsageError (exit 2, one line naming the command) when `need` exceeds `budget`.
void require_within_budget(const std::string& command, const RenderMemory& need,
                           const MemoryBudget& budget);

}  // namespace glint::cli
