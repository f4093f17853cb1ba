// glint/render/frame_inputs.h -- what one frame of a scene depends on besides the prepared
// mesh: its matrices, the eye, the camera's reference direction and every light with its
// highlight settings, resolved from the scene in one place. glint's FrameRenderer, `glint
// render --dump` (frame.json) and every port (port/frame_source.h) read them from here, so
// a change to how a setting resolves (the radius bound, a new light kind) is one edit.
//
// Conventions
//  - Spaces: object space is the mesh's own (scene units), world space is after
//    world_from_object (scene.h: T R(animation) R(rotate) S), view and clip space as
//    render/camera.h (right-handed view looking down -z; Direct3D clip, z/w in [0, 1]).
//  - One light type per space: shading::Light is the scene's, in world space;
//    highlight::ObjectLight the same light in object space, as the highlight stages see it.
//  - Double precision throughout; directions unit (a point light's position is a point).
//  - Matrices apply to column vectors, p' = M p (glm: m[column][row]).
#pragma once

#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "glint/core/parallel.h"
#include "glint/highlight/projector_set.h"
#include "glint/highlight/specular_points.h"
#include "glint/render/camera.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"
#include "glint/shading/material.h"

namespace glint::render {

// One scene light at one frame.
struct LightInputs {
  shading::Light world;           // as the scene gives it
  highlight::ObjectLight object;  // the same light in object space at this frame
  bool highlights = false;        // it gets projectors (the scene's highlights, light enabled)
  // Its highlight settings: the scene-wide ones, its own projector parameters if it has them,
  // its own radius bound if it gave one, else the one the scene chose (scene.h,
  // HighlightDesc::RadiusBound) resolved to a length. The defaults when the scene has no
  // highlights.
  highlight::HighlightSettings settings;
};

struct FrameInputs {
  int frame = 0, width = 0, height = 0;
  glm::dmat4 world_from_object{1.0}, object_from_world{1.0};
  CameraMatrices camera;  // world space
  highlight::ObjectEye eye;
  // The camera's right in object space at this frame (unit): the reference of the per-frame
  // blend of umbilic points' frames (highlight::orient_by_camera).
  glm::dvec3 camera_right{1.0, 0.0, 0.0};
  // camera_right, unless the scene names its fallback reference (then unset: the points keep
  // the curvature field's frames, highlight::FrameProjectorInput::camera_reference).
  std::optional<glm::dvec3> camera_reference;
  std::vector<LightInputs> lights;                      // every scene light, in order
  std::vector<highlight::FrameLight> highlight_lights;  // those with highlights, in order
  bool one_per_region = false;
  double mesh_radius = 0;  // scenes with highlights: prepared.highlights->mesh_radius
};

// Frame `frame` of `scene` at width x height pixels (the aspect ratio of the projection).
FrameInputs frame_inputs(const scene::Scene& scene, const PreparedScene& prepared, int frame,
                         int width, int height);

// What the frame's projectors depend on (highlight::FrameProjectorInput over
// inputs.highlight_lights, the mesh, adjacency and curvature field of `prepared`, which must have
// highlights; `hooks` as below): for a caller that runs highlight::frame_specular_points and
// projectors_from_points apart. It points into inputs, prepared and hooks.
highlight::FrameProjectorInput projector_input(const FrameInputs& inputs,
                                               const PreparedScene& prepared,
                                               const highlight::FrameHooks& hooks = {});

// The frame's projectors (highlight::frame_projectors over inputs.highlight_lights, the mesh,
// adjacency and curvature field of `prepared`, which must have highlights), appended to *out;
// `hooks`: a port's own point search and projector (highlight::FrameHooks).
void frame_projectors(const FrameInputs& inputs, const PreparedScene& prepared, ThreadPool& pool,
                      highlight::RestrictionWorkspaces& workspaces,
                      std::vector<highlight::HighlightProjector>* out,
                      highlight::FrameProjectorStats* stats = nullptr,
                      const highlight::FrameHooks& hooks = {});

}  // namespace glint::render
