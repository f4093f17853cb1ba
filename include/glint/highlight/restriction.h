// glint/highlight/restriction.h -- which triangles a projector may paint (method.md §7, the
// paper's section 4.2).
//
// A projector paints everything inside its box, including surfaces behind or in front of the
// one intended. The restriction keeps the triangles that are (a) connected to the seed
// triangle (the one holding the maximum specular point) by a breadth-first walk over
// edge-adjacent triangles (MeshAdjacency::triangle_neighbors; boundary and non-manifold edges
// are not crossed), (b) at least partly inside the projector's box, (c) facing the projector:
// face normal . axis > facing_threshold. The walk expands only accepted triangles.
//
// Box test: by default an exact separating-axis test of the triangle against the box in
// projector space (Akenine-Moeller's 13 axes), so a triangle is kept exactly when it
// overlaps the closed box (up to double rounding); BoxTest::kBoundingBox is the cheaper
// conservative test (the triangle's bounding box overlaps the box), which keeps a few more.
//
// A translated projector (ProjectorParams::translate_*) may not cover its seed: the walk then
// expands through the bounding box of the projector's box and the point p, and keeps only the
// triangles that overlap the projector's own box, so the kept set is still reached from the
// seed. Without translation both boxes are the same.
//
// Cost: adjacency is built once per mesh; the workspace keeps visit stamps and the queue
// across calls, so a call allocates nothing once the workspace has grown to the mesh.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/highlight/projector.h"
#include "glint/mesh/adjacency.h"
#include "glint/mesh/triangle_mesh.h"

namespace glint::highlight {

enum class BoxTest : uint8_t { kSeparatingAxis, kBoundingBox };

struct RestrictionOptions {
  // Face normal . axis must exceed this (the paper: 0). In (-1, 1).
  double facing_threshold = 0.0;
  BoxTest box_test = BoxTest::kSeparatingAxis;
};

// Scratch memory of the walk, reused across calls and projectors (one per thread).
class RestrictionWorkspace {
 public:
  RestrictionWorkspace() = default;

 private:
  friend int64_t restrict_projector(const mesh::TriangleMesh&, const mesh::MeshAdjacency&,
                                    const Projector&, int32_t, const RestrictionOptions&,
                                    RestrictionWorkspace&, std::vector<int32_t>*);
  std::vector<uint32_t> stamp_;  // #F: visited when == current_
  uint32_t current_ = 0;
  std::vector<int32_t> queue_;
};

// Workspaces for walks that run side by side (one per projector, on a ThreadPool): a walk
// takes one that is free, or a new one, and gives it back. Kept across frames, so once there
// is one per thread a frame allocates none. Which walk gets which never reaches a result.
// The same for the walks' output lists: a list given back keeps its capacity, and
// restrict_projector reuses a list's capacity, so once a frame's projectors have given their
// lists back the next frame's walks allocate nothing either.
class RestrictionWorkspaces {
 public:
  RestrictionWorkspaces() = default;
  RestrictionWorkspaces(const RestrictionWorkspaces&) = delete;
  RestrictionWorkspaces& operator=(const RestrictionWorkspaces&) = delete;
  std::unique_ptr<RestrictionWorkspace> take();
  void give_back(std::unique_ptr<RestrictionWorkspace> workspace);
  // An empty list: the one given back last (with its capacity), or a new one. Unlike the
  // workspaces, lists are taken in a fixed order (make_light_projectors takes them before its
  // tasks run), so that a list goes back to the projector that needed its capacity.
  std::vector<int32_t> take_list();
  void give_back_list(std::vector<int32_t> list);

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<RestrictionWorkspace>> free_;
  std::vector<std::vector<int32_t>> free_lists_;
};

// Does the closed triangle (a, b, c) overlap the closed box centre +- half? Exact
// separating-axis test in double.
bool triangle_overlaps_box(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                           const glm::dvec3& centre, const glm::dvec3& half);

// The facing test (c): n / |n| . axis > threshold, n a triangle's (unnormalised) face normal,
// axis a unit vector; a zero normal's facing is 0. Exact in double: the same decisions as
// that quotient computed and compared.
bool faces_projector(const glm::dvec3& n, const glm::dvec3& axis, double threshold);

// Inputs: mesh (#V positions, #F triangles, object space), its adjacency, the projector,
// the seed triangle (in [0, #F)), options, workspace. Output: *kept = the ids of the kept
// triangles in increasing order (cleared first; its capacity is reused). Returns the number
// of triangles visited (tested), the walk's cost. A seed that fails the tests keeps nothing.
int64_t restrict_projector(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adjacency,
                           const Projector& projector, int32_t seed,
                           const RestrictionOptions& options, RestrictionWorkspace& workspace,
                           std::vector<int32_t>* kept);

}  // namespace glint::highlight
