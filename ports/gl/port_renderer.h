// ports/gl/port_renderer.h -- one scene's frames drawn with OpenGL 4.5 + GLSL.
//
// What is shared with glint's library, as the paper shares its set-up on the CPU: the scene
// file (glint::scene::Scene), the prepared scene (mesh with its render normals, curvature field,
// highlight texture) and each frame's projectors with their kept triangles (the points and
// the restriction walk). What is the port's own: the camera and object matrices (rebuilt here
// from the scene, in double, handed to the shaders as float), each projector's matrices
// (port_projector.h, from the point's data), every draw, and the read-back.
//
// GL conventions chosen to meet glint's (README "Conventions"):
//  - glClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE): D3D/Vulkan clip space, z/w in [0, 1],
//    NDC y = +1 at row 0 of the framebuffer, so glReadPixels returns rows top first, as
//    glint's images store them;
//  - counter-clockwise front faces, back faces culled, depth test LESS, cleared to 1;
//  - a GL_RGBA32F colour target and GL_DEPTH_COMPONENT32F depth: float32 throughout;
//  - N x N supersampling: the frame drawn at N times the size, then a box-filter pass.
// Output: glint::image::Image with channels R, G, B, A, row 0 at the top.
#pragma once

#include <cstdint>
#include <string>

#include <vector>

#include "gl/egl_context.h"
#include "glint/highlight/projector_set.h"
#include "glint/image/image.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

namespace glint_gl {

// Why the port cannot draw a scene as glint would: thrown before any GL work, with the
// feature's name (exit code 2).
struct Unsupported : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws Unsupported when the scene uses a feature the port lacks.
void check_supported(const glint::scene::Scene& scene);

struct PortTimes {
  double draw_ms = 0;      // clear, base pass, highlight passes, resolve, glFinish
  double readback_ms = 0;  // glReadPixels of the resolved target into the image
};

class PortRenderer {
 public:
  PortRenderer(EglContext& gl, const glint::scene::Scene& scene,
               const glint::render::PreparedScene& prepared);
  ~PortRenderer();
  PortRenderer(const PortRenderer&) = delete;
  PortRenderer& operator=(const PortRenderer&) = delete;

  // Frame `frame` of the scene's animation at width x height pixels; `projectors` are that
  // frame's (glint's FrameRenderer with FrameRequest::draw = false), empty without highlights.
  glint::image::Image render(int frame, int width, int height,
                             const std::vector<glint::highlight::HighlightProjector>& projectors,
                             PortTimes* times = nullptr);

 private:
  void ensure_targets(int width, int height);
  void draw_highlights(const std::vector<glint::highlight::HighlightProjector>& projectors,
                       const glm::vec3* light_colours);

  EglContext& gl_;
  const glint::scene::Scene& scene_;
  const glint::render::PreparedScene& prepared_;
  uint32_t program_ = 0, resolve_program_ = 0, highlight_program_ = 0, highlight_texture_ = 0;
  uint32_t highlight_index_buffer_ = 0;
  size_t highlight_index_capacity_ = 0;  // bytes
  std::vector<uint32_t> highlight_indices_;
  uint32_t vao_ = 0, vertex_buffer_ = 0, index_buffer_ = 0, empty_vao_ = 0;
  int32_t index_count_ = 0;
  // Targets: the (supersampled) base target and, with samples > 1, the resolved one.
  uint32_t fbo_ = 0, colour_ = 0, depth_ = 0, resolved_fbo_ = 0, resolved_colour_ = 0;
  int target_width_ = 0, target_height_ = 0;
};

}  // namespace glint_gl
