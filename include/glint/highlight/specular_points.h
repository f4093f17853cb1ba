// glint/highlight/specular_points.h -- maximum specular points of a mesh for one light
// (method.md §2, paper eq. 2-6).
//
// For every triangle the paper's linear system alpha (D_0 - D_2) + beta (D_1 - D_2) = -D_2,
// D_i = N_i - H_i, is solved in the least-squares sense; the triangles whose solution lies in
// the triangle (within eps) and explains the system (small residual) give candidate points,
// candidates found twice across a shared edge or vertex are merged, and the survivors facing
// both the eye and the light are the maximum specular points. Optionally each solution is
// refined to the exact maximum of N^(p).H^(p) (normalised interpolants) over the triangle.
//
// Conventions
//  - Everything is in the mesh's OBJECT space: the caller transforms the eye and the light
//    into object space (inverse model matrix) before calling. Curvature, computed once in
//    object space, then stays valid under any rigid motion of the object, and the points come
//    out in object space, where the projectors and the restriction walk also live.
//  - N_i are the mesh's render normals (TriangleMesh::normals), not PrincipalFrames::normal:
//    the highlight is the one of the normals that are shaded. The frames give curvature and
//    directions at the point only.
//  - Barycentrics: p = alpha p_0 + beta p_1 + gamma p_2 for triangle (v0, v1, v2).
//  - Lengths in scene units; curvature in 1/length.
//
// What it does not do: no shadowing or occlusion test (a point behind another part of the
// mesh is still reported), no light colour or intensity, no curvature estimation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/core/parallel.h"
#include "glint/core/vector_isa.h"
#include "glint/highlight/principal_frames.h"
#include "glint/highlight/search_clusters.h"
#include "glint/mesh/triangle_mesh.h"

