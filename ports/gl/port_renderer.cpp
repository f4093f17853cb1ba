// ports/gl/port_renderer.cpp -- GL objects, the frame's matrices, the draws (see the header).
#include "gl/port_renderer.h"

#include <GL/glcorearb.h>

#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "gl/gpu_points.h"
#include "gl/program.h"
#include "gl/shaders.h"
#include "glint/highlight/projector_set.h"
#include "glint/port/device_data.h"
#include "glint/port/frame_uniforms.h"
#include "glint/port/projector.h"
#include "glint/raster/pipeline.h"
#include "glint/raster/sampler.h"
#include "glint/shading/material.h"

namespace glint_gl {
namespace {

// This build's fault or variant (cmake/GlintPort.cmake) as a GLSL #define, the same in
// every stage: a compile definition of its executable, never a run-time option.
#ifdef GLINT_PORT_SWITCH
const char* const kSwitchDefine = "#define " GLINT_PORT_SWITCH "\n";
#else
const char* const kSwitchDefine = "";
#endif

GlProgram link(EglContext& gl, const std::string& vertex, const std::string& fragment) {
  return build_program(gl, {{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, fragment}},
                       kSwitchDefine);
}

GLint at(GLuint program, const char* name) { return glGetUniformLocation(program, name); }

// The colour targets' format. GLINT_GL_VARIANT_HALF_TARGET: RGBA16F, as most GPU ports
// render (every value rounded to half, blended and resolved there); read back as float, so
// the image holds the target's half values exactly.
#if defined(GLINT_GL_VARIANT_HALF_TARGET)
constexpr GLenum kColourFormat = GL_RGBA16F;
#elif defined(GLINT_GL_FAULT_TARGET_RGBA8)
constexpr GLenum kColourFormat = GL_RGBA8;  // fault: an 8-bit UNORM target (clamped, 1/255)
#else
constexpr GLenum kColourFormat = GL_RGBA32F;
#endif

}  // namespace

PortRenderer::PortRenderer(EglContext& gl, const glint::port::FrameSource& source)
    : SceneRenderer(source), gl_(gl), mesh_(gl, source.prepared().mesh) {
  switch (scene().material.model) {
    case glint::shading::ShadingModel::kPhong:
      program_ = link(gl, glsl_file("surface.vert"), glsl_file("phong.frag"));
      break;
    case glint::shading::ShadingModel::kGouraud:
      program_ = link(gl, glsl_file("gouraud.vert"), glsl_file("gouraud.frag"));
      break;
    case glint::shading::ShadingModel::kCartoon:
      program_ = link(gl, glsl_file("surface.vert"), glsl_file("cartoon.frag"));
      break;
  }
  resolve_program_ = link(gl, kFullScreenVertex, kResolveFragment);
  if (scene().highlights) {
    adopt_point_search(std::make_unique<GpuPointSearch>(gl, mesh_));
    highlight_program_ = link(gl, glsl_file("highlight.vert"), glsl_file("highlight.frag"));
    // The highlight texture as glint prepared it: linear, premultiplied RGBA, row 0 at the
    // top, which is GL's t = 0 row as uploaded; eq. 9's v = 0 is that top row.
    const glint::raster::Texture& t = prepared().highlights->texture;
    const std::vector<float> texels = glint::port::highlight_texels(prepared());
    highlight_texture_ = GlTexture(create_texture_2d);
    glTextureStorage2D(highlight_texture_.get(), 1, GL_RGBA32F, t.width, t.height);
    glTextureSubImage2D(highlight_texture_.get(), 0, 0, 0, t.width, t.height, GL_RGBA, GL_FLOAT,
                        texels.data());
#ifdef GLINT_GL_FAULT_FILTER_NEAREST
    const GLint filter = GL_NEAREST;  // fault: point sampling, not bilinear
#else
    const GLint filter = GL_LINEAR;
#endif
    for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER})
      glTextureParameteri(highlight_texture_.get(), p, filter);
    for (GLenum p : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T})
      glTextureParameteri(highlight_texture_.get(), p, GL_CLAMP_TO_BORDER);
    const float border[4] = {0, 0, 0, 0};
    glTextureParameterfv(highlight_texture_.get(), GL_TEXTURE_BORDER_COLOR, border);
    gl.check("creating the highlight texture");
  }

  glNamedBufferStorage(uniforms_.get(), sizeof(glint::port::FrameUniforms), nullptr,
                       GL_DYNAMIC_STORAGE_BIT);
  gl.check("creating the frame's uniform buffer");
}

