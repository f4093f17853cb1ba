// ports/vk/interim_frame.h -- INTERIM, until the port kit (issue 25, items 1-3: src/port,
// include/glint/port) is merged: the frame's CPU side, driven from glint's public API as the
// GL port drives it today. The kit's frame source and FrameInputs replace this file whole;
// nothing Vulkan is in it.
//
// As the paper keeps it on the CPU: the prepared scene (mesh, render normals, curvature
// field, highlight texture) and each frame's projectors with their kept triangles
// (highlight::frame_projectors). The frame's object-space eye, lights and camera reference
// are set up here in double, from the scene; each projector's matrices are the port's own
// (eqs. 7-9 re-derived from the point's data, never glint's Projector).
#pragma once

#include <cstddef>
#include <vector>

#include <glm/mat4x4.hpp>

#include "glint/core/parallel.h"
#include "glint/highlight/projector_set.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

namespace glint_vk {

// The projector parameters of light `light` as the scene sets them: the light's own or the
// shared ones, with the radius bound the scene chose resolved.
glint::highlight::ProjectorParams light_projector_params(
    const glint::scene::Scene& scene, const glint::render::PreparedScene& prepared, size_t light);

// clip_from_object of the projector at `point` (the port's own eqs. 7-9).
glm::dmat4 projector_clip_from_object(const glint::highlight::SpecularPoint& point,
                                      const glint::highlight::ProjectorParams& params);

class FrameSource {
 public:
  explicit FrameSource(const glint::scene::Scene& scene);
  ~FrameSource();
  FrameSource(const FrameSource&) = delete;
  FrameSource& operator=(const FrameSource&) = delete;

  // Frame `frame`'s projectors (empty without highlights); valid until the next call.
  const std::vector<glint::highlight::HighlightProjector>& frame(int frame);

 private:
  const glint::scene::Scene& scene_;

 public:
  glint::ThreadPool pool;
  const glint::render::PreparedScene prepared;

 private:
  glint::highlight::RestrictionWorkspaces walks_;
  std::vector<glint::highlight::FrameLight> lights_;
  std::vector<glint::highlight::HighlightProjector> out_;
};

}  // namespace glint_vk
