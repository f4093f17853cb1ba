// ports/gl/gpu_points.h -- the candidate maximum specular points (docs/method.md §2, paper
// eqs. 4-6) searched by a GLSL compute shader in float32, as a GPU port would: the port's own
// point search (port::PointSearch), whose candidates glint finishes as it finishes its own
// (highlight::finish_specular_points: merge, frame at each point, facing test).
//
// The compute stage takes one triangle per invocation: the halfway vector H_i at its three
// vertices, D_i = N_i - H_i (N_i the render normals), the 3x2 least-squares solve of
// alpha (D_0 - D_2) + beta (D_1 - D_2) = -D_2 by a column-pivoted QR (columns scaled so the
// larger is unit; rank test |R_11| > rank_threshold |R_00|), the residual test
// |A x - b| <= max_relative_residual max_i |D_i| and the barycentric test (eps). Object space
// throughout. Not supported (check_supported refuses the scene): "solve": "exact", "ridges".
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "gl/egl_context.h"
#include "glint/mesh/triangle_mesh.h"
#include "glint/port/frame_source.h"

namespace glint_gl {

class GpuPointSearch final : public glint::port::PointSearch {
 public:
  GpuPointSearch(EglContext& gl, const glint::mesh::TriangleMesh& mesh);
  ~GpuPointSearch() override;

  void find_candidates(const glint::highlight::ObjectLight& light,
                       const glint::highlight::ObjectEye& eye,
                       const glint::highlight::SpecularPointOptions& options,
                       std::vector<glint::highlight::PointCandidate>& out) override;

 private:
  EglContext& gl_;
  int32_t triangles_count_ = 0;
  uint32_t program_ = 0, positions_ = 0, normals_ = 0, triangles_ = 0, results_ = 0;
  uint32_t search_ = 0;              // the uniform buffer of port::SearchUniforms
  std::vector<glm::vec4> readback_;  // per triangle, port::append_candidates's layout
};

}  // namespace glint_gl
