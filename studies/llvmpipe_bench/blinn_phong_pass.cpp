// llvmpipe_bench/blinn_phong_pass.cpp -- GL objects, shaders and the draw (see the header).
#include "llvmpipe_bench/blinn_phong_pass.h"

#include "gl/program.h"
#include "glint/port/frame_uniforms.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

namespace llvmpipe_bench {
namespace {

// The port's frame block (include/glint/port/glsl/frame.glsl) with one directional light:
// light_vector[0] the unit direction towards it, light_color[0] its radiance.
const char* const kFragmentShader = R"(
#include "frame.glsl"
layout(location = 0) in vec3 position_world;
layout(location = 1) in vec3 normal_world;
layout(location = 0) out vec4 colour;
void main() {
  vec3 N = normalize(normal_world);
  vec3 L = light_vector[0];
  vec3 V = normalize(eye_world - position_world);
  vec3 halfway = normalize(L + V);
  float n_dot_l = dot(N, L);
  // [N.L > 0]: no highlight on the unlit side (glint/shading/material.h).
  float specular = n_dot_l > 0.0 ? k_s * pow(max(dot(N, halfway), 0.0), shininess) : 0.0;
  vec3 c = k_a * albedo + light_color[0] * (k_d * albedo * max(n_dot_l, 0.0) + specular);
  colour = vec4(c, 1.0);
}
)";

void check_gl(const char* where) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
    throw std::runtime_error(std::string("llvmpipe_bench: GL error ") + std::to_string(error) +
                             " in " + where);
}

}  // namespace

BlinnPhongPass::BlinnPhongPass(glint_gl::EglContext& gl, const glint::mesh::TriangleMesh& mesh,
                               int width, int height)
    : width_(width), height_(height) {
  if (mesh.normals.size() != mesh.positions.size())
    throw std::runtime_error("llvmpipe_bench: mesh " + mesh.source + " has no vertex normals");
  // The port's surface vertex stage (include/glint/port/glsl/surface.vert: world position and
  // normal out, the frame block's matrices in), this pass's own Blinn-Phong fragment stage.
  program_ = glint_gl::build_program(gl, {{GL_VERTEX_SHADER, glint_gl::glsl_file("surface.vert")},
                                          {GL_FRAGMENT_SHADER, kFragmentShader}});
  glCreateBuffers(1, &uniforms_);
  glNamedBufferStorage(uniforms_, sizeof(glint::port::FrameUniforms), nullptr,
                       GL_DYNAMIC_STORAGE_BIT);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, uniforms_);

  mesh_ = std::make_unique<glint_gl::MeshBuffers>(gl, mesh);
  glBindVertexArray(mesh_->vertex_array());

  glGenRenderbuffers(1, &colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width_, height_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width_, height_);
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("llvmpipe_bench: RGBA32F + DEPTH32F framebuffer is incomplete");
  const GLenum draw_buffer = GL_COLOR_ATTACHMENT0;
  glDrawBuffers(1, &draw_buffer);
  check_gl("framebuffer");

  glViewport(0, 0, width_, height_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);
  glClearColor(0, 0, 0, 0);
  glClearDepth(1.0);
  glUseProgram(program_.get());
  check_gl("state");
}

BlinnPhongPass::~BlinnPhongPass() {
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteRenderbuffers(1, &colour_);
  glDeleteRenderbuffers(1, &depth_);
  glDeleteBuffers(1, &uniforms_);
}

void BlinnPhongPass::set_scene(const glm::dmat4& world_from_object, const Camera& camera,
                               const DirectionalLight& light, const BlinnPhongMaterial& material) {
  // Matrices in double, handed to GL as float (as glint's vertex stage does).
  const glm::dmat4 view_from_world = glm::lookAt(camera.eye, camera.target, camera.up);
  const glm::dmat4 clip_from_view =
      glm::perspective(glm::radians(camera.fov_y_degrees), static_cast<double>(width_) / height_,
                       camera.near, camera.far);
  const glm::dmat4 clip_from_world_d = clip_from_view * view_from_world;
  const glm::dmat3 normal = glm::transpose(glm::inverse(glm::dmat3(world_from_object)));
  glint::port::FrameUniforms u;
  u.clip_from_object = glm::mat4(clip_from_world_d * world_from_object);
  u.world_from_object = glm::mat4(world_from_object);
  for (int k = 0; k < 3; ++k) u.normal_from_object[k] = glm::vec4(glm::vec3(normal[k]), 0.0f);
  u.light_count = 1;
  u.light_vector[0].value = glm::vec3(glm::normalize(light.to_light));
  u.light_color[0].value = glm::vec3(light.radiance);
  u.eye_world = glm::vec3(camera.eye);
  u.albedo = glm::vec3(material.albedo);
  u.k_a = static_cast<float>(material.k_a);
  u.k_d = static_cast<float>(material.k_d);
  u.k_s = static_cast<float>(material.k_s);
  u.shininess = static_cast<float>(material.shininess);
  glNamedBufferSubData(uniforms_, 0, sizeof u, &u);
  check_gl("uniforms");
}

void BlinnPhongPass::draw() {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDrawElements(GL_TRIANGLES, mesh_->index_count(), GL_UNSIGNED_INT, nullptr);
}

std::vector<float> BlinnPhongPass::read_rgba() const {
  std::vector<float> bottom_up(static_cast<size_t>(width_) * height_ * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, bottom_up.data());
  check_gl("glReadPixels");
  std::vector<float> top_down(bottom_up.size());
  const size_t row = static_cast<size_t>(width_) * 4;
  for (int y = 0; y < height_; ++y)
    std::copy_n(bottom_up.begin() + static_cast<std::ptrdiff_t>(y * row), row,
                top_down.begin() + static_cast<std::ptrdiff_t>((height_ - 1 - y) * row));
  return top_down;
}

}  // namespace llvmpipe_bench
