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
#include "vk/vk_points.h"

namespace glint_vk {

// The projector parameters of light `light` as the scene sets them: the light's own or the
// shared ones, with the radius bound the scene chose resolved.
glint::highlight::ProjectorParams light_projector_params(
    const glint::scene::Scene& scene, const glint::render::PreparedScene& prepared, size_t light);

// clip_from_object of the projector at `point` (the port's own eqs. 7-9).
glm::dmat4 projector_clip_from_object(const glint::highlight::SpecularPoint& point,
                                      const glint::highlight::ProjectorParams& params);

// The second half of glint's point search on a port's candidates: the merge of candidates
// from triangles that share a vertex (closer than merge_tolerance times their mean edge
// length; the lower triangle wins), the frame at each point (interpolated render normal and
// curvatures, e_max as the vertices' line field in the tangent plane), the facing test (N.V >
// 0 and N.L > 0). In triangle order, as glint's. (The port kit makes glint's own public:
// highlight::finish_specular_points.)
std::vector<glint::highlight::SpecularPoint> finish_points(
    const glint::mesh::TriangleMesh& mesh, const glint::highlight::PrincipalFrames& frames,
    const glint::highlight::ObjectLight& light, const glint::highlight::ObjectEye& eye,
    const glint::highlight::SpecularPointOptions& options,
    const std::vector<Candidate>& candidates);

class FrameSource {
 public:
  explicit FrameSource(const glint::scene::Scene& scene);
  ~FrameSource();
  FrameSource(const FrameSource&) = delete;
  FrameSource& operator=(const FrameSource&) = delete;

  // From the next frame on, the points come from the port's compute-shader search (not
  // owned), finished on the CPU as glint finishes its own (finish_points below).
  void use_point_search(VkPointSearch* search) { search_ = search; }

  // Frame `frame`'s projectors (empty without highlights); valid until the next call.
  const std::vector<glint::highlight::HighlightProjector>& frame(int frame);

 private:
  const glint::scene::Scene& scene_;

 public:
  glint::ThreadPool pool;
  const glint::render::PreparedScene prepared;

 private:
  VkPointSearch* search_ = nullptr;
  glint::highlight::RestrictionWorkspaces walks_;
  std::vector<glint::highlight::FrameLight> lights_;
  std::vector<glint::highlight::HighlightProjector> out_;
};

}  // namespace glint_vk
