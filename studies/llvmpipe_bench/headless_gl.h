// llvmpipe_bench/headless_gl.h -- an OpenGL core context with no window, on Mesa's llvmpipe.
//
// The context comes from EGL's surfaceless platform (EGL_MESA_platform_surfaceless): no X, no
// Wayland, no /dev/dri needed; rendering goes to framebuffer objects only. It is a desktop
// OpenGL core-profile context (3.3 or later). Creation fails loudly (std::runtime_error) if
// any step fails or if GL_RENDERER does not name llvmpipe, because a timing against any other
// renderer (a GPU, softpipe) would be meaningless as a comparison for glint.
//
// Before EGL is initialised, LIBGL_ALWAYS_SOFTWARE=1 and GALLIUM_DRIVER=llvmpipe are set in
// the process environment unless the caller already set them (Mesa reads them then); the
// thread count is Mesa's own LP_NUM_THREADS, left to the caller.
//
// Not done here: any drawing state, any choice of framebuffer.
#pragma once

#include <string>

#include <EGL/egl.h>

namespace llvmpipe_bench {

class HeadlessGL {
 public:
  // Makes a current context of at least version major.minor, core profile.
  HeadlessGL(int major, int minor);
  ~HeadlessGL();
  HeadlessGL(const HeadlessGL&) = delete;
  HeadlessGL& operator=(const HeadlessGL&) = delete;

  const std::string& renderer() const { return renderer_; }  // GL_RENDERER
  const std::string& version() const { return version_; }    // GL_VERSION

 private:
  void create(int major, int minor);
  void release();

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string renderer_, version_;
};

}  // namespace llvmpipe_bench
