// ports/gl/gpu_points.cpp -- the compute-shader point search (see the header).
#include "gl/gpu_points.h"

#include <GL/glcorearb.h>

#include <algorithm>

#include "gl/program.h"

namespace glint_gl {
namespace {

uint32_t storage(size_t bytes) {
  GLuint b = 0;
  glCreateBuffers(1, &b);
  glNamedBufferStorage(b, GLsizeiptr(std::max<size_t>(bytes, 16)), nullptr, GL_DYNAMIC_STORAGE_BIT);
  return b;
}

}  // namespace

GpuPointSearch::GpuPointSearch(EglContext& gl, const MeshBuffers& mesh)
    : DevicePointSearch(mesh.index_count() / 3), gl_(gl), mesh_(mesh) {
  program_ = build_program(gl, {{GL_COMPUTE_SHADER, glsl_file("points.comp")}});
  readback_.resize(size_t(triangle_count()));
  results_ = storage(readback_.size() * sizeof(glm::vec4));
  search_ = storage(sizeof(glint::port::SearchUniforms));
  gl.check("creating the point search's buffers");
}

GpuPointSearch::~GpuPointSearch() {
  glDeleteProgram(program_);
  const GLuint buffers[2] = {results_, search_};
  glDeleteBuffers(2, buffers);
}

const glm::vec4* GpuPointSearch::dispatch(const glint::port::SearchUniforms& search) {
  glNamedBufferSubData(search_, 0, sizeof search, &search);
  glUseProgram(program_);
  glBindBufferBase(GL_UNIFORM_BUFFER, 1, search_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, mesh_.vertex_buffer());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, mesh_.index_buffer());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, results_);
  glDispatchCompute(GLuint((triangle_count() + 63) / 64), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(results_, 0, GLsizeiptr(readback_.size() * sizeof(glm::vec4)),
                          readback_.data());
  gl_.check("the point-search dispatch");
  return readback_.data();
}

}  // namespace glint_gl
