// ports/gl/port_renderer.h -- one scene's frames drawn with OpenGL 4.5 + GLSL.
//
// What is shared with glint's library, as the paper shares its set-up on the CPU: the scene
// file (glint::scene::Scene), the prepared scene (mesh with its render normals, curvature field,
// highlight texture) and each frame's inputs and restriction walks (port/frame_source.h).
// What is the port's own: the point search (a compute shader, gpu_points.h), each
// projector's frame, size and matrices (port/projector.h), every draw, and the read-back.
//
// GL conventions chosen to meet glint's (README "Conventions"):
//  - glClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE): D3D/Vulkan clip space, z/w in [0, 1],
//    NDC y = +1 at row 0 of the framebuffer, so glReadPixels returns rows top first, as
//    glint's images store them;
//  - counter-clockwise front faces, back faces culled, depth test LESS, cleared to 1;
//  - a GL_RGBA32F colour target and GL_DEPTH_COMPONENT32F depth: float32 throughout (the
//    half_target variant, build/variants/glint-gl-half_target: an RGBA16F colour target);
//  - N x N supersampling: the frame drawn at N times the size, then a box-filter pass.
// Output: glint::image::Image with channels R, G, B, A, row 0 at the top.
#pragma once

#include <cstdint>
#include <vector>

#include "gl/egl_context.h"
#include "gl/gl_object.h"
#include "gl/mesh_buffers.h"
#include "glint/image/image.h"
#include "glint/port/command_line.h"
#include "glint/port/frame_source.h"

namespace glint_gl {

class PortRenderer final : public glint::port::SceneRenderer {
 public:
  PortRenderer(EglContext& gl, const glint::port::FrameSource& source);

 private:
  void render(const glint::port::Frame& frame) override;
  void read_back(glint::image::Image& image) override;
  void ensure_targets(int width, int height);
  void set_uniforms(const glint::port::Frame& frame);
  void draw_highlights(const glint::port::Frame& frame);

  EglContext& gl_;
  GlProgram program_, resolve_program_, highlight_program_;
  GlTexture highlight_texture_;
  GlBuffer highlight_index_buffer_{glCreateBuffers};
  GlBuffer uniforms_{glCreateBuffers};  // port::FrameUniforms
  std::vector<uint32_t> highlight_indices_;
  MeshBuffers mesh_;
  GlVertexArray empty_vao_{glCreateVertexArrays};
  // Targets: the (supersampled) base target and, with samples > 1, the resolved one.
  GlFramebuffer fbo_, resolved_fbo_;
  GlTexture colour_, depth_, resolved_colour_;
  int target_width_ = 0, target_height_ = 0;
};

}  // namespace glint_gl
