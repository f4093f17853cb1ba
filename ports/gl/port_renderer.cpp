// ports/gl/port_renderer.cpp -- GL objects, the frame's matrices, the draws (see the header).
#include "gl/port_renderer.h"

#include <GL/glcorearb.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "gl/glsl_library.h"
#include "gl/program.h"
#include "gl/shaders.h"
#include "glint/highlight/projector_set.h"
#include "glint/port/device_data.h"
#include "glint/port/projector.h"
#include "glint/raster/pipeline.h"
#include "glint/raster/sampler.h"
#include "glint/shading/material.h"

namespace glint_gl {
namespace {

using Clock = std::chrono::steady_clock;
double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// The fault builds' and the correct-port variants' GLSL switches (compile definitions of
// their executables, never a run-time option; gl/shaders.h says what each variant does).
const char* const kFaultDefines =
    ""
#ifdef GLINT_GL_VARIANT_FILTER8
    "#define VARIANT_FILTER8\n"
#endif
#ifdef GLINT_GL_VARIANT_SPEC_PRECISION
    "#define VARIANT_SPEC_PRECISION\n"
#endif
#ifdef GLINT_GL_VARIANT_FMA
    "#define VARIANT_FMA\n"
#endif
#ifdef GLINT_GL_VARIANT_SNAP4
    "#define VARIANT_SNAP4\n"
#endif
#ifdef GLINT_GL_FAULT_NOPERSPECTIVE
    "#define FAULT_NOPERSPECTIVE\n"
#endif
#ifdef GLINT_GL_FAULT_V_NOT_FLIPPED
    "#define FAULT_V_NOT_FLIPPED\n"
#endif
#ifdef GLINT_GL_FAULT_TEXEL_CENTRE
    "#define FAULT_TEXEL_CENTRE\n"
#endif
#ifdef GLINT_GL_FAULT_GOURAUD_NOPERSPECTIVE
    "#define FAULT_GOURAUD_NOPERSPECTIVE\n"
#endif
#ifdef GLINT_GL_FAULT_RESOLVE_FIRST_SAMPLE
    "#define FAULT_RESOLVE_FIRST_SAMPLE\n"
#endif
    ;

uint32_t link(EglContext& gl, const std::string& vertex, const std::string& fragment) {
  return build_program(gl, {{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, fragment}},
                       kFaultDefines);
}

GLint at(uint32_t program, const char* name) { return glGetUniformLocation(program, name); }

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

PortRenderer::PortRenderer(EglContext& gl, const glint::scene::Scene& scene,
                           const glint::render::PreparedScene& prepared)
    : gl_(gl), scene_(scene), prepared_(prepared), mesh_(gl, prepared.mesh) {
  const glint::mesh::TriangleMesh& mesh = prepared.mesh;
  const std::string lighting = std::string(kLightingGlsl) + kSharedLighting;
  const std::string clip = kClipPosition;
  switch (scene.material.model) {
    case glint::shading::ShadingModel::kPhong:
      program_ = link(gl, clip + kSurfaceVertex, lighting + kPhongFragment);
      break;
    case glint::shading::ShadingModel::kGouraud:
      program_ = link(gl, clip + lighting + kGouraudVertex, kGouraudFragment);
      break;
    case glint::shading::ShadingModel::kCartoon:
      program_ = link(gl, clip + kSurfaceVertex, lighting + kCartoonFragment);
      break;
  }
  resolve_program_ = link(gl, kFullScreenVertex, kResolveFragment);
  if (scene.highlights) {
    points_ = std::make_unique<GpuPointSearch>(gl, mesh);
    highlight_program_ = link(gl, clip + kHighlightVertex, kHighlightFragment);
    // The highlight texture as glint prepared it: linear, premultiplied RGBA, row 0 at the
    // top, which is GL's t = 0 row as uploaded; eq. 9's v = 0 is that top row.
    const glint::raster::Texture& t = prepared.highlights->texture;
    const std::vector<float> texels = glint::port::highlight_texels(prepared);
    glCreateTextures(GL_TEXTURE_2D, 1, &highlight_texture_);
    glTextureStorage2D(highlight_texture_, 1, GL_RGBA32F, t.width, t.height);
    glTextureSubImage2D(highlight_texture_, 0, 0, 0, t.width, t.height, GL_RGBA, GL_FLOAT,
                        texels.data());
#ifdef GLINT_GL_FAULT_FILTER_NEAREST
    const GLint filter = GL_NEAREST;  // fault: point sampling, not bilinear
#else
    const GLint filter = GL_LINEAR;
#endif
    glTextureParameteri(highlight_texture_, GL_TEXTURE_MIN_FILTER, filter);
    glTextureParameteri(highlight_texture_, GL_TEXTURE_MAG_FILTER, filter);
    glTextureParameteri(highlight_texture_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTextureParameteri(highlight_texture_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float border[4] = {0, 0, 0, 0};
    glTextureParameterfv(highlight_texture_, GL_TEXTURE_BORDER_COLOR, border);
    glCreateBuffers(1, &highlight_index_buffer_);
    gl.check("creating the highlight texture");
  }

  glCreateVertexArrays(1, &empty_vao_);
  gl.check("creating the mesh buffers");
}

PortRenderer::~PortRenderer() {
  glDeleteProgram(program_);
  glDeleteProgram(resolve_program_);
  glDeleteProgram(highlight_program_);
  glDeleteTextures(1, &highlight_texture_);
  glDeleteBuffers(1, &highlight_index_buffer_);
  glDeleteVertexArrays(1, &empty_vao_);
  glDeleteFramebuffers(1, &fbo_);
  glDeleteFramebuffers(1, &resolved_fbo_);
  glDeleteTextures(1, &colour_);
  glDeleteTextures(1, &depth_);
  glDeleteTextures(1, &resolved_colour_);
}

void PortRenderer::ensure_targets(int width, int height) {
  if (width == target_width_ && height == target_height_) return;
  glDeleteFramebuffers(1, &fbo_);
  glDeleteFramebuffers(1, &resolved_fbo_);
  glDeleteTextures(1, &colour_);
  glDeleteTextures(1, &depth_);
  glDeleteTextures(1, &resolved_colour_);
  fbo_ = resolved_fbo_ = colour_ = depth_ = resolved_colour_ = 0;
  const int ss = scene_.image.samples;
  glCreateTextures(GL_TEXTURE_2D, 1, &colour_);
  glTextureStorage2D(colour_, 1, kColourFormat, width * ss, height * ss);
  glCreateTextures(GL_TEXTURE_2D, 1, &depth_);
  glTextureStorage2D(depth_, 1, GL_DEPTH_COMPONENT32F, width * ss, height * ss);
  glCreateFramebuffers(1, &fbo_);
  glNamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0, colour_, 0);
  glNamedFramebufferTexture(fbo_, GL_DEPTH_ATTACHMENT, depth_, 0);
  if (glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("the colour + DEPTH32F framebuffer is incomplete");
  if (ss > 1) {
    glCreateTextures(GL_TEXTURE_2D, 1, &resolved_colour_);
    glTextureStorage2D(resolved_colour_, 1, kColourFormat, width, height);
    glCreateFramebuffers(1, &resolved_fbo_);
    glNamedFramebufferTexture(resolved_fbo_, GL_COLOR_ATTACHMENT0, resolved_colour_, 0);
    if (glCheckNamedFramebufferStatus(resolved_fbo_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw GlError("the resolve framebuffer is incomplete");
  }
  target_width_ = width;
  target_height_ = height;
  gl_.check("creating the frame's targets");
}

void PortRenderer::draw_highlights(const glint::port::Frame& frame) {
  const glint::scene::HighlightDesc& desc = *scene_.highlights;
  const glint::mesh::TriangleMesh& mesh = prepared_.mesh;
  // One index range per projector, its kept triangles in increasing order.
  glint::port::highlight_indices(mesh, frame.projectors, &highlight_indices_);
  if (highlight_indices_.empty()) return;
  const size_t bytes = highlight_indices_.size() * sizeof(uint32_t);
  if (bytes > highlight_index_capacity_) {
    glNamedBufferData(highlight_index_buffer_, GLsizeiptr(bytes), nullptr, GL_STREAM_DRAW);
    highlight_index_capacity_ = bytes;
  }
  glNamedBufferSubData(highlight_index_buffer_, 0, GLsizeiptr(bytes), highlight_indices_.data());
  glVertexArrayElementBuffer(mesh_.vertex_array(), highlight_index_buffer_);

  glUseProgram(highlight_program_);
  glBindTextureUnit(0, highlight_texture_);
  glUniform1i(at(highlight_program_, "highlight_texture"), 0);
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
      throw GlError("the highlight pass blends over or adds, never replaces");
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
    glUniformMatrix4fv(at(highlight_program_, "projector_clip_from_object"), 1, GL_FALSE,
                       glm::value_ptr(glm::mat4(projector)));
    glUniform3fv(at(highlight_program_, "tint"), 1, glm::value_ptr(tint));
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

void PortRenderer::set_uniforms(const glint::port::Frame& frame) {
  const glint::render::FrameInputs& in = frame.inputs;
  [[maybe_unused]] const int ss = scene_.image.samples;  // the half-pixel fault's
  // Host set-up in double (render/frame_inputs.h), handed on as float.
  const glm::dmat4 clip = in.camera.clip_from_world * in.world_from_object;
  const glm::dmat3 normal = glm::transpose(glm::inverse(glm::dmat3(in.world_from_object)));
  const glint::shading::Material& m = scene_.material;
#ifdef GLINT_GL_FAULT_HALF_PIXEL
  const glm::vec2 half_pixel(1.0f / float(in.width * ss), -1.0f / float(in.height * ss));
#else
  const glm::vec2 half_pixel(0.0f);
#endif
  const glm::vec2 target_size(float(in.width * scene_.image.samples),
                              float(in.height * scene_.image.samples));
  for (uint32_t program : {highlight_program_, program_}) {
    if (program == 0) continue;
    glUseProgram(program);
    glUniformMatrix4fv(at(program, "clip_from_object"), 1, GL_FALSE,
                       glm::value_ptr(glm::mat4(clip)));
    glUniform2fv(at(program, "half_pixel_fault"), 1, glm::value_ptr(half_pixel));
    glUniform2fv(at(program, "target_size"), 1, glm::value_ptr(target_size));
  }
  glUniformMatrix4fv(at(program_, "world_from_object"), 1, GL_FALSE,
                     glm::value_ptr(glm::mat4(in.world_from_object)));
  glUniformMatrix3fv(at(program_, "normal_from_object"), 1, GL_FALSE,
                     glm::value_ptr(glm::mat3(normal)));
  std::vector<GLint> point(kMaxLights, 0);
  std::vector<glm::vec3> vec(kMaxLights), light_colour(kMaxLights);
  for (size_t i = 0; i < in.lights.size(); ++i) {
    const glint::shading::Light& l = in.lights[i].world;
    switch (l.kind) {
      case glint::shading::LightKind::kDirectional:
        vec[i] = glm::vec3(glm::normalize(l.direction));
        break;
      case glint::shading::LightKind::kPoint:
        point[i] = 1;
        vec[i] = glm::vec3(l.position);
        break;
    }
#ifdef GLINT_GL_FAULT_LIGHT_COLOUR_IGNORED
    light_colour[i] = glm::vec3(1.0f);  // fault: every light white in the base pass
#else
    light_colour[i] = l.color;
#endif
  }
  glUniform1i(at(program_, "light_count"), int(in.lights.size()));
  glUniform1iv(at(program_, "light_point"), kMaxLights, point.data());
  glUniform3fv(at(program_, "light_vector"), kMaxLights, glm::value_ptr(vec[0]));
  glUniform3fv(at(program_, "light_color"), kMaxLights, glm::value_ptr(light_colour[0]));
  const glint::shading::ViewPoint& view = in.camera.view_point;
  glUniform1i(at(program_, "orthographic"), view.orthographic ? 1 : 0);
  glUniform3fv(at(program_, "eye_world"), 1, glm::value_ptr(glm::vec3(view.eye)));
#ifdef GLINT_GL_FAULT_ORTHO_VIEW_NEGATED
  glUniform3fv(at(program_, "to_eye"), 1, glm::value_ptr(-glm::vec3(view.to_eye)));  // fault
#else
  glUniform3fv(at(program_, "to_eye"), 1, glm::value_ptr(glm::vec3(view.to_eye)));
#endif
  glUniform3fv(at(program_, "albedo"), 1, glm::value_ptr(m.albedo));
  glUniform1f(at(program_, "k_a"), m.k_a);
  glUniform1f(at(program_, "k_d"), m.k_d);
  glUniform1f(at(program_, "k_s"), m.k_s);
  glUniform1f(at(program_, "shininess"), m.shininess);
  std::vector<float> thresholds(kMaxRampLevels, 0.0f), levels(kMaxRampLevels + 1, 1.0f);
  for (size_t i = 0; i < m.ramp.thresholds.size(); ++i) thresholds[i] = m.ramp.thresholds[i];
  for (size_t i = 0; i < m.ramp.levels.size() && i < levels.size(); ++i)
    levels[i] = m.ramp.levels[i];
  glUniform1i(at(program_, "ramp_count"), int(m.ramp.thresholds.size()));
  glUniform1fv(at(program_, "ramp_threshold"), kMaxRampLevels, thresholds.data());
  glUniform1fv(at(program_, "ramp_level"), kMaxRampLevels + 1, levels.data());
  glUniform1i(at(program_, "cartoon_specular"), m.cartoon_specular ? 1 : 0);
  gl_.check("setting the base pass's uniforms");
}

glint::image::Image PortRenderer::draw(const glint::port::Frame& frame,
                                       glint::port::DrawTimes* times) {
  const auto t0 = Clock::now();
  const int width = frame.inputs.width, height = frame.inputs.height;
  ensure_targets(width, height);
  const int ss = scene_.image.samples;
  set_uniforms(frame);

  // Base pass into the (supersampled) target.
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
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
  const glm::vec4 bg = scene_.image.background;
  glClearColor(bg.r, bg.g, bg.b, bg.a);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glBindVertexArray(mesh_.vertex_array());
#ifdef GLINT_GL_FAULT_PASS_ORDER  // fault: the highlight passes drawn before the base pass
  if (scene_.highlights) draw_highlights(frame);
  glUseProgram(program_);
  glDrawElements(GL_TRIANGLES, mesh_.index_count(), GL_UNSIGNED_INT, nullptr);
  gl_.check("the base pass");
#else
  glDrawElements(GL_TRIANGLES, mesh_.index_count(), GL_UNSIGNED_INT, nullptr);
  gl_.check("the base pass");
  if (scene_.highlights) draw_highlights(frame);
#endif

  GLuint out_fbo = fbo_;
  if (ss > 1) {
    glBindFramebuffer(GL_FRAMEBUFFER, resolved_fbo_);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(resolve_program_);
    glBindTextureUnit(0, colour_);
    glUniform1i(at(resolve_program_, "supersampled"), 0);
    glUniform1i(at(resolve_program_, "factor"), ss);
    glBindVertexArray(empty_vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    gl_.check("the resolve pass");
    out_fbo = resolved_fbo_;
  }
  glFinish();
  const auto t1 = Clock::now();

  glint::image::Image image;
  image.width = width;
  image.height = height;
  image.channels = {"R", "G", "B", "A"};
  image.pixels.resize(size_t(width) * size_t(height) * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, out_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, image.pixels.data());
  gl_.check("reading the frame back");
  const auto t2 = Clock::now();
  if (times != nullptr) *times = {ms_between(t0, t1), ms_between(t1, t2)};
  return image;
}

}  // namespace glint_gl
