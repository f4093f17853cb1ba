// ports/gl/gpu_points.cpp -- the compute-shader point search and its CPU epilogue (see the
// header).
#include "gl/gpu_points.h"

#include <GL/glcorearb.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "glint/curvature/line_field.h"

namespace glint_gl {
namespace {

const char* const kPointSearch = R"(#version 450 core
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
  result[t] = vec4(0.0);
  vec3 d[3];
  float d_max = 0.0;
  for (int k = 0; k < 3; ++k) {
    int v = triangle[t][k];
    vec3 x = position[v].xyz;
    vec3 l = light_point != 0 ? normalize(light_vector - x) : normalize(light_vector);
    vec3 e = eye_orthographic != 0 ? normalize(eye_vector) : normalize(eye_vector - x);
    vec3 s = l + e;
    if (length(s) < 1e-6) return;  // H undefined: the light straight behind
    d[k] = normal[v].xyz - normalize(s);
    d_max = max(d_max, length(d[k]));
  }
  vec3 a0 = d[0] - d[2], a1 = d[1] - d[2], b = -d[2];
  float scale = max(length(a0), length(a1));
  if (!(scale > 1e-6)) return;
  a0 /= scale;
  a1 /= scale;
  vec3 bs = b / scale;
  // Column-pivoted QR of [a0 a1]: the longer column first.
  bool swapped = length(a1) > length(a0);
  vec3 c0 = swapped ? a1 : a0, c1 = swapped ? a0 : a1;
  float r00 = length(c0);
  vec3 q0 = c0 / r00;
  float r01 = dot(q0, c1);
  vec3 w = c1 - r01 * q0;
  float r11 = length(w);
  if (!(r11 > rank_threshold * r00)) return;
  vec3 q1 = w / r11;
  float y1 = dot(q1, bs) / r11;
  float y0 = (dot(q0, bs) - r01 * y1) / r00;
  float alpha = swapped ? y1 : y0, beta = swapped ? y0 : y1;
  float residual = length(alpha * (d[0] - d[2]) + beta * (d[1] - d[2]) - b);
  float relative = d_max > 0.0 ? residual / d_max : 0.0;
  if (isnan(alpha) || isnan(beta) || isinf(alpha) || isinf(beta)) return;
  if (relative > max_relative_residual) return;
  float gamma = 1.0 - alpha - beta;
  float lo = -eps, hi = 1.0 + eps;
  if (alpha < lo || beta < lo || gamma < lo || alpha > hi || beta > hi || gamma > hi) return;
  result[t] = vec4(alpha, beta, relative, 1.0);
}
)";

uint32_t storage(const void* data, size_t bytes, GLbitfield flags) {
  GLuint b = 0;
  glCreateBuffers(1, &b);
  glNamedBufferStorage(b, GLsizeiptr(std::max<size_t>(bytes, 16)), data, flags);
  return b;
}

double mean_edge_length(const glint::mesh::TriangleMesh& mesh, int32_t t) {
  const auto& tri = mesh.triangles[size_t(t)];
  const glm::dvec3 &a = mesh.positions[size_t(tri[0])], &b = mesh.positions[size_t(tri[1])],
                   &c = mesh.positions[size_t(tri[2])];
  return (glm::distance(a, b) + glm::distance(b, c) + glm::distance(c, a)) / 3.0;
}

bool share_vertex(const std::array<int32_t, 3>& s, const std::array<int32_t, 3>& t) {
  for (int32_t a : s)
    for (int32_t b : t)
      if (a == b) return true;
  return false;
}

glm::dvec3 unit_towards_light(const glint::highlight::ObjectLight& light, const glm::dvec3& x) {
  using glint::highlight::LightKind;
  const glm::dvec3 v = light.kind == LightKind::kPoint ? light.position - x : light.direction;
  const double n = glm::length(v);
  return n > 0 ? v / n : glm::dvec3(0.0);
}

glm::dvec3 unit_towards_eye(const glint::highlight::ObjectEye& eye, const glm::dvec3& x) {
  const glm::dvec3 v = eye.orthographic ? eye.direction : eye.position - x;
  const double n = glm::length(v);
  return n > 0 ? v / n : glm::dvec3(0.0);
}

}  // namespace

