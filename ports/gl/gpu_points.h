// ports/gl/gpu_points.h -- the candidate maximum specular points (docs/method.md §2, paper
// eqs. 4-6) searched by a GLSL compute shader in float32, as a GPU port would: the port's own
// point search (port::DevicePointSearch), whose candidates glint finishes as it finishes its own
// (highlight::finish_specular_points: merge, frame at each point, facing test).
//
// The compute stage is the kit's points.comp (include/glint/port/glsl, glint-vk's too; its
// point_search.glsl says what one invocation, one triangle, solves and tests), on the mesh's
// own vertex and index buffers. Object space throughout. Not supported (port/limits.h refuses
// the scene): "solve": "exact", "ridges".
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "gl/egl_context.h"
#include "gl/gl_object.h"
#include "gl/mesh_buffers.h"
#include "glint/port/device_data.h"

namespace glint_gl {

class GpuPointSearch final : public glint::port::DevicePointSearch {
 public:
  // Reads `mesh`'s vertex and index buffers, which must live while it searches.
  GpuPointSearch(EglContext& gl, const MeshBuffers& mesh);

 private:
  const glm::vec4* dispatch(const glint::port::SearchUniforms& search) override;

  EglContext& gl_;
  const MeshBuffers& mesh_;
  GlProgram program_;
  GlBuffer results_, search_;        // search_: the uniform buffer of port::SearchUniforms
  std::vector<glm::vec4> readback_;  // per triangle
};

}  // namespace glint_gl
