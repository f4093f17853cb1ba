// ports/gl/gpu_points.cpp -- the compute-shader point search (see the header).
#include "gl/gpu_points.h"

#include <GL/glcorearb.h>

#include <algorithm>

#include "gl/program.h"
#include "glint/port/device_data.h"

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
    : gl_(gl), triangles_count_(mesh.index_count() / 3), mesh_(mesh) {
  program_ = build_program(gl, {{GL_COMPUTE_SHADER, glsl_file("points.comp")}});
  readback_.resize(size_t(triangles_count_));
  results_ = storage(readback_.size() * sizeof(glm::vec4));
  search_ = storage(sizeof(glint::port::SearchUniforms));
  gl.check("creating the point search's buffers");
}

GpuPointSearch::~GpuPointSearch() {
  glDeleteProgram(program_);
  const GLuint buffers[2] = {results_, search_};
  glDeleteBuffers(2, buffers);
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
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, mesh_.vertex_buffer());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, mesh_.index_buffer());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, results_);
  glDispatchCompute(GLuint((triangles_count_ + 63) / 64), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(results_, 0, GLsizeiptr(readback_.size() * sizeof(glm::vec4)),
                          readback_.data());
  gl_.check("the point-search dispatch");
  glint::port::append_candidates(readback_.data(), triangles_count_, out);
}

}  // namespace glint_gl
