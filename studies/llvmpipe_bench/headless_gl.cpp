// llvmpipe_bench/headless_gl.cpp -- EGL surfaceless set-up (see headless_gl.h).
#include "llvmpipe_bench/headless_gl.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <EGL/eglext.h>
#include <GL/glcorearb.h>

namespace llvmpipe_bench {
namespace {

bool has_extension(const char* list, const std::string& name) {
  if (list == nullptr) return false;
  const std::string all = std::string(" ") + list + " ";
  return all.find(" " + name + " ") != std::string::npos;
}

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("llvmpipe_bench: " + what + " (EGL error 0x" + [] {
    char hex[16];
    std::snprintf(hex, sizeof hex, "%04x", static_cast<unsigned>(eglGetError()));
    return std::string(hex);
  }() + ")");
}

}  // namespace

HeadlessGL::HeadlessGL(int major, int minor) {
  try {
    create(major, minor);
  } catch (...) {
    release();
    throw;
  }
}

void HeadlessGL::create(int major, int minor) {
  // Mesa picks its driver when the display is initialised; these make it llvmpipe even on a
  // machine with a GPU render node. overwrite = 0: a caller's explicit choice wins (and is
  // then caught by the GL_RENDERER check below if it is not llvmpipe).
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);

  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client_extensions, "EGL_MESA_platform_surfaceless"))
    fail("EGL lacks EGL_MESA_platform_surfaceless (is libegl-mesa0 installed?)");
  display_ = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display_ == EGL_NO_DISPLAY) fail("eglGetPlatformDisplay(surfaceless) failed");
  EGLint egl_major = 0, egl_minor = 0;
  if (!eglInitialize(display_, &egl_major, &egl_minor)) fail("eglInitialize failed");
  const char* display_extensions = eglQueryString(display_, EGL_EXTENSIONS);
  if (!has_extension(display_extensions, "EGL_KHR_surfaceless_context"))
    fail("EGL display lacks EGL_KHR_surfaceless_context");
  if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed");

  // Any config that can render desktop GL; the framebuffer is an FBO, so its format is moot.
  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint config_count = 0;
  if (!eglChooseConfig(display_, config_attributes, &config, 1, &config_count) ||
      config_count < 1) {
    if (!has_extension(display_extensions, "EGL_KHR_no_config_context"))
      fail("no EGL config renders OpenGL");
    config = EGL_NO_CONFIG_KHR;
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                       major,
                                       EGL_CONTEXT_MINOR_VERSION,
                                       minor,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
  if (context_ == EGL_NO_CONTEXT)
    fail("eglCreateContext(OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
         " core) failed");
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    fail("eglMakeCurrent(surfaceless) failed");

  const auto text = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s != nullptr ? s : "");
  };
  renderer_ = text(GL_RENDERER);
  version_ = text(GL_VERSION);
  if (renderer_.find("llvmpipe") == std::string::npos)
    throw std::runtime_error("llvmpipe_bench: GL_RENDERER is \"" + renderer_ +
                             "\", not llvmpipe; refusing to time it (unset GALLIUM_DRIVER / "
                             "LIBGL_ALWAYS_SOFTWARE overrides?)");
}

HeadlessGL::~HeadlessGL() { release(); }

void HeadlessGL::release() {
  if (display_ == EGL_NO_DISPLAY) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
  eglTerminate(display_);
  context_ = EGL_NO_CONTEXT;
  display_ = EGL_NO_DISPLAY;
}

}  // namespace llvmpipe_bench
