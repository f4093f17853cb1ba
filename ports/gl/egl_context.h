// ports/gl/egl_context.h -- an OpenGL 4.5 core context with no window, for the GLSL port.
//
// Two EGL platforms:
//  - kSurfaceless: Mesa's EGL_MESA_platform_surfaceless with llvmpipe forced
//    (LIBGL_ALWAYS_SOFTWARE=1, GALLIUM_DRIVER=llvmpipe unless the caller set them): no X, no
//    /dev/dri; the default here and in CI.
//  - kDevice: EGL_EXT_platform_device, the first device whose context is not a software
//    renderer (a real GPU; `glint-gl --gpu`).
// Rendering goes to framebuffer objects only. Every GL error is caught: a debug-output
// callback (GL_KHR_debug, core in 4.3) records every message of type ERROR, and
// check("what") throws GlError naming the first one (and glGetError's code) so that no call
// fails silently. A missing platform, extension or GL 4.5 throws port::DeviceUnavailable:
// the port's one-line error and exit code 1 (port/command_line.h).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <EGL/egl.h>

namespace glint_gl {

struct GlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Platform { kSurfaceless, kDevice };

class EglContext {
 public:
  // debug false: no debug context and no callback, only glGetError (a benchmark's peer, timed
  // as a plain context is).
  explicit EglContext(Platform platform, bool debug = true);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  const std::string& renderer() const { return renderer_; }  // GL_RENDERER
  const std::string& version() const { return version_; }    // GL_VERSION

  // Throws GlError when glGetError or the debug callback reported an error since the last
  // check; `what` names the step.
  void check(const char* what);
  // Throws GlError(what), dropping the messages recorded so far (a compiler's log says more).
  [[noreturn]] void fail(const std::string& what);

 private:
  void create(Platform platform);
  void release();
  // GLDEBUGPROC (GLenum, GLenum, GLuint, GLenum, GLsizei, const GLchar*, const void*).
  static void on_debug_message(unsigned source, unsigned type, unsigned id, unsigned severity,
                               int length, const char* message, const void* self);

  bool debug_ = true;
  std::vector<std::string> errors_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string renderer_, version_;
};

}  // namespace glint_gl
