// ports/gl/egl_context.cpp -- EGL set-up and GL error checking (see the header).
#include "gl/egl_context.h"

#include <cstdio>
#include <cstdlib>

#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include "glint/port/command_line.h"

namespace glint_gl {
namespace {

bool has_extension(const char* list, const std::string& name) {
  if (list == nullptr) return false;
  const std::string all = std::string(" ") + list + " ";
  return all.find(" " + name + " ") != std::string::npos;
}

std::string hex(unsigned code) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04x", code);
  return text;
}

// EGL's error is named where an EGL call failed; a refusal of glint's own (a software device
// for --gpu) has none, and eglGetError would only report the teardown's EGL_SUCCESS.
[[noreturn]] void unavailable(const std::string& what, bool egl_failed = true) {
  throw glint::port::DeviceUnavailable(
      egl_failed ? what + " (EGL error " + hex(unsigned(eglGetError())) + ")" : what);
}

// Makes an OpenGL 4.5 core context current on `display`; false when the display cannot.
EGLContext make_context(EGLDisplay display, bool debug) {
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return EGL_NO_CONTEXT;
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context")) return EGL_NO_CONTEXT;
  if (!eglBindAPI(EGL_OPENGL_API)) return EGL_NO_CONTEXT;
  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &count) || count < 1) {
    if (!has_extension(extensions, "EGL_KHR_no_config_context")) return EGL_NO_CONTEXT;
    config = EGL_NO_CONFIG_KHR;
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                       4,
                                       EGL_CONTEXT_MINOR_VERSION,
                                       5,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_CONTEXT_OPENGL_DEBUG,
                                       debug ? EGL_TRUE : EGL_FALSE,
                                       EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) return EGL_NO_CONTEXT;
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglDestroyContext(display, context);
    return EGL_NO_CONTEXT;
  }
  return context;
}

std::string gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s != nullptr ? s : "";
}

}  // namespace

void EglContext::on_debug_message(unsigned, unsigned type, unsigned, unsigned, int length,
                                  const char* message, const void* self) {
  if (type != GL_DEBUG_TYPE_ERROR) return;
  static_cast<EglContext*>(const_cast<void*>(self))->errors_.emplace_back(message, size_t(length));
}

EglContext::EglContext(Platform platform, bool debug) : debug_(debug) {
  try {
    create(platform);
  } catch (...) {
    release();
    throw;
  }
}

void EglContext::create(Platform platform) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (platform == Platform::kSurfaceless) {
    // Mesa picks its driver when the display is initialised; overwrite = 0 keeps a caller's
    // explicit choice.
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
    setenv("GALLIUM_DRIVER", "llvmpipe", 0);
    if (!has_extension(client, "EGL_MESA_platform_surfaceless"))
      unavailable("EGL lacks EGL_MESA_platform_surfaceless (is libegl-mesa0 installed?)");
    display_ = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) unavailable("eglGetPlatformDisplay(surfaceless) failed");
    context_ = make_context(display_, debug_);
    if (context_ == EGL_NO_CONTEXT)
      unavailable("no OpenGL 4.5 core context on EGL's surfaceless platform");
  } else {
    if (!has_extension(client, "EGL_EXT_platform_device") ||
        !has_extension(client, "EGL_EXT_device_enumeration"))
      unavailable("EGL lacks EGL_EXT_platform_device / EGL_EXT_device_enumeration");
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (query_devices == nullptr || !query_devices(16, devices, &count) || count < 1)
      unavailable("EGL enumerates no device");
    for (EGLint i = 0; i < count && context_ == EGL_NO_CONTEXT; ++i) {
      display_ = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      context_ = display_ != EGL_NO_DISPLAY ? make_context(display_, debug_) : EGL_NO_CONTEXT;
      const std::string name = context_ != EGL_NO_CONTEXT ? gl_string(GL_RENDERER) : "";
      // None here, or a software device, which is not --gpu: the next.
      if (name.empty() || name.find("llvmpipe") != std::string::npos ||
          name.find("softpipe") != std::string::npos)
        release();
    }
    if (context_ == EGL_NO_CONTEXT)
      unavailable("no EGL device gives a hardware OpenGL 4.5 core context", false);
  }
  renderer_ = gl_string(GL_RENDERER);
  version_ = gl_string(GL_VERSION);
  if (debug_) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // messages arrive inside the failing call
    glDebugMessageCallback(on_debug_message, this);
  }
  check("context set-up");
}

void EglContext::check(const char* what) {
  const GLenum code = glGetError();
  if (code == GL_NO_ERROR && errors_.empty()) return;
  std::string message = std::string("GL error in ") + what + ": " +
                        (errors_.empty() ? "glGetError " + hex(code) : errors_.front());
  errors_.clear();
  throw GlError(message);
}

void EglContext::fail(const std::string& what) {
  errors_.clear();
  throw GlError(what);
}

EglContext::~EglContext() { release(); }

void EglContext::release() {
  if (display_ == EGL_NO_DISPLAY) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
  eglTerminate(display_);
  context_ = EGL_NO_CONTEXT;
  display_ = EGL_NO_DISPLAY;
}

}  // namespace glint_gl
