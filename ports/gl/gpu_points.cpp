// ports/gl/gpu_points.cpp -- the compute-shader point search (see the header).
#include "gl/gpu_points.h"

#include <GL/glcorearb.h>

#include <algorithm>

#include "gl/program.h"

namespace glint_gl {
namespace {

GlBuffer storage(size_t bytes) {
  GlBuffer b(glCreateBuffers);
  glNamedBufferStorage(b.get(), GLsizeiptr(std::max<size_t>(bytes, 16)), nullptr,
                       GL_DYNAMIC_STORAGE_BIT);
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

const glm::vec4* GpuPointSearch::dispatch(const glint::port::SearchUniforms& search) {
  glNamedBufferSubData(search_.get(), 0, sizeof search, &search);
  glUseProgram(program_.get());
  glBindBufferBase(GL_UNIFORM_BUFFER, 1, search_.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, mesh_.vertex_buffer());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, mesh_.index_buffer());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, results_.get());
  glDispatchCompute(GLuint((triangle_count() + 63) / 64), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(results_.get(), 0, GLsizeiptr(readback_.size() * sizeof(glm::vec4)),
                          readback_.data());
  gl_.check("the point-search dispatch");
  return readback_.data();
}

}  // namespace glint_gl
