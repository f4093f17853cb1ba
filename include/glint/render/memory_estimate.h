// glint/render/memory_estimate.h -- what preparing and rendering a scene allocates for its
// geometry, known before any of it is (issue 26: a 140-byte scene of a 4096 x 4096 sphere took
// 3.2 GB whatever the budget). The image, the per-thread tiles and the program itself are the
// command line's part (src/cli/memory_budget.h); this is the part that grows with the mesh.
//
// From the mesh's counts alone (mesh::procedural_counts, mesh::declared_mesh_counts: nothing of
// the mesh is built or read), with V vertices and F triangles, in bytes:
//   build       the peak while prepare_scene makes the mesh. A procedural grid keeps its exact
//               surface frames (120 V, grown by doubling: 240 bit_floor(V) at the last
//               growth), a vertex index (4 V), the triangles (12 F, also grown) and the
//               positions and normals (48 V); an icosphere adds its edge-midpoint maps and
//               each level's triangles (measured: 130 V + 80 F); a file goes through CGAL's
//               polygon soup and glint's (measured: 100 V + 100 F, within 6 % for OFF, PLY and
//               OBJ), or, for an OFF whose header the plain-OFF fast path takes
//               (MeshCounts::plain_off), through that path's soup alone (positions, 64-bit
//               corners and their starts, beside the triangles: 24 V + 44 F; then the
//               normals' pass: 72 V + 36 F with the corners' angles, 96 V + 12 F after).
//   mesh        the prepared mesh, held for the run: positions, normals, triangles, 48 V + 12 F.
//   highlights  for a scene with highlights, the peak of their preparation above the mesh:
//               adjacency (4 V + 24 F, and its edge list while built, 48 F), the curvature
//               field (96 V) and its working set (per triangle: normal, area, the three
//               edges' tensors, lengths and angles), together measured at 70 V + 320 F, plus
//               each thread's visit stamps (4 V + 4 F), and the specular-point search's
//               clusters (at most 32 F held, 13 F + 4 V more while made; none beyond 2^18
//               triangles: highlight/search_clusters.h).
//   frame       one frame's geometry above what is held: the vertex stage's clip positions
//               and varyings, setup and bins, the projectors' kept triangles and walks
//               (measured: 45 V + 20 F).
// The peak is the largest of: build; mesh + highlights; mesh + the highlights' held part
// (adjacency, field and clusters, 100 V + 24 F + the clusters' 32 F) + frame. Every figure carries
// 10 % for what the allocator keeps (copies while a vector grows, blocks it holds after they are
// freed, the 2 MiB rounding of large blocks: src/core/large_pages). The measured figures are peak
// resident sets of this build on meshes of 16 thousand to 2.6 million vertices;
// tests/cli/memory_estimate.sh holds the whole estimate within 25 % of a run's peak.
#pragma once

#include <cstdint>

#include "glint/mesh/triangle_mesh.h"
#include "glint/scene/scene.h"

namespace glint::render {

struct SceneMemory {
  mesh::MeshCounts counts;
  std::uint64_t build = 0;
  std::uint64_t mesh = 0;
  std::uint64_t highlights = 0;       // 0 for a scene without highlights
  std::uint64_t highlights_held = 0;  // adjacency and curvature field, for every frame
  std::uint64_t frame = 0;
  std::uint64_t peak() const;
};

// Reads at most the mesh file's header (declared_mesh_counts); throws its InputError for a
// file that is not a mesh, or the procedural parameters' for bad ones. threads: the pool's.
SceneMemory estimate_scene_memory(const scene::Scene& scene, int threads);

}  // namespace glint::render
