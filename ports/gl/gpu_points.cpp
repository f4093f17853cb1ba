// ports/gl/gpu_points.cpp -- the compute-shader point search (see the header).
#include "gl/gpu_points.h"

#include <GL/glcorearb.h>

#include <algorithm>

#include <glm/vec3.hpp>

#include "gl/glsl_library.h"
#include "gl/program.h"

namespace glint_gl {
namespace {

const char* const kPointSearch = R"(
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Positions { vec4 position[]; };
layout(std430, binding = 1) readonly buffer Normals { vec4 normal[]; };
layout(std430, binding = 2) readonly buffer Triangles { ivec4 triangle[]; };
// Per triangle: alpha, beta, relative residual, 1 when it is a candidate (else 0).
layout(std430, binding = 3) writeonly buffer Results { vec4 result[]; };
uniform int triangle_count;
uniform int light_point;   // 1: light_vector is a position; 0: the direction towards it
uniform vec3 light_vector;
uniform int eye_orthographic;
uniform vec3 eye_vector;   // the eye position, or (orthographic) the direction towards it
uniform float eps, max_relative_residual, rank_threshold;

void main() {
  int t = int(gl_GlobalInvocationID.x);
  if (t >= triangle_count) return;
  vec3 x[3], n[3];
  for (int k = 0; k < 3; ++k) {
    x[k] = position[triangle[t][k]].xyz;
    n[k] = normal[triangle[t][k]].xyz;
  }
  result[t] = point_candidate(x, n, light_point != 0, light_vector, eye_orthographic != 0,
                              eye_vector, eps, max_relative_residual, rank_threshold);
}
)";

uint32_t storage(const void* data, size_t bytes, GLbitfield flags) {
  GLuint b = 0;
  glCreateBuffers(1, &b);
  glNamedBufferStorage(b, GLsizeiptr(std::max<size_t>(bytes, 16)), data, flags);
  return b;
}

}  // namespace

GpuPointSearch::GpuPointSearch(EglContext& gl, const glint::mesh::TriangleMesh& mesh)
    : gl_(gl), triangles_count_(mesh.triangle_count()) {
  program_ =
      build_program(gl, {{GL_COMPUTE_SHADER, std::string(kSharedPointSearch) + kPointSearch}});
  std::vector<float> p, n;
  for (size_t v = 0; v < mesh.positions.size(); ++v)
    for (int k = 0; k < 4; ++k) {
      p.push_back(k < 3 ? float(mesh.positions[v][k]) : 1.0f);
      n.push_back(k < 3 ? float(mesh.normals[v][k]) : 0.0f);
    }
  std::vector<int32_t> t;
  for (const auto& tri : mesh.triangles) t.insert(t.end(), {tri[0], tri[1], tri[2], 0});
  positions_ = storage(p.data(), p.size() * sizeof(float), 0);
  normals_ = storage(n.data(), n.size() * sizeof(float), 0);
  triangles_ = storage(t.data(), t.size() * sizeof(int32_t), 0);
  results_ = storage(nullptr, mesh.triangles.size() * 4 * sizeof(float), GL_DYNAMIC_STORAGE_BIT);
  readback_.resize(mesh.triangles.size() * 4);
  gl.check("creating the point search's buffers");
}

GpuPointSearch::~GpuPointSearch() {
  glDeleteProgram(program_);
  const GLuint buffers[4] = {positions_, normals_, triangles_, results_};
  glDeleteBuffers(4, buffers);
}

void GpuPointSearch::find_candidates(const glint::highlight::ObjectLight& light,
                                     const glint::highlight::ObjectEye& eye,
                                     const glint::highlight::SpecularPointOptions& options,
                                     std::vector<glint::highlight::PointCandidate>& out) {
  using glint::highlight::LightKind;
  const int32_t nf = triangles_count_;
  glUseProgram(program_);
  const auto at = [&](const char* name) { return glGetUniformLocation(program_, name); };
  bool point = false;
  switch (light.kind) {
    case LightKind::kDirectional:
      break;
    case LightKind::kPoint:
      point = true;
      break;
  }
  const glm::vec3 lv(point ? light.position : light.direction);
  const glm::vec3 ev(eye.orthographic ? eye.direction : eye.position);
  glUniform1i(at("triangle_count"), nf);
  glUniform1i(at("light_point"), point ? 1 : 0);
  glUniform3f(at("light_vector"), lv.x, lv.y, lv.z);
  glUniform1i(at("eye_orthographic"), eye.orthographic ? 1 : 0);
  glUniform3f(at("eye_vector"), ev.x, ev.y, ev.z);
  glUniform1f(at("eps"), float(options.barycentric_eps));
  glUniform1f(at("max_relative_residual"), float(options.max_relative_residual));
  glUniform1f(at("rank_threshold"), float(options.rank_threshold));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, positions_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, normals_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, triangles_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, results_);
  glDispatchCompute(GLuint((nf + 63) / 64), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(results_, 0, GLsizeiptr(readback_.size() * sizeof(float)),
                          readback_.data());
  gl_.check("the point-search dispatch");
  // The candidates in triangle order, as glint's solves hand them on.
  for (int32_t t = 0; t < nf; ++t) {
    const float* r = &readback_[size_t(t) * 4];
    if (r[3] == 1.0f) out.push_back({t, r[0], r[1], r[2], false});
  }
}

}  // namespace glint_gl
