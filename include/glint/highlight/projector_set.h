// glint/highlight/projector_set.h -- one frame's highlight projectors: points, projectors and
// restricted triangles for every light, and their JSON form for GPU ports to compare with.
//
// This is the module's entry point for the render driver: per frame, with the eye and the
// lights already in the mesh's object space, build_projectors runs method.md §2-§7 for every
// light. Everything in a HighlightProjector is object space, scene units, 1/length for
// curvature (see highlight/specular_points.h and highlight/projector.h for each quantity).
//
// JSON (projectors_to_json), one object per projector, in the order of the vector:
//   light        int     index of the light in the caller's list
//   triangle     int     seed triangle holding the point
//   barycentric  [3]     alpha, beta, gamma of the point in `triangle` (sum 1; may lie up to
//                        SpecularPointOptions::barycentric_eps outside [0, 1])
//   position     [3]     the maximum specular point p
//   normal       [3]     unit interpolated render normal at p (the projector's axis before
//                        rotation; the axis itself is `axis`)
//   e_max, e_min [3]     unit principal directions at p (before the up choice and rotation)
//   halfway      [3]     unit halfway vector at p
//   kappa_max, kappa_min  interpolated principal curvatures at p (1/length)
//   n_dot_h      float   normal . halfway at p
//   relative_residual float  residual ratio of the linear solve, in [0, 1]
//   centre       [3]     projector centre c (p moved by the translation control)
//   right, up, axis [3]  unit projector frame after rotation, right x up = axis
//   half_sizes   [3]     half_right, half_up, half_depth of the orthographic box
//   triangles    [int]   kept triangles, increasing
//   visited      int     triangles the restriction walk tested
// Doubles are written with round-trip precision (nlohmann-json's default).
#pragma once

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/core/function_ref.h"
#include "glint/core/parallel.h"
#include "glint/highlight/principal_frames.h"
#include "glint/highlight/projector.h"
#include "glint/highlight/restriction.h"
#include "glint/highlight/specular_points.h"
#include "glint/mesh/adjacency.h"
#include "glint/mesh/triangle_mesh.h"

namespace glint::highlight {

struct HighlightProjector {
  int32_t light = 0;
  SpecularPoint point;
  Projector projector;
  std::vector<int32_t> triangles;  // kept by the restriction walk, increasing
  int64_t visited = 0;
};

struct HighlightSettings {
  SpecularPointOptions points;
  ProjectorParams projector;
  RestrictionOptions restriction;
};

// One projector per point, appended to *out in the points' order: `adjust` (when set) may
// change the point first (the render driver orients umbilic points by the camera), then
// make_projector and restrict_projector, whose kept list comes from workspaces.take_list().
// The points run side by side on `pool`, one task each; each result depends on its own point
// only, so *out is the same on any pool.
void make_light_projectors(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                           const std::vector<SpecularPoint>& points, int32_t light_index,
                           const HighlightSettings& settings, ThreadPool& pool,
                           RestrictionWorkspaces& workspaces, std::vector<HighlightProjector>* out,
                           FunctionRef<void(SpecularPoint&)> adjust = {});

// Empties *projectors, giving each one's kept list back to workspaces for the next frame's
// walks (RestrictionWorkspaces::take_list), in an order that hands projector k's list to the
// next frame's projector k: a frame with the projectors of the frame before then allocates
// nothing in make_light_projectors (tests/allocations).
void recycle_projectors(std::vector<HighlightProjector>* projectors,
                        RestrictionWorkspaces& workspaces);

// find_specular_points, then make_light_projectors: the projectors of one light (index
// light_index) appended to *out, in increasing seed triangle order.
void build_light_projectors(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                            const PrincipalFrames& frames, int32_t light_index,
                            const ObjectLight& light, const ObjectEye& eye,
                            const HighlightSettings& settings, ThreadPool& pool,
                            RestrictionWorkspaces& workspaces, std::vector<HighlightProjector>* out,
                            SpecularPointStats* stats = nullptr);

// All lights, light by light in list order, with the same settings.
std::vector<HighlightProjector> build_projectors(
    const TriangleMesh& mesh, const MeshAdjacency& adjacency, const PrincipalFrames& frames,
    const std::vector<ObjectLight>& lights, const ObjectEye& eye, const HighlightSettings& settings,
    ThreadPool& pool, RestrictionWorkspaces& workspaces);

// {"version": 1, "projectors": [ ... ]} with the fields above.
nlohmann::json projectors_to_json(const std::vector<HighlightProjector>& projectors);

}  // namespace glint::highlight
