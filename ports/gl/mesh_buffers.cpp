// ports/gl/mesh_buffers.cpp -- the mesh's buffers and vertex array (see the header).
#include "gl/mesh_buffers.h"

#include <GL/glcorearb.h>

#include <vector>

#include "glint/port/device_data.h"

namespace glint_gl {

MeshBuffers::MeshBuffers(EglContext& gl, const glint::mesh::TriangleMesh& mesh) {
  // Interleaved float positions and normals, the triangles' indices (port/device_data.h).
  const std::vector<float> vertices = glint::port::mesh_vertices(mesh);
  const std::vector<uint32_t> indices = glint::port::mesh_indices(mesh);
  index_count_ = int32_t(indices.size());
  const GLuint array = vertex_array_.get();
  glNamedBufferStorage(vertex_buffer(), GLsizeiptr(vertices.size() * sizeof(float)),
                       vertices.data(), 0);
  glNamedBufferStorage(index_buffer(), GLsizeiptr(indices.size() * sizeof(uint32_t)),
                       indices.data(), 0);
  glVertexArrayVertexBuffer(array, 0, vertex_buffer(), 0, 6 * sizeof(float));
  glVertexArrayElementBuffer(array, index_buffer());
  for (GLuint a = 0; a < 2; ++a) {
    glEnableVertexArrayAttrib(array, a);
    glVertexArrayAttribFormat(array, a, 3, GL_FLOAT, GL_FALSE, a * 3 * sizeof(float));
    glVertexArrayAttribBinding(array, a, 0);
  }
  gl.check("creating the mesh buffers");
}

}  // namespace glint_gl
