// ports/gl/gl_object.h -- a GL object deleted with its owner, as glint-vk's Buffer and Image
// are (vk/vk_memory.h): a renderer's objects go in the reverse order of their making, with no
// list of deletes to keep in step, and none is left behind when a constructor throws half way
// (GlError). Move-only; name 0 when empty. The port's one context is current for the whole run
// (gl/egl_context.h), so every delete has it.
#pragma once

#include <GL/glcorearb.h>

#include <utility>

namespace glint_gl {

// Delete: glDelete* of one name. Made from a name (build_program's), or by `create`, a glCreate*
// of GL 4.5's direct state access (glCreateBuffers, create_texture_2d, ...).
template <void (*Delete)(GLuint)>
class GlObject {
 public:
  GlObject() = default;
  explicit GlObject(GLuint name) : name_(name) {}
  explicit GlObject(void (*create)(GLsizei, GLuint*)) { create(1, &name_); }
  GlObject(GlObject&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    std::swap(name_, other.name_);  // this one's old object goes with `other`
    return *this;
  }
  ~GlObject() {
    if (name_ != 0) Delete(name_);
  }
  GLuint get() const { return name_; }

 private:
  GLuint name_ = 0;
};

namespace detail {
inline void delete_buffer(GLuint n) { glDeleteBuffers(1, &n); }
inline void delete_texture(GLuint n) { glDeleteTextures(1, &n); }
inline void delete_framebuffer(GLuint n) { glDeleteFramebuffers(1, &n); }
inline void delete_vertex_array(GLuint n) { glDeleteVertexArrays(1, &n); }
inline void delete_program(GLuint n) { glDeleteProgram(n); }
}  // namespace detail

using GlBuffer = GlObject<detail::delete_buffer>;
using GlTexture = GlObject<detail::delete_texture>;
using GlFramebuffer = GlObject<detail::delete_framebuffer>;
using GlVertexArray = GlObject<detail::delete_vertex_array>;
using GlProgram = GlObject<detail::delete_program>;

inline void create_texture_2d(GLsizei count, GLuint* names) {
  glCreateTextures(GL_TEXTURE_2D, count, names);
}

}  // namespace glint_gl