namespace glint::highlight {

// The kind of an object-space light. The highlight module has its own light type because it
// works in the mesh's object space and comes before shading in the graph: shading::Light
// (shading/material.h) is the world-space light the shaders see, this one the same light as
// the highlight stages see it (render::frame_inputs maps one to the other per frame, by one
// switch over the kinds: render/frame_inputs.h).
enum class LightKind : uint8_t { kDirectional, kPoint };

// A light in the mesh's object space.
struct ObjectLight {
  LightKind kind = LightKind::kDirectional;
  glm::dvec3 position{0.0};             // kPoint: the light's position
  glm::dvec3 direction{0.0, 1.0, 0.0};  // kDirectional: towards the light (L); need not be unit
};

// The eye in the mesh's object space.
struct ObjectEye {
  bool orthographic = false;
  glm::dvec3 position{0.0, 0.0, 5.0};   // perspective: the eye point
  glm::dvec3 direction{0.0, 0.0, 1.0};  // orthographic: towards the eye (V); need not be unit
};

enum class SpecularSolve : uint8_t {
  kLinear,  // the paper: least-squares solution of eq. 6
  kExact,   // the linear solution refined to the maximum of N^(p).H^(p) over the triangle
};

struct SpecularPointOptions {
  SpecularSolve solve = SpecularSolve::kLinear;
  // Barycentric tolerance: a solution counts when -eps <= alpha, beta, gamma <= 1 + eps.
  // Each triangle's linear model (eq. 6) is its own, and its least-squares foot point may lie
  // just outside the triangle on BOTH sides of a shared edge when the true point is on the
  // edge: with eps = 1e-3 a 12x6 sphere missed the point for 14 of 400 light directions, a
  // 32x16 sphere for 2; eps = 0.05 missed none on spheres 12x6, 32x16 and ellipsoids
  // (1, 0.7, 0.5) 24x12, 48x24 (400 directions each) and never produced two points: the
  // merge below removes the duplicates a larger eps creates.
  double barycentric_eps = 0.05;
  // Residual test (a deviation from the paper, method.md §2): reject when
  // |A x - b| > max_relative_residual * max_i |D_i|. The ratio is in [0, 1] (x = 0 already
  // gives |b| = |D_2|). At a true maximum it is about theta/2, theta the angle the normals
  // spread over the triangle (the affine plane of the normals misses the unit sphere by
  // ~theta^2/2); at the spurious "solution" opposite the highlight (normals ~ -H) it is ~1.
  // 0.25 keeps triangles whose normals spread up to ~30 degrees (a 12-segment sphere).
  double max_relative_residual = 0.25;
  // Rank test: the 3x2 system (scaled so its largest column has unit length) must have two
  // pivots above rank_threshold times the largest (ColPivHouseholderQR); else the triangle is
  // rank-deficient (all D_i equal, e.g. a flat triangle under a directional light and an
  // orthographic eye: every point or no point is maximal) and yields nothing.
  double rank_threshold = 1e-9;
  // Ridges (a curve of maxima, e.g. along a cylinder): there D_i span one direction only and
  // every triangle is rank-deficient, so the paper's solve finds nothing. With ridges = true
  // a rank-1 triangle takes the solution nearest its centroid, passes the same barycentric
  // and residual tests, and all such candidates connected through shared vertices become
  // one point: the one nearest their mean position. Off by default (the paper's behaviour).
  bool ridges = false;
  // Two candidates from triangles sharing a vertex merge when closer than merge_tolerance
  // times the mean edge length of the two triangles; the lower triangle index wins.
  double merge_tolerance = 0.5;
  // kExact: Newton iterations on (alpha, beta) from the linear solution.
  int newton_iterations = 12;
  // kLinear: skip the solve of a triangle when a cheap lower bound on the residual over the
  // whole eps-grown triangle already exceeds the residual threshold (specular_points.cpp,
  // residual_exceeds_everywhere). Exact: the points are the same with it on or off; only the
  // counters differ (such a triangle counts as residual-rejected, never as outside or
  // rank-deficient). Far from the highlight nearly every triangle is culled this way.
  bool cull_by_bound = true;
  // The widest lanes the per-vertex terms (H, D = N - H, |D|^2) and the residual bound's cull
  // may use: kAvx2 runs them four vertices or triangles a time where the CPU has AVX2
  // (best_vector_isa), kBaseline two (SSE2). Both give the same bits (each lane the scalar
  // code's IEEE operations); a test compares them.
  VectorIsa isa = VectorIsa::kAvx2;
};

// One maximum specular point.
struct SpecularPoint {
  int32_t triangle = -1;  // seed triangle holding the point (lowest index among merged)
  double alpha = 0, beta = 0, gamma = 0;  // barycentrics in `triangle`, sum 1
  glm::dvec3 position{0.0};               // object space
  glm::dvec3 normal{0.0};                 // unit, interpolated render normal at the point
  glm::dvec3 e_max{0.0}, e_min{0.0};      // unit, tangent to `normal`, e_max x e_min = normal
  double kappa_max = 0, kappa_min = 0;    // interpolated, 1/length
  glm::dvec3 halfway{0.0};       // unit, the halfway vector at `position` (exact, not interpolated)
  double n_dot_h = 0;            // normal . halfway at the point (1 at a perfect maximum)
  double relative_residual = 0;  // |A x - b| / max_i |D_i| of the linear solve, in [0, 1]
  int32_t merged = 1;            // how many candidates (triangles) this point stands for
};

// Counters of one call, for reports and tests.
struct SpecularPointStats {
  int64_t triangles = 0;
  int64_t halfway_vertices = 0;    // vertices whose H was computed (fewer with clusters)
  int64_t degenerate_halfway = 0;  // triangles skipped: |L + V| ~ 0 at a vertex
  int64_t rank_deficient = 0;
  int64_t outside = 0;  // solution outside [-eps, 1 + eps]
  int64_t residual_rejected = 0;
  int64_t residual_bound = 0;  // of residual_rejected: by the bound, without a solve
  int64_t residual_cluster =
      0;                   // of residual_bound: skipped with their cluster (search_clusters.h)
  int64_t candidates = 0;  // passed all per-triangle tests
  int64_t ridge_candidates = 0;  // of which rank-1 (SpecularPointOptions::ridges)
  int64_t merged_away = 0;       // candidates dropped as duplicates (ridges not counted)
  int64_t facing_rejected = 0;   // N.V <= 0 or N.L <= 0 at the point
  int64_t points = 0;
  // Wall time of the call's two parts: H at every vertex, then the per-triangle solves with
  // the merge and the frames at the points (ms).
  double halfway_ms = 0, search_ms = 0;
};

// Throws InputError(file, place + "/<field>", ...) naming the first field out of range:
// barycentric_eps in [0, 1], max_relative_residual in (0, 1], rank_threshold in (0, 1),
// merge_tolerance >= 0, newton_iterations in [0, 100].
void validate_specular_point_options(const SpecularPointOptions& options, const std::string& file,
                                     const std::string& place);

// Unit vector from `x` towards the light / the eye (object space). Zero when undefined
// (x at the point light or the eye).
glm::dvec3 to_light(const ObjectLight& light, const glm::dvec3& x);
glm::dvec3 to_eye(const ObjectEye& eye, const glm::dvec3& x);

// Whether L is the same at every point (a directional light), by one exhaustive switch over
// the kinds, as to_light is: a new kind is then a compile error in both, never a light that
// the point search and the traced footprint silently take for a directional one.
bool light_direction_constant(LightKind kind);

// Halfway vector normalize(L + V) at x; zero when L + V vanishes (light straight behind).
glm::dvec3 halfway_at(const ObjectLight& light, const ObjectEye& eye, const glm::dvec3& x);

// One triangle's solution that passed the per-triangle tests (rank, residual, barycentric):
// a candidate point before the merge. What a GPU port's own search hands back per triangle.
struct PointCandidate {
  int32_t triangle = -1;
  double alpha = 0, beta = 0;    // gamma = 1 - alpha - beta
  double relative_residual = 0;  // |A x - b| / max_i |D_i|, in [0, 1]
  bool ridge = false;            // rank 1, solved under SpecularPointOptions::ridges
};

// The seam of the search (docs/porting.md): the second half of find_specular_points, for any
// search that produced candidates, glint's own or a port's (a compute shader). Candidates in
// increasing triangle order: each merged into an earlier one of a triangle sharing a vertex
// when closer than options.merge_tolerance mean edge lengths (ridge candidates: one point
// per ridge), then the frame at each survivor (interpolated render normal, curvatures,
// e_max as the vertices' line field), then the facing test (N.V > 0 and N.L > 0) and the
// halfway vector. Output: the points sorted by seed triangle; stats (if not null) gets the
// counters of these steps (candidates, ridge_candidates, merged_away, facing_rejected,
// points) added. Throws InputError when the frames do not have #V entries.
std::vector<SpecularPoint> finish_specular_points(const mesh::TriangleMesh& mesh,
                                                  const PrincipalFrames& frames,
                                                  const ObjectLight& light, const ObjectEye& eye,
                                                  const SpecularPointOptions& options,
                                                  const std::vector<PointCandidate>& candidates,
                                                  SpecularPointStats* stats = nullptr);

// Inputs: mesh (#V positions, #V unit render normals, #F triangles), frames (#V, object
// space), light and eye in object space, options; pool: per-triangle solves run in fixed
// chunks (the result does not depend on its size). Output: the points sorted by seed
// triangle index, and the counters when `stats` is not null. The solves give candidates,
// which finish_specular_points turns into points. clusters (if not null, made for this mesh
// by build_search_clusters, and options.cull_by_bound with the linear solve): the clusters
// the residual bound culls whole are skipped, H computed only at the other clusters'
// vertices; the same points and counters (search_clusters.h).
// Throws InputError when mesh.normals or the frames do not have #V entries, and (unless
// frames_check is kSizesOnly: frames validated before) when a frame's value is not finite.
std::vector<SpecularPoint> find_specular_points(
    const mesh::TriangleMesh& mesh, const PrincipalFrames& frames, const ObjectLight& light,
    const ObjectEye& eye, const SpecularPointOptions& options, ThreadPool& pool,
    SpecularPointStats* stats = nullptr, FramesCheck frames_check = FramesCheck::kFull,
    const SearchClusters* clusters = nullptr);

}  // namespace glint::highlight
