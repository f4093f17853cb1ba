// glint/highlight/principal_frames.h -- the per-vertex curvature frames the highlight module reads.
//
// The highlight module follows the curvature module in the graph (docs/architecture.md) and
// reads its field as it is: PrincipalFrames is curvature's CurvatureField, not a copy of it.
// The highlight code reads only these of its arrays, and a port or a test fills only these:
//   normal, e_max, e_min, kappa_max, kappa_min  (#V each), and
//   anisotropy_weight                           (#V, or empty).
// The render driver passes the field compute_curvature made (method.md §1); tests fill the
// arrays from the exact truth of a procedural surface. The other members (skip lists, radius,
// counters) are the curvature estimate's report and are ignored here.
//
// Conventions
//  - Object space of the mesh, one entry per vertex (#V each, same order as positions).
//  - normal, e_max, e_min unit length and mutually orthogonal, (e_max, e_min, normal)
//    right-handed. e_max is the direction along which the normal turns at rate kappa_max.
//  - kappa_max >= kappa_min, in 1/length; positive where the surface is convex with respect
//    to the outward normal.
//  - Directions are line fields: e and -e mean the same; consumers align signs themselves
//    (curvature/line_field.h).
//  - anisotropy_weight in [0, 1]: 1 where the frame is the curvature's own, 0 where it is the
//    umbilic/flat fallback frame (curvature_tensor.h). Empty means 1 everywhere; it is read
//    only by the camera orientation of frame_projectors (highlight/projector_set.h).
//  - `normal` is the frame's normal. The specular-point solve uses the mesh's render normals
//    (TriangleMesh::normals) instead, because the highlight that is drawn is the one of those
//    normals; the frames contribute curvature and directions only.
#pragma once

#include <cstdint>
#include <string>

#include "glint/curvature/curvature_tensor.h"

namespace glint::highlight {

using PrincipalFrames = curvature::CurvatureField;

// How much of the check below a search repeats on the frames it is given. kFull: all of it.
// kSizesOnly: the array sizes, for frames the caller validated in full before and has not
// changed since (a prepared scene's curvature, validated once when the scene is prepared,
// render/scene_preparation.h): the finiteness scan of 11 doubles a vertex, every frame, cost
// the 128 x 128 sphere's frame about 2.5 %.
enum class FramesCheck { kFull, kSizesOnly };

// Throws InputError(source, "principal frames", ...) unless normal, e_max, e_min, kappa_max
// and kappa_min have `vertex_count` entries and anisotropy_weight has 0 or `vertex_count`;
// with kFull, also InputError(source, "principal frames: vertex I", ...) unless every value
// is finite, I the first vertex with a value that is not.
void validate_principal_frames(const PrincipalFrames& frames, int32_t vertex_count,
                               const std::string& source, FramesCheck check = FramesCheck::kFull);

}  // namespace glint::highlight
