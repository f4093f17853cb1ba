// ports/gl/gpu_points.h -- the maximum specular points (docs/method.md §2, paper eqs. 4-6)
// searched by a GLSL compute shader in float32, as a GPU port would (`glint-gl --gpu-points`).
//
// The compute stage takes one triangle per invocation: the halfway vector H_i at its three
// vertices, D_i = N_i - H_i (N_i the render normals), the 3x2 least-squares solve of
// alpha (D_0 - D_2) + beta (D_1 - D_2) = -D_2 by a column-pivoted QR (columns scaled so the
// larger is unit; rank test |R_11| > rank_threshold |R_00|), the residual test
// |A x - b| <= max_relative_residual max_i |D_i| and the barycentric test (eps). The CPU then
// does what is sequential by nature, in triangle order as glint does: the merge of candidates
// from triangles sharing a vertex (closer than merge_tolerance times their mean edge length;
// the lower triangle wins), the frame at each point (interpolated render normal, position and
// curvatures, e_max as the vertices' line field in the tangent plane), and the facing test
// (N.V > 0 and N.L > 0). Object space throughout, like glint's points.
// Not supported (the caller refuses the scene, exit 2): "solve": "exact" and "ridges".
#pragma once

#include <cstdint>
#include <vector>

#include "gl/egl_context.h"
#include "glint/highlight/principal_frames.h"
#include "glint/highlight/specular_points.h"
#include "glint/mesh/triangle_mesh.h"

namespace glint_gl {

class GpuPointSearch {
 public:
  GpuPointSearch(EglContext& gl, const glint::mesh::TriangleMesh& mesh);
  ~GpuPointSearch();
  GpuPointSearch(const GpuPointSearch&) = delete;
  GpuPointSearch& operator=(const GpuPointSearch&) = delete;

  // The points of one light, sorted by seed triangle.
  std::vector<glint::highlight::SpecularPoint> find(
      const glint::highlight::PrincipalFrames& frames, const glint::highlight::ObjectLight& light,
      const glint::highlight::ObjectEye& eye,
      const glint::highlight::SpecularPointOptions& options);

 private:
  EglContext& gl_;
  const glint::mesh::TriangleMesh& mesh_;
  uint32_t program_ = 0, positions_ = 0, normals_ = 0, triangles_ = 0, results_ = 0;
  std::vector<float> readback_;
};

}  // namespace glint_gl
