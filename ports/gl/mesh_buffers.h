// ports/gl/mesh_buffers.h -- a TriangleMesh on the GPU, for the port and for the llvmpipe
// benchmark peer (studies/llvmpipe_bench): one interleaved buffer of float positions and
// normals (object space, converted from the mesh's doubles, as glint's vertex stage converts
// after its double transform; attributes 0 and 1), one of uint32 triangle indices (the
// mesh's order and winding), and the vertex array that binds them.
#pragma once

#include <cstdint>

#include "gl/egl_context.h"
#include "gl/gl_object.h"
#include "glint/mesh/triangle_mesh.h"

namespace glint_gl {

class MeshBuffers {
 public:
  MeshBuffers(EglContext& gl, const glint::mesh::TriangleMesh& mesh);
  MeshBuffers(const MeshBuffers&) = delete;  // nor moved: a point search holds it by reference
  MeshBuffers& operator=(const MeshBuffers&) = delete;

  uint32_t vertex_array() const { return vertex_array_.get(); }
  uint32_t vertex_buffer() const { return vertices_.get(); }
  uint32_t index_buffer() const { return indices_.get(); }  // the vertex array's element buffer
  int32_t index_count() const { return index_count_; }

 private:
  GlVertexArray vertex_array_{glCreateVertexArrays};
  GlBuffer vertices_{glCreateBuffers}, indices_{glCreateBuffers};
  int32_t index_count_ = 0;
};

}  // namespace glint_gl
