// glint/highlight/projector_set.h -- one frame's highlight projectors: points, projectors and
// restricted triangles for every light, and their JSON form for GPU ports to compare with.
//
// frame_projectors is the module's entry point for the render driver and for ports: per
// frame, with the eye and the lights already in the mesh's object space, it runs method.md
// §2-§7 for every light and applies the frame's policy (the umbilic points' orientation by
// the camera, one projector per region). Its input and output are plain data (FrameLight,
// FrameProjectorInput, HighlightProjector), so a port can feed it the same arrays it uploads
// and compare its own projectors with projectors_to_json. Everything in a HighlightProjector
// is object space, scene units, 1/length for curvature (see highlight/specular_points.h and
// highlight/projector.h for each quantity).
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

#include <optional>
#include <span>

#include <glm/vec3.hpp>

#include "glint/core/function_ref.h"
#include "glint/core/parallel.h"
#include "glint/highlight/principal_frames.h"
#include "glint/highlight/projector.h"
#include "glint/highlight/restriction.h"
#include "glint/highlight/specular_points.h"
#include "glint/highlight/traced_footprint.h"
#include "glint/mesh/adjacency.h"
#include "glint/mesh/triangle_mesh.h"

namespace glint::highlight {

struct HighlightProjector {
  int32_t light = 0;
  SpecularPoint point;
  Projector projector;
  FootprintTrace trace;  // the traced footprint's rays (rays == 0: the paper's)
  // Eq. 8's larger half-size at the point, with the scale controls (max(half_max, half_min)
  // of paper_footprint), whichever footprint the box has: the tracker's unit of distance
  // (highlight/tracking.h), a property of the maximum point's curvature and the same ruler
  // for every footprint. Scene units; 0 until make_light_projectors sets it.
  double tracking_size = 0;
  std::vector<int32_t> triangles;  // kept by the restriction walk, increasing
  int64_t visited = 0;
};

struct HighlightSettings {
  SpecularPointOptions points;
  ProjectorParams projector;
  RestrictionOptions restriction;
};

// The projector at a point: make_projector (with the traced footprint's ellipse where
// trace.rays > 0), or a port's own re-derivation of eqs. 7-8 and, for the traced footprint,
// of its ellipse from glint's walks' extents (port/projector.h), which glint's restriction
// walk then uses as it uses its own. `trace` has rays == 0 for the paper's footprint.
using ProjectorMaker = Projector (*)(const SpecularPoint& point, const ProjectorParams& params,
                                     const FootprintTrace& trace);

// Empties *projectors, giving each one's kept list back to workspaces for the next frame's
// walks (RestrictionWorkspaces::take_list), in an order that hands projector k's list to the
// next frame's projector k: a frame with the projectors of the frame before then allocates
// nothing in make_light_projectors (tests/allocations).
void recycle_projectors(std::vector<HighlightProjector>* projectors,
                        RestrictionWorkspaces& workspaces);

// Where a point's frame is the umbilic/flat fallback frame (PrincipalFrames::
// anisotropy_weight below 1), that frame was fixed once in object space; when the object
// turns, it turns with it and a highlight on a sphere would spin. This blends the point's
// e_max towards `reference` (the camera's right in object space at this frame), projected on
// the point's tangent plane (curvature/principal_frame.h, fallback_direction), by the
// barycentric interpolation w of the anisotropy weight at the point:
//   e_max = normalize(w e_max + (1 - w) f), e_max aligned to f first; e_min = normal x e_max.
// w = 1 (clearly anisotropic, or an empty anisotropy_weight) leaves the point untouched; w = 0
// gives exactly the camera-aligned frame, so the sphere's highlight stays still.
void orient_by_camera(const mesh::TriangleMesh& mesh, const PrincipalFrames& frames,
                      const glm::dvec3& reference, SpecularPoint& point);

// One projector per highlight region (FrameProjectorInput::one_per_region): among
// projectors[first, end) (one light's), those whose kept triangles overlap (directly or
// through others) form a region, and only each region's best survives: the highest
// point.n_dot_h, on a tie the lower seed triangle (a projector that draws nothing keeps no
// triangles, so it overlaps none and stays, alone). The survivors keep their order. Kept lists
// must be increasing (as restrict_projector makes them). The dropped projectors' lists are
// freed, not recycled.
void keep_one_per_region(std::vector<HighlightProjector>& projectors, size_t first);

// One light of a frame: its index in the caller's list (HighlightProjector::light), the light
// in object space and its settings.
struct FrameLight {
  int32_t index = 0;
  ObjectLight light;
  HighlightSettings settings;
};

// One projector per point of `light`, appended to *out in the points' order: `make`
// (make_projector when null), given the traced footprint's rays (trace_footprint, where
// light.settings.projector.footprint asks for it; eye and light in object space), and
// restrict_projector, whose kept list comes from
// workspaces.take_list() (left empty, visited 0, for a projector that draws nothing: the
// traced footprint's empty box, highlight/projector.h). The points run side by side on `pool`, one
// task each; each result depends on its own point only, so *out is the same on any pool.
void make_light_projectors(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adjacency,
                           const std::vector<SpecularPoint>& points, const FrameLight& light,
                           const ObjectEye& eye, ThreadPool& pool,
                           RestrictionWorkspaces& workspaces, std::vector<HighlightProjector>* out,
                           ProjectorMaker make = nullptr);

// A port's own stages in place of glint's (docs/porting.md, "The port kit"); an empty member
// keeps glint's. find_points: the points of one light, sorted by seed triangle, in place of
// find_specular_points (a GPU search ends in finish_specular_points, as glint's does).
struct FrameHooks {
  FunctionRef<std::vector<SpecularPoint>(const FrameLight& light, const ObjectEye& eye)>
      find_points;
  ProjectorMaker make_projector = nullptr;
};

// Everything a frame's projectors depend on. The pointers are not owned and must outlive the
// call; mesh needs #V render normals, adjacency is build_adjacency(*mesh), frames has #V
// entries (highlight/principal_frames.h).
struct FrameProjectorInput {
  const mesh::TriangleMesh* mesh = nullptr;
  const mesh::MeshAdjacency* adjacency = nullptr;
  const PrincipalFrames* frames = nullptr;
  std::span<const FrameLight> lights;  // the frame's lights, in order
  ObjectEye eye;                       // object space
  // The camera's right in object space at this frame: every point is oriented by it
  // (orient_by_camera) before its projector is made. Unset: points keep the frames' own
  // directions (a scene that names its fallback reference wants that frame, unturned).
  std::optional<glm::dvec3> camera_reference;
  bool one_per_region = false;  // keep_one_per_region per light
  // The caller ran validate_principal_frames(*frames, ...) in full and has not changed the
  // frames since (a prepared scene's curvature): glint's search checks only their sizes.
  bool frames_validated = false;
  // The mesh's search clusters (build_search_clusters), or none: the same points either way.
  const SearchClusters* search_clusters = nullptr;
  FrameHooks hooks;  // the callables must outlive the frame_projectors call
};

// What a frame's projectors cost (milliseconds and counts, all lights together).
struct FrameProjectorStats {
  double specular_points_ms = 0;               // find_specular_points
  double halfway_ms = 0, point_search_ms = 0;  // its two parts (SpecularPointStats)
  double projectors_ms = 0;       // orientation, frames, frusta, walks and the region filter
  int64_t triangles_visited = 0;  // by all restriction walks (before the region filter)
};

// The frame's projectors, appended to *out light by light in input order; per light, in
// increasing seed triangle order: find_specular_points (or hooks.find_points),
// orient_by_camera (when camera_reference is set), make_light_projectors (with
// hooks.make_projector), keep_one_per_region (when asked). Give
// the previous frame's projectors back first (recycle_projectors) and a frame like it
// allocates no kept lists. The same *out on any pool. stats (if set) is added to.
void frame_projectors(const FrameProjectorInput& input, ThreadPool& pool,
                      RestrictionWorkspaces& workspaces, std::vector<HighlightProjector>* out,
                      FrameProjectorStats* stats = nullptr);

// frame_projectors in its two steps, for a caller that runs the second beside other work (the
// render driver runs it beside the base draw's vertex stage, on a pool of one thread:
// render/render_frame.cpp). frame_specular_points: every light's points (find_specular_points,
// or hooks.find_points), one list per light of input.lights, into *points (resized to the
// lights). projectors_from_points: from those lists (oriented in place when camera_reference is
// set) the projectors, appended to *out as frame_projectors appends them (make_light_projectors,
// keep_one_per_region when asked). Each light's projectors depend on its own points only, so
// the two in a row give frame_projectors' *out, on any pools. stats (if set) are added to.
void frame_specular_points(const FrameProjectorInput& input, ThreadPool& pool,
                           std::vector<std::vector<SpecularPoint>>* points,
                           FrameProjectorStats* stats = nullptr);
void projectors_from_points(const FrameProjectorInput& input,
                            std::vector<std::vector<SpecularPoint>>& points, ThreadPool& pool,
                            RestrictionWorkspaces& workspaces, std::vector<HighlightProjector>* out,
                            FrameProjectorStats* stats = nullptr);

// {"version": 1, "projectors": [ ... ]} with the fields above.
nlohmann::json projectors_to_json(const std::vector<HighlightProjector>& projectors);

}  // namespace glint::highlight
