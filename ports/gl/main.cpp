// glint-gl -- the GLSL port of glint's renderer (OpenGL 4.5 core, headless over EGL), the
// port that `glint port check` judges against glint's goldens (docs/porting.md). Its command
// line, frame loop, outputs and exit codes are every port's (port/command_line.h); this file
// names the device: Mesa's surfaceless llvmpipe by default, EGL_EXT_platform_device (a GPU)
// with --gpu (gl/egl_context.h), drawn by gl/port_renderer.h.
#include <memory>

#include "gl/egl_context.h"
#include "gl/port_renderer.h"
#include "glint/port/command_line.h"

namespace {

class GlDevice final : public glint::port::Device {
 public:
  explicit GlDevice(bool gpu)
      : gl_(gpu ? glint_gl::Platform::kDevice : glint_gl::Platform::kSurfaceless) {}
  std::string description() const override { return gl_.renderer() + " (" + gl_.version() + ")"; }
  std::unique_ptr<glint::port::SceneRenderer> renderer(
      const glint::port::FrameSource& source) override {
    return std::make_unique<glint_gl::PortRenderer>(gl_, source);
  }

 private:
  glint_gl::EglContext gl_;
};

std::unique_ptr<glint::port::Device> open_device(bool gpu) {
  return std::make_unique<GlDevice>(gpu);
}

}  // namespace

int main(int argc, char** argv) {
  const glint::port::Port port{"glint-gl", nullptr, &open_device};
  return glint::port::port_main(argc, argv, port);
}