GpuPointSearch::GpuPointSearch(EglContext& gl, const glint::mesh::TriangleMesh& mesh)
    : gl_(gl), mesh_(mesh) {
  const GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
  glShaderSource(shader, 1, &kPointSearch, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[4096] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    gl.errors_.clear();
    throw GlError(std::string("point-search compute shader: ") + log);
  }
  program_ = glCreateProgram();
  glAttachShader(program_, shader);
  glLinkProgram(program_);
  glDeleteShader(shader);
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) throw GlError("point-search compute program failed to link");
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

std::vector<glint::highlight::SpecularPoint> GpuPointSearch::find(
    const glint::highlight::PrincipalFrames& frames, const glint::highlight::ObjectLight& light,
    const glint::highlight::ObjectEye& eye, const glint::highlight::SpecularPointOptions& options) {
  using glint::highlight::LightKind;
  using glint::highlight::SpecularPoint;
  const int32_t nf = mesh_.triangle_count();
  glUseProgram(program_);
  const auto at = [&](const char* name) { return glGetUniformLocation(program_, name); };
  const bool point = light.kind == LightKind::kPoint;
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

  // Candidates in triangle order; merge with an earlier one of a triangle sharing a vertex.
  std::vector<SpecularPoint> kept;
  for (int32_t t = 0; t < nf; ++t) {
    const float* r = &readback_[size_t(t) * 4];
    if (r[3] != 1.0f) continue;
    SpecularPoint p;
    p.triangle = t;
    p.alpha = r[0];
    p.beta = r[1];
    p.gamma = 1.0 - p.alpha - p.beta;
    p.relative_residual = r[2];
    const auto& tri = mesh_.triangles[size_t(t)];
    p.position = p.alpha * mesh_.positions[size_t(tri[0])] +
                 p.beta * mesh_.positions[size_t(tri[1])] +
                 p.gamma * mesh_.positions[size_t(tri[2])];
    bool merged = false;
    for (SpecularPoint& q : kept) {
      if (!share_vertex(mesh_.triangles[size_t(q.triangle)], tri)) continue;
      const double tol = options.merge_tolerance * 0.5 *
                         (mean_edge_length(mesh_, t) + mean_edge_length(mesh_, q.triangle));
      if (glm::distance(q.position, p.position) <= tol) {
        ++q.merged;
        merged = true;
        break;
      }
    }
    if (!merged) kept.push_back(p);
  }

  // The frame at each point, then the facing test.
  std::vector<SpecularPoint> points;
  for (SpecularPoint& p : kept) {
    const auto& tri = mesh_.triangles[size_t(p.triangle)];
    const double w[3] = {p.alpha, p.beta, p.gamma};
    glm::dvec3 nrm(0.0);
    double kmax = 0, kmin = 0;
    for (int k = 0; k < 3; ++k) {
      nrm += w[k] * mesh_.normals[size_t(tri[k])];
      kmax += w[k] * frames.kappa_max[size_t(tri[k])];
      kmin += w[k] * frames.kappa_min[size_t(tri[k])];
    }
    const double ln = glm::length(nrm);
    if (!(ln > 1e-12)) continue;
    nrm /= ln;
    const glm::dvec3 dirs[3] = {frames.e_max[size_t(tri[0])], frames.e_max[size_t(tri[1])],
                                frames.e_max[size_t(tri[2])]};
    glm::dvec3 e = glint::curvature::average_tangent_directions(dirs, w, nrm);
    if (e == glm::dvec3(0.0)) {  // undefined: the heaviest vertex's, projected
      const int k = (w[0] >= w[1] && w[0] >= w[2]) ? 0 : (w[1] >= w[2] ? 1 : 2);
      e = frames.e_max[size_t(tri[k])] - glm::dot(frames.e_max[size_t(tri[k])], nrm) * nrm;
      e = glm::normalize(e);
    }
    p.normal = nrm;
    p.e_max = e;
    p.e_min = glm::cross(nrm, e);
    p.kappa_max = std::max(kmax, kmin);
    p.kappa_min = std::min(kmax, kmin);
    const glm::dvec3 v = unit_towards_eye(eye, p.position),
                     l = unit_towards_light(light, p.position);
    if (!(glm::dot(p.normal, v) > 0) || !(glm::dot(p.normal, l) > 0)) continue;
    const glm::dvec3 s = l + v;
    p.halfway = glm::length(s) > 0 ? s / glm::length(s) : glm::dvec3(0.0);
    p.n_dot_h = glm::dot(p.normal, p.halfway);
    points.push_back(p);
  }
  return points;
}

}  // namespace glint_gl
