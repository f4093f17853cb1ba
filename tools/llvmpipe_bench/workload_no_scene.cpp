// llvmpipe_bench/workload_no_scene.cpp -- the build without glint_scene: --scene is refused.
#include <stdexcept>

#include "llvmpipe_bench/workload.h"

namespace llvmpipe_bench {

bool have_scene_support() { return false; }

Workload workload_from_scene(const std::filesystem::path&) {
  throw std::runtime_error(
      "llvmpipe_bench: built without glint_scene; --scene is unavailable (use --procedural "
      "or --mesh with explicit camera options)");
}

}  // namespace llvmpipe_bench
