// glint/port/device_data.h -- what every port uploads to its device, in the layouts both
// ports draw from: the arrays are the same whatever the API, so they are made once here.
//
// Conventions: float32 on the device (glint converts to float at its vertex stage too, after
// a double transform); object space; triangle ids and vertex indices as the mesh numbers them
// (mesh.ply's face k is triangle k); rows of the texture top first, as glint prepared it
// (linear, premultiplied RGBA), which is both APIs' texture coordinate v = 0 as uploaded.
// The point search (include/glint/port/glsl/points.comp) reads the same vertex and index
// arrays as the draws, as std430 float and uint arrays; its parameters are std430 and std140
// alike (the layouts agree for four 16-byte members).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "glint/highlight/projector_set.h"
#include "glint/highlight/specular_points.h"
#include "glint/mesh/triangle_mesh.h"
#include "glint/port/frame_source.h"
#include "glint/render/render_frame.h"

namespace glint::port {

// Per vertex x, y, z, then the render normal's x, y, z (6 floats, interleaved).
std::vector<float> mesh_vertices(const mesh::TriangleMesh& mesh);
// Per triangle its three vertex indices, in triangle order.
std::vector<uint32_t> mesh_indices(const mesh::TriangleMesh& mesh);
// The highlight passes' index buffer: every projector's kept triangles, projector by
// projector, each in increasing order, three vertex indices each, into *out (cleared first;
// reused from frame to frame). Projector k's range starts after those of 0..k-1.
void highlight_indices(const mesh::TriangleMesh& mesh,
                       const std::vector<highlight::HighlightProjector>& projectors,
                       std::vector<uint32_t>* out);
// The highlight texture of a scene with highlights as RGBA float texels, row by row (a
// built-in one-channel texture g expanded to g, g, g, g).
std::vector<float> highlight_texels(const render::PreparedScene& prepared);

// One light's search parameters (glint-gl's uniform block Search, glint-vk's push constants).
struct alignas(16) SearchUniforms {
  glm::vec4 light_vector{0.0f};  // xyz; w = 1: a position, 0: the direction towards the light
  glm::vec4 eye_vector{0.0f};    // xyz; w = 1 (orthographic): the direction towards the eye,
                                 // 0: the eye's position
  glm::vec4 limits{0.0f};        // barycentric eps, max relative residual, rank threshold
  int32_t triangle_count = 0;
};

// The ports' compute search (points.comp) as the kit drives it: one light's query becomes its
// SearchUniforms, the port dispatches one invocation per triangle, and the results (per
// triangle alpha, beta, relative residual, 1 for a candidate, else 0) become candidates in
// increasing triangle order, as glint's solves hand them on (highlight::finish_specular_points).
class DevicePointSearch : public PointSearch {
 public:
  explicit DevicePointSearch(int32_t triangle_count) : triangle_count_(triangle_count) {}
  void find_candidates(const highlight::ObjectLight& light, const highlight::ObjectEye& eye,
                       const highlight::SpecularPointOptions& options,
                       std::vector<highlight::PointCandidate>& out) final;

 protected:
  int32_t triangle_count() const { return triangle_count_; }

 private:
  // Runs points.comp on the device; the results, one per triangle, valid until the next call.
  virtual const glm::vec4* dispatch(const SearchUniforms& search) = 0;
  int32_t triangle_count_;
};

}  // namespace glint::port
