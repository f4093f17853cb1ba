// glint/highlight/projector.h -- the texture projector at a maximum specular point: its frame,
// frustum size, the user's controls, its matrices and the texture coordinates it gives
// (method.md §3-§6, paper eq. 7-9 and section 3.4).
//
// Conventions
//  - Object space of the mesh (like the specular points): the projector moves with the object.
//  - Frame: right = e_max, up = e_min (UpAxis::kEMin, the paper's choice) or up = e_max,
//    right = up x axis (UpAxis::kEMax); axis = the normal N at the point; right x up = axis.
//    The extent along the e_max direction comes from kappa_max, along e_min from kappa_min,
//    whichever screen axis they are on.
//  - Projector space: x along right, y along up, z along the axis (out of the surface), origin
//    at the centre c. The projector looks down -z, like a camera.
//  - Projection: orthographic, half-sizes (half_right, half_up, half_depth) in scene units;
//    clip space as the raster module's (Direct3D style): x, y in [-1, 1], z in [0, 1] with
//    z = 0 at the near face (+half_depth, outside the surface), w = 1.
//  - Texture coordinates (eq. 9): u = 0.5 + 0.5 q.x / q.w, v = 0.5 - 0.5 q.y / q.w, so the
//    texture's top row is at +up. Outside [0, 1]^2 the texture reads transparent (the
//    shading module's sampler clamps to a transparent border).
//
//  - The footprint (Footprint): the ellipse the box is fitted to, in the tangent plane at the
//    point, in the principal frame (e_max, e_min) before the up choice and the controls. Eq. 8
//    gives the paper's, centred at the point (paper_footprint); the traced footprint
//    (highlight/traced_footprint.h) may be off-centre. make_projector then applies the up
//    choice, the rotation and the translation to it, whichever footprint it is.
//  - The empty box: a traced footprint whose rays find no region around the point (every ray
//    ends at p: the point outside its own region, or its seed facing away; or the moments make
//    no ellipse) is the empty footprint, half-sizes 0 and no offset, and so is its projector:
//    half_right = half_up = half_depth = 0, centre = p (moved by no control), the frame as any
//    other's. It draws nothing (draws() is false; no triangles are kept for it): the region it
//    would cover is empty, and the limit of a fitted box as N.H at p falls to s_t. Only the
//    traced footprint makes one; the projector still exists (tracked, listed, dumped).
//
// What it does not do: no rendering, no restriction (highlight/restriction.h), no tracking.
#pragma once

#include <cstdint>
#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "glint/highlight/specular_points.h"

