// glint/highlight/traced_footprint.h -- beyond the paper (issue 28): the projector's footprint
// traced across the mesh to where the interpolated N^.H^ falls to s_t, instead of eq. 8's
// ellipse from the two curvatures at the point alone.
//
// Eq. 8 takes H constant and the curvature at the maximum point p as the curvature of the
// whole highlight. Where the curvature changes across the region (an ellipsoid), the region
// is larger on the flatter side and not centred on p; on a coarse mesh the interpolated
// normals, which the Phong region is made of, turn at another rate than the curvature
// estimate says. The traced footprint measures the region itself, on the same interpolated
// normals and halfway vectors the `mask` AOV thresholds, and fits the box's ellipse to it:
//
//  1. Rays. K rays (ProjectorParams::footprint_rays) leave p in the tangent plane, evenly
//     spaced in the parametric angle theta_k = 2 pi k / K of eq. 8's ellipse at scale 1
//     (semi-axes a0 = sqrt(1 - s_t^2) min(1/|kappa_max|, r) along e_max, b0 likewise with
//     kappa_min along e_min): d_k = normalize(a0 cos theta_k e_max + b0 sin theta_k e_min),
//     e_max orthonormalised against the point's normal N_p, e_min = N_p x e_max. (So a long
//     highlight gets as many rays near its tips as a round one does around it.)
//  2. Walks. Each ray follows the mesh's section by the plane through p spanned by N_p and d_k
//     (the surface points whose projection along N_p falls on the ray: the projector's own
//     view), triangle by triangle across shared edges, outwards (increasing s = (x - p).d_k),
//     from the triangle holding p (the seed, or the neighbour p lies in when it is up to
//     barycentric_eps outside its seed). Along it, the mask AOV's predicate: inside where
//     N^.L^ > 0 and N^.H^ >= s_t, N^ the normalised affine interpolation of the vertices'
//     render normals, L^ and H^ exact at x (to_light, halfway_at). Where the section turns
//     back (s decreasing: a fold, faces turned far from N_p, as on the coarse knot's bends)
//     the walk goes on along it. The ray's extent s_k is its reach: the largest s of an
//     inside point of the walk, and at the end the s of the first point not inside, the root
//     of the failing condition on the segment where it happens, to 1e-9 (RayEnd::kThreshold).
//     Other ends, each counted in the dump, keep the reach where the walk stopped: a boundary
//     or non-manifold edge (kBoundary: the surface ends); a triangle facing away from the eye,
//     face normal . V^ <= 0 at its entry (kSilhouette: the visible region ends); s past the
//     radius bound r (kRadiusBound: s_k = r, the bound that keeps eq. 8 finite); missing the
//     start triangle, or more than #F triangles crossed (kStalled). (To 5a18448 a section
//     that turned back ended the walk, kStalled, at the s reached: fig. 8's knot, 90 frames,
//     then had 49 steps that doubled or halved a drawn box, 42 since.)
//  3. The ellipse. The K end points, read as a star-shaped region around p (radius s_k / |
//     (a0 cos theta_k, b0 sin theta_k)| at angle theta_k in the coordinates (u / a0, v / b0)),
//     give its area and first and second moments by the trapezoid rule in theta (spectrally
//     accurate for a smooth boundary). The footprint is the ellipse with the same centroid
//     (the offset from p) and the same variances along e_max and e_min (semi-axis = 2 sqrt
//     (variance): exact for an ellipse), mapped back by a0, b0. Its axes stay the principal
//     directions, so the texture's orientation is the paper's.
//  4. The polish. The semi-axes are then those of the largest IoU, centre held, between the
//     ellipse and the rays' region, both read ray by ray around p in the scaled coordinates
//     (sum min(r_k, rho_k)^2 / sum max(r_k, rho_k)^2, rho_k the ellipse's radius along ray
//     k): Nelder-Mead over their logarithms from the moments' values, at most 40 steps. The
//     moments weigh a ray as r^4, so one ray along a ridge or a facet's flat side stretches
//     their ellipse past the region; the IoU is what the footprint is judged by (CGAL's head,
//     s_t 0.8: 0.564 -> 0.627; docs/highlights.md). The scale controls then divide the
//     offset and the semi-axes (the ellipse scales about p, as a larger curvature would
//     shrink the region). Where the moments make no ellipse (no area: every ray ended at p;
//     or an aspect ratio above 1000) the footprint is the empty one (fitted = false; half-sizes
//     0, no offset: the projector draws nothing, highlight/projector.h). Not eq. 8's whole
//     box: the region is empty, and as N.H at p falls to s_t the fitted box shrinks towards
//     nothing, so nothing is the limit, where eq. 8's box made the drawn box jump (fig. 8's
//     knot: 191 of 1,316 projectors, 46 of traced's 90 steps that doubled or halved the box).
//
// Conventions: object space of the mesh, scene units; mesh needs #V unit render normals; the
// point is a find_specular_points result (barycentrics in its seed triangle). Deterministic:
// the result depends on the inputs only; no allocation (fixed arrays of kMaxFootprintRays).
// What it does not do: no occlusion test (a walk passes under another part of the mesh).
#pragma once

#include <array>
#include <cstdint>

#include "glint/core/vector_isa.h"
#include "glint/highlight/projector.h"
#include "glint/highlight/specular_points.h"
#include "glint/mesh/adjacency.h"
#include "glint/mesh/triangle_mesh.h"

namespace glint::highlight {

// How a ray's walk ended (see 2. above).
enum class RayEnd : uint8_t { kThreshold, kBoundary, kSilhouette, kRadiusBound, kStalled };

// "threshold", "boundary", "silhouette", "radius_bound", "stalled" (projectors.json).
const char* ray_end_name(RayEnd end);

// What the rays found, for projectors.json and tests. rays == 0: not traced (paper).
struct FootprintTrace {
  int32_t rays = 0;
  std::array<double, kMaxFootprintRays> extent{};  // s_k, scene units, the value fitted
  std::array<RayEnd, kMaxFootprintRays> end{};
  bool fitted = false;            // the ellipse came from the rays; false: the empty footprint
  int64_t triangles_crossed = 0;  // by all rays together (the walks' cost)
};

struct TracedFootprint {
  Footprint footprint;  // after the scale controls
  FootprintTrace trace;
};

// The traced footprint of `point` (see above) for params.threshold, radius_bound,
// footprint_rays, scale_max and scale_min. Light and eye in object space, as for
// find_specular_points. isa: the polish's lanes, kAvx2 four rays a register where the CPU has
// AVX2 (best_vector_isa), kBaseline two (SSE2); both give the same bits.
TracedFootprint trace_footprint(const mesh::TriangleMesh& mesh,
                                const mesh::MeshAdjacency& adjacency, const SpecularPoint& point,
                                const ObjectLight& light, const ObjectEye& eye,
                                const ProjectorParams& params, VectorIsa isa = VectorIsa::kAvx2);

}  // namespace glint::highlight