void PortRenderer::ensure_targets(int width, int height) {
  if (width == target_width_ && height == target_height_) return;
  const int ss = scene().image.samples;
  colour_ = GlTexture(create_texture_2d);
  glTextureStorage2D(colour_.get(), 1, kColourFormat, width * ss, height * ss);
  depth_ = GlTexture(create_texture_2d);
  glTextureStorage2D(depth_.get(), 1, GL_DEPTH_COMPONENT32F, width * ss, height * ss);
  fbo_ = GlFramebuffer(glCreateFramebuffers);
  glNamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT0, colour_.get(), 0);
  glNamedFramebufferTexture(fbo_.get(), GL_DEPTH_ATTACHMENT, depth_.get(), 0);
  if (glCheckNamedFramebufferStatus(fbo_.get(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("the colour + DEPTH32F framebuffer is incomplete");
  if (ss > 1) {
    resolved_colour_ = GlTexture(create_texture_2d);
    glTextureStorage2D(resolved_colour_.get(), 1, kColourFormat, width, height);
    resolved_fbo_ = GlFramebuffer(glCreateFramebuffers);
    glNamedFramebufferTexture(resolved_fbo_.get(), GL_COLOR_ATTACHMENT0, resolved_colour_.get(), 0);
    if (glCheckNamedFramebufferStatus(resolved_fbo_.get(), GL_FRAMEBUFFER) !=
        GL_FRAMEBUFFER_COMPLETE)
      throw GlError("the resolve framebuffer is incomplete");
  }
  target_width_ = width;
  target_height_ = height;
  gl_.check("creating the frame's targets");
}

void PortRenderer::draw_highlights(const glint::port::Frame& frame) {
  const glint::scene::HighlightDesc& desc = *scene().highlights;
  // One index range per projector, its kept triangles in increasing order.
  glint::port::highlight_indices(prepared().mesh, frame.projectors, &highlight_indices_);
  if (highlight_indices_.empty()) return;
  // New storage every frame, of its size (streaming: the driver keeps the old until drawn).
  glNamedBufferData(highlight_index_buffer_.get(),
                    GLsizeiptr(highlight_indices_.size() * sizeof(uint32_t)),
                    highlight_indices_.data(), GL_STREAM_DRAW);
  glVertexArrayElementBuffer(mesh_.vertex_array(), highlight_index_buffer_.get());

  glUseProgram(highlight_program_.get());
  glBindTextureUnit(0, highlight_texture_.get());
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  switch (desc.blend) {
    case glint::raster::BlendMode::kPremultipliedOver:  // dst = src + (1 - src.a) dst
      glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      break;
    case glint::raster::BlendMode::kAdd:
#ifdef GLINT_GL_FAULT_ADD_AS_OVER
      glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // fault: "add" drawn as over
#else
      glBlendFunc(GL_ONE, GL_ONE);
#endif
      break;
    case glint::raster::BlendMode::kReplace:
      break;  // refused before any device work (port/limits.h)
  }
  size_t first = 0;
  for (const auto& hp : frame.projectors) {
    const size_t count = hp.triangles.size() * 3;
    if (count == 0) continue;
    const glm::dmat4 projector = glint::port::clip_from_object(hp.projector);
#ifdef GLINT_GL_FAULT_INTENSITY_IGNORED
    const glm::vec3 tint = desc.color * frame.inputs.lights[size_t(hp.light)].world.color;
#else
    const glm::vec3 tint =
        desc.color * frame.inputs.lights[size_t(hp.light)].world.color * desc.intensity;
#endif
    glUniformMatrix4fv(at(highlight_program_.get(), "projector_clip_from_object"), 1, GL_FALSE,
                       glm::value_ptr(glm::mat4(projector)));
    glUniform4fv(at(highlight_program_.get(), "tint"), 1, glm::value_ptr(glm::vec4(tint, 1.0f)));
    glDrawElements(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(first * sizeof(uint32_t)));
    first += count;
  }
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glVertexArrayElementBuffer(mesh_.vertex_array(), mesh_.index_buffer());
  gl_.check("the highlight passes");
}

// The frame's uniform block (the kit's, port/frame_uniforms.h), changed by two fault builds,
// and the target's size, which only the snap4 variant and the half-pixel fault read.
void PortRenderer::set_uniforms(const glint::port::Frame& frame) {
  const glint::render::FrameInputs& in = frame.inputs;
  glint::port::FrameUniforms u = glint::port::frame_uniforms(scene(), in);
#ifdef GLINT_GL_FAULT_LIGHT_COLOUR_IGNORED
  for (auto& c : u.light_color) c.value = glm::vec3(1.0f);  // fault: every light white
#endif
#ifdef GLINT_GL_FAULT_ORTHO_VIEW_NEGATED
  u.to_eye = -u.to_eye;  // fault: the orthographic view direction away from the eye
#endif
  glNamedBufferSubData(uniforms_.get(), 0, sizeof u, &u);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, uniforms_.get());
  const glm::vec2 target_size(float(in.width * scene().image.samples),
                              float(in.height * scene().image.samples));
  for (uint32_t program : {highlight_program_.get(), program_.get()})
    if (program != 0)
      glProgramUniform2fv(program, at(program, "target_size"), 1, glm::value_ptr(target_size));
  gl_.check("setting the frame's uniforms");
}

void PortRenderer::render(const glint::port::Frame& frame) {
  const int width = frame.inputs.width, height = frame.inputs.height;
  ensure_targets(width, height);
  const int ss = scene().image.samples;
  set_uniforms(frame);

  // Base pass into the (supersampled) target.
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
  glViewport(0, 0, width * ss, height * ss);
#ifdef GLINT_GL_FAULT_DEPTH_RANGE
  glClipControl(GL_UPPER_LEFT, GL_NEGATIVE_ONE_TO_ONE);  // fault: OpenGL's default depth range
#else
  glClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE);
#endif
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glDisable(GL_BLEND);
  const glm::vec4 bg = scene().image.background;
  glClearColor(bg.r, bg.g, bg.b, bg.a);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glBindVertexArray(mesh_.vertex_array());
#ifdef GLINT_GL_FAULT_PASS_ORDER  // fault: the highlight passes drawn before the base pass
  if (scene().highlights) draw_highlights(frame);
#endif
  glUseProgram(program_.get());
  glDrawElements(GL_TRIANGLES, mesh_.index_count(), GL_UNSIGNED_INT, nullptr);
  gl_.check("the base pass");
#ifndef GLINT_GL_FAULT_PASS_ORDER
  if (scene().highlights) draw_highlights(frame);
#endif

  if (ss > 1) {
    glBindFramebuffer(GL_FRAMEBUFFER, resolved_fbo_.get());
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(resolve_program_.get());
    glBindTextureUnit(0, colour_.get());
    glUniform1i(at(resolve_program_.get(), "factor"), ss);
    glBindVertexArray(empty_vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    gl_.check("the resolve pass");
  }
  glFinish();
}

void PortRenderer::read_back(glint::image::Image& image) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER,
                    scene().image.samples > 1 ? resolved_fbo_.get() : fbo_.get());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_FLOAT, image.pixels.data());
  gl_.check("reading the frame back");
}

}  // namespace glint_gl
