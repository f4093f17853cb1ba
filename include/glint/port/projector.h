// glint/port/projector.h -- a port's own projector at a maximum specular point (docs/method.md
// §3-§6, paper eqs. 7-9), re-derived apart from glint's highlight::make_projector on purpose:
// a port writes projectors.json from this, so `glint port check` compares two derivations of
// eqs. 7-8 and the frame's set-up, not glint's with itself, and a port that gets them wrong
// shows it in the JSON as well as in its images.
//
// Conventions (glint/highlight/projector.h states the same): object space of the mesh;
// frame right = e_max, up = axis x right (or up = e_max, right = e_max x axis), axis = the
// point's normal, right x up = axis; e_min is not read (it is axis x e_max to rounding).
// Half-sizes sqrt(1 - s_t^2) min(1/|kappa|, r) / scale along e_max (kappa_max) and e_min
// (kappa_min), half_depth = depth_scale * max(half_right, half_up); section 3.4's controls:
// rotation about the axis, then translation in half-sizes. With the traced footprint (beyond
// the paper, `trace.rays` > 0) the port takes the rays' extents from glint's walks, as it takes
// the kept triangles, and re-derives the rest (docs/porting.md, "The traced footprint", steps
// 4 and 5): the ellipse of the moments of the region the extents outline, off-centre by its
// centroid, its semi-axes polished on the rays' IoU, the controls about its centre,
// half_depth = depth_scale * (max(half_right, half_up) + the offset's length); where the
// moments make no ellipse, eq. 8's. Projection:
// orthographic into D3D-style clip space, x, y in [-1, 1], z in [0, 1] (0 at the near face, outside
// the surface), w = 1; eq. 9: u = 0.5 + 0.5 x, v = 0.5 - 0.5 y of it.
//
// Fault builds of a port change it here (compile definitions, no run-time hook):
// GLINT_PORT_FAULT_SWAP_FRAME swaps e_max and e_min, GLINT_PORT_FAULT_HALF_WIDTH takes the
// half-width from 1 - s_t instead of sqrt(1 - s_t^2), GLINT_PORT_FAULT_ROTATION_SIGN turns
// section 3.4's rotation the other way.
#pragma once

#include <glm/mat4x4.hpp>

#include "glint/highlight/projector.h"
#include "glint/highlight/specular_points.h"
#include "glint/highlight/traced_footprint.h"

namespace glint::port {

// The projector at `point` under `params` (highlight::ProjectorMaker's signature); `trace`:
// the traced footprint's rays (rays == 0, the default: eq. 8's footprint).
highlight::Projector make_projector(const highlight::SpecularPoint& point,
                                    const highlight::ProjectorParams& params,
                                    const highlight::FootprintTrace& trace = {});

// Eqs. 7 and 9's matrix: object space -> the projector's clip space (conventions above).
glm::dmat4 clip_from_object(const highlight::Projector& projector);

}  // namespace glint::port
