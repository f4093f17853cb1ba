// glint_gl/port_projector.h -- the port's own projector matrices, rebuilt from a maximum
// specular point (docs/method.md §3-§6, paper eqs. 7-9), as a GPU port must: glint gives the
// port the point (position, normal, e_max, e_min, kappa_max, kappa_min) and the controls,
// never its matrices, so that a port's mistakes in the frame, the size or the projection
// show in its images.
//
// Conventions (glint/highlight/projector.h states the same): object space of the mesh;
// frame right = e_max, up = e_min (or up = e_max, right = up x N), axis = N, right x up = axis;
// half-sizes sqrt(1 - s_t^2) min(1/|kappa|, r) / scale; orthographic projection into
// D3D-style clip space (x, y in [-1, 1], z in [0, 1], near face outside the surface).
#pragma once

#include <glm/mat4x4.hpp>

#include "glint/highlight/projector.h"
#include "glint/highlight/specular_points.h"
#include "glint/highlight/traced_footprint.h"

namespace glint_gl {

// clip_from_object of the projector at `point` under `params`. Fault builds change it here:
// GLINT_GL_FAULT_SWAP_FRAME swaps e_max and e_min, GLINT_GL_FAULT_HALF_WIDTH takes the
// half-width from 1 - s_t instead of sqrt(1 - s_t^2). With `"footprint": "traced"` (trace.rays
// > 0) the port takes the rays' extents from glint's walks, as it takes the kept triangles,
// and fits the ellipse itself (docs/porting.md, "The traced footprint"); the walks are not
// re-derived here.
glm::dmat4 projector_clip_from_object(const glint::highlight::SpecularPoint& point,
                                      const glint::highlight::ProjectorParams& params,
                                      const glint::highlight::FootprintTrace& trace);

}  // namespace glint_gl
