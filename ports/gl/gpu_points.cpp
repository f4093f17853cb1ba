// ports/gl/gpu_points.cpp -- the compute-shader point search (see the header).
#include "gl/gpu_points.h"

#include <GL/glcorearb.h>

#include <algorithm>

#include "gl/program.h"
#include "glint/port/device_data.h"

namespace glint_gl {
namespace {

template <typename T>
uint32_t storage(const std::vector<T>& data, GLbitfield flags = 0) {
  GLuint b = 0;
  glCreateBuffers(1, &b);
  glNamedBufferStorage(b, GLsizeiptr(std::max<size_t>(data.size() * sizeof(T), 16)), data.data(),
                       flags);
  return b;
}

}  // namespace

GpuPointSearch::GpuPointSearch(EglContext& gl, const glint::mesh::TriangleMesh& mesh)
    : gl_(gl), triangles_count_(mesh.triangle_count()) {
  program_ = build_program(gl, {{GL_COMPUTE_SHADER, glsl_file("points.comp")}});
  const glint::port::SearchArrays a = glint::port::search_arrays(mesh);
  positions_ = storage(a.positions);
  normals_ = storage(a.normals);
  triangles_ = storage(a.triangles);
  readback_.resize(mesh.triangles.size());
  results_ = storage(readback_, GL_DYNAMIC_STORAGE_BIT);
  search_ = storage(std::vector<glint::port::SearchUniforms>(1), GL_DYNAMIC_STORAGE_BIT);
  gl.check("creating the point search's buffers");
}

GpuPointSearch::~GpuPointSearch() {
  glDeleteProgram(program_);
  const GLuint buffers[5] = {positions_, normals_, triangles_, results_, search_};
  glDeleteBuffers(5, buffers);
}

void GpuPointSearch::find_candidates(const glint::highlight::ObjectLight& light,
                                     const glint::highlight::ObjectEye& eye,
                                     const glint::highlight::SpecularPointOptions& options,
                                     std::vector<glint::highlight::PointCandidate>& out) {
  const glint::port::SearchUniforms u =
      glint::port::search_uniforms(light, eye, options, triangles_count_);
  glNamedBufferSubData(search_, 0, sizeof u, &u);
  glUseProgram(program_);
  glBindBufferBase(GL_UNIFORM_BUFFER, 1, search_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, positions_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, normals_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, triangles_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, results_);
  glDispatchCompute(GLuint((triangles_count_ + 63) / 64), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(results_, 0, GLsizeiptr(readback_.size() * sizeof(glm::vec4)),
                          readback_.data());
  gl_.check("the point-search dispatch");
  glint::port::append_candidates(readback_.data(), triangles_count_, out);
}

}  // namespace glint_gl
