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
  glCreateVertexArrays(1, &vertex_array_);
  glCreateBuffers(1, &vertices_);
  glCreateBuffers(1, &indices_);
  glNamedBufferStorage(vertices_, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), 0);
  glNamedBufferStorage(indices_, GLsizeiptr(indices.size() * sizeof(uint32_t)), indices.data(), 0);
  glVertexArrayVertexBuffer(vertex_array_, 0, vertices_, 0, 6 * sizeof(float));
  glVertexArrayElementBuffer(vertex_array_, indices_);
  for (GLuint a = 0; a < 2; ++a) {
    glEnableVertexArrayAttrib(vertex_array_, a);
    glVertexArrayAttribFormat(vertex_array_, a, 3, GL_FLOAT, GL_FALSE, a * 3 * sizeof(float));
    glVertexArrayAttribBinding(vertex_array_, a, 0);
  }
  gl.check("creating the mesh buffers");
}

MeshBuffers::~MeshBuffers() {
  glDeleteVertexArrays(1, &vertex_array_);
  const GLuint buffers[2] = {vertices_, indices_};
  glDeleteBuffers(2, buffers);
}

}  // namespace glint_gl
