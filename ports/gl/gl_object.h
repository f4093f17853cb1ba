// ports/gl/gl_object.h -- a GL object deleted with its owner, as glint-vk's Buffer and Image
// are (vk/vk_memory.h): a renderer's objects go in the reverse order of their making, with no
// list of deletes to keep in step, and none is left behind when a constructor throws half way
// (GlError). Move-only; name 0 when empty. The port's one context is current for the whole run
// (gl/egl_context.h), so every delete has it.
#pragma once

#include <GL/glcorearb.h>

#include <utility>

namespace glint_gl {

// Delete: its kind's glDelete* (glDeleteBuffers(n, names) and the like; a program's through
// delete_program). Made from a name (build_program's), or by `create`, a glCreate* of GL
// 4.5's direct state access (glCreateBuffers, create_texture_2d, ...).
template <void (*Delete)(GLsizei, const GLuint*)>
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
    if (name_ != 0) Delete(1, &name_);
  }
  GLuint get() const { return name_; }

 private:
  GLuint name_ = 0;
};

inline void delete_program(GLsizei, const GLuint* name) { glDeleteProgram(*name); }

using GlBuffer = GlObject<glDeleteBuffers>;
using GlTexture = GlObject<glDeleteTextures>;
using GlFramebuffer = GlObject<glDeleteFramebuffers>;
using GlVertexArray = GlObject<glDeleteVertexArrays>;
using GlProgram = GlObject<delete_program>;

inline void create_texture_2d(GLsizei count, GLuint* names) {
  glCreateTextures(GL_TEXTURE_2D, count, names);
}

}  // namespace glint_gl
