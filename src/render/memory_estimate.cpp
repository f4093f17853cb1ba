// The geometry's memory, from the mesh's counts (see memory_estimate.h for every figure).
#include "glint/render/memory_estimate.h"

#include <algorithm>

#include "glint/core/error.h"
#include "glint/highlight/search_clusters.h"
#include "glint/mesh/load_mesh.h"
#include "glint/mesh/procedural.h"

namespace glint::render {

namespace {

// What the allocator keeps on top of the data: 10 %.
std::uint64_t with_allocator(double bytes) { return std::uint64_t(bytes * 1.1); }

}  // namespace

std::uint64_t SceneMemory::peak() const {
  return std::max({build, mesh + highlights, mesh + highlights_held + frame});
}

SceneMemory estimate_scene_memory(const scene::Scene& scene, int threads) {
  SceneMemory m;
  const bool procedural = scene.mesh.procedural.has_value();
  if (procedural) {
    try {
      m.counts = mesh::procedural_counts(*scene.mesh.procedural);
    } catch (const InputError& e) {  // name the scene, as prepare_scene does
      throw InputError(scene.path.string(), "/mesh", e.what());
    }
  } else {
    m.counts = mesh::declared_mesh_counts(scene.mesh.file);
  }
  const double V = double(m.counts.vertices), F = double(m.counts.triangles);
  double build = 0;
  if (!procedural && m.counts.plain_off) {
    // The plain-OFF fast path (mesh/plain_off.h): positions, the faces' corners as 64-bit
    // indices and their starts, then the triangles beside them; then the normals' pass
    // (positions and triangles, the corners' angles and two sums; then the normals beside
    // the sums). A file with that header which the fast path declines in its body (a
    // comment, a face colour) takes CGAL's path below, and is underestimated by the
    // difference (at most 76 V + 56 F).
    build = std::max({24 * V + 44 * F, 72 * V + 36 * F, 96 * V + 12 * F});
  } else if (!procedural) {
    build = 100 * V + 100 * F;
  } else if (scene.mesh.procedural->kind == mesh::SurfaceKind::kIcosphere) {
    build = 130 * V + 80 * F;
  } else {
    // The grid's layout (uv and its index) and its triangles, each reserved at its final
    // size, beside the positions and normals evaluated into place on the pool
    // (mesh::make_procedural_mesh keeps no truth for a renderer).
    build = 68 * V + 12 * F;
  }
  m.build = with_allocator(build);
  m.mesh = with_allocator(48 * V + 12 * F);
  if (scene.highlights) {
    // Adjacency, curvature (the balanced ball's walk) and the projectors' per-thread scratch;
    // the coefficients follow the measured peak of procedural spheres of 16k to 1M vertices
    // (tests/cli/memory_estimate.sh), after the adjacency build lost its global sort.
    // The search's clusters (highlight/search_clusters.h): held, and while made.
    const double clusters = double(highlight::search_clusters_bytes(m.counts.triangles));
    const double clusters_build = clusters > 0 ? 13 * F + 4 * V : 0;
    m.highlights =
        with_allocator(70 * V + 100 * F + double(std::max(threads, 1)) * (4 * V + 4 * F) +
                       clusters + clusters_build);
    m.highlights_held = with_allocator(100 * V + 24 * F + clusters);
  }
  m.frame = with_allocator(45 * V + 20 * F);
  return m;
}

}  // namespace glint::render