namespace glint::highlight {

enum class UpAxis : uint8_t { kEMin, kEMax };

// Which footprint sizes the box: eq. 8 (the paper), or the region N^.H^ >= s_t traced across
// the mesh (a deviation beyond the paper, issue 28: highlight/traced_footprint.h).
enum class FootprintKind : uint8_t { kPaper, kTraced };
constexpr int kMaxFootprintRays = 32;

// Every field is a scene parameter (material or light level, as the scene format decides).
struct ProjectorParams {
  // s_t in [0, 1): the specular region is N.H >= s_t; half-width sqrt(1 - s_t^2) * rho.
  double threshold = 0.9;
  // r > 0, scene units: rho = min(1 / |kappa|, r) keeps the frustum finite as kappa -> 0.
  // The paper uses the curvature radius (the radius of B, method.md §1): set it to that.
  double radius_bound = 1.0;
  UpAxis up = UpAxis::kEMin;
  // Rotation of right and up about the axis, radians, counter-clockwise seen from outside
  // (from +axis): right' = cos a right + sin a up, up' = -sin a right + cos a up.
  double rotation = 0.0;
  // Translation of the centre along the rotated right / up, in units of the half-sizes
  // (1 moves the centre by half_right: scale-free, so a value means the same on any model).
  double translate_right = 0.0, translate_up = 0.0;
  // > 0: curvature scale factors (method.md §5), a larger factor gives a smaller highlight.
  // They scale the bounded curvature max(|kappa|, 1/r), so they resize a flat region's
  // highlight too: half_right = sqrt(1 - s_t^2) * min(1/|kappa_max|, r) / scale_max.
  double scale_max = 1.0, scale_min = 1.0;
  // > 0: half_depth = depth_scale * max(half_right, half_up). The depth range only has to
  // enclose the surface near the point (the sagitta of a cap is below its half-width).
  double depth_scale = 1.0;
  FootprintKind footprint = FootprintKind::kPaper;
  // kTraced: rays traced from the point, evenly spaced in angle from e_max towards e_min; a
  // multiple of 4 in [4, kMaxFootprintRays] (traced_footprint.h).
  int footprint_rays = 16;
};

// Throws InputError(file, place + "/<field>", ...) naming the first field out of range.
void validate_projector_params(const ProjectorParams& params, const std::string& file,
                               const std::string& place);

struct Projector {
  glm::dvec3 point{0.0};  // the maximum specular point p (object space)
  // c = p + the footprint's offset + translate_right half_right right + translate_up half_up up
  glm::dvec3 centre{0.0};
  glm::dvec3 right{1, 0, 0}, up{0, 1, 0}, axis{0, 0, 1};  // unit, right x up = axis
  double half_right = 1, half_up = 1, half_depth = 1;     // scene units, > 0; all 0: empty
};

// False for the empty box (conventions above): nothing to restrict, project or draw.
inline bool draws(const Projector& projector) {
  return projector.half_right > 0 && projector.half_up > 0;
}

// The ellipse a projector's box is fitted to: in the tangent plane at the point p, along the
// point's principal directions (e_max, e_min, orthonormalised against the normal), before the
// up choice, the rotation and the translation. Scene units.
struct Footprint {
  double offset_max = 0, offset_min = 0;  // the ellipse's centre minus p, along e_max, e_min
  double half_max = 1, half_min = 1;      // its semi-axes along e_max, e_min (> 0; both 0 and
                                          // no offset: the empty footprint, conventions above)
};

// Eq. 8: centred at p, half_max = sqrt(1 - s_t^2) min(1/|kappa_max|, r) / scale_max, half_min
// likewise with kappa_min and scale_min.
Footprint paper_footprint(const SpecularPoint& point, const ProjectorParams& params);

// The projector at a point (its normal, e_max, e_min, kappa_max, kappa_min) under params, with
// eq. 8's footprint (paper_footprint) whatever params.footprint says: the traced one needs the
// mesh (make_light_projectors, highlight/projector_set.h, chooses).
Projector make_projector(const SpecularPoint& point, const ProjectorParams& params);
// The same with the given footprint: the frame (up choice, then the rotation about the axis
// through the footprint's centre), the half-sizes from its semi-axes, the centre = p + its
// offset + the translation control; half_depth = depth_scale * (max(half_right, half_up) +
// |offset|), so the box still encloses the surface out to the far side of an off-centre
// ellipse (the paper's footprint has no offset: the formula of eq. 8's box).
Projector make_projector(const SpecularPoint& point, const ProjectorParams& params,
                         const Footprint& footprint);

// Object -> projector space: rows right, up, axis; translation -(right.c, up.c, axis.c).
// glm matrices are column-major: m[column][row].
glm::dmat4 projector_view(const Projector& projector);
// Projector space -> clip space (orthographic, conventions above).
glm::dmat4 projector_projection(const Projector& projector);
// projection * view.
glm::dmat4 projector_clip_from_object(const Projector& projector);

// Eq. 9 for an object-space point x, with clip_from_object = projector_clip_from_object(...).
// Cheap enough for a vertex shader: the highlight pass computes (u, v) per vertex and lets
// the rasterizer interpolate them perspective-correctly.
glm::dvec2 projector_texcoord(const glm::dmat4& clip_from_object, const glm::dvec3& x);

}  // namespace glint::highlight
