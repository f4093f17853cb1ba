// ports/gl/program.cpp -- GLSL compile and link (see the header).
#include "gl/program.h"

#include <GL/glcorearb.h>

namespace glint_gl {
namespace {

// Throws (EglContext::fail) with the object's log unless it compiled or linked; deletes
// `also` first (the program a failed stage belonged to).
void require(EglContext& gl, GLuint object, bool program, GLuint also) {
  GLint ok = GL_FALSE;
  program ? glGetProgramiv(object, GL_LINK_STATUS, &ok)
          : glGetShaderiv(object, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return;
  char log[4096] = {};
  program ? glGetProgramInfoLog(object, sizeof log, nullptr, log)
          : glGetShaderInfoLog(object, sizeof log, nullptr, log);
  program ? glDeleteProgram(object) : glDeleteShader(object);
  if (also != 0) glDeleteProgram(also);
  gl.fail(std::string(program ? "GLSL link failed: " : "GLSL compile failed: ") + log);
}

}  // namespace

uint32_t build_program(EglContext& gl, const std::vector<std::pair<uint32_t, std::string>>& stages,
                       const std::string& defines) {
  const GLuint program = glCreateProgram();
  for (const auto& [stage, body] : stages) {
    const std::string source = "#version 450 core\n" + defines + body;
    const char* text = source.c_str();
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    require(gl, shader, false, program);
    glAttachShader(program, shader);
    glDeleteShader(shader);  // freed with the program
  }
  glLinkProgram(program);
  require(gl, program, true, 0);
  gl.check("linking a program");
  return program;
}

}  // namespace glint_gl
