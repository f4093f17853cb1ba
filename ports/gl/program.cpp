// ports/gl/program.cpp -- GLSL compile and link (see the header).
#include "gl/program.h"

#include <GL/glcorearb.h>

namespace glint_gl {
namespace {

std::string info_log(GLuint object, bool program) {
  char log[4096] = {};
  if (program)
    glGetProgramInfoLog(object, sizeof log, nullptr, log);
  else
    glGetShaderInfoLog(object, sizeof log, nullptr, log);
  return log;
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
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
      const std::string log = info_log(shader, false);
      glDeleteShader(shader);
      glDeleteProgram(program);
      gl.fail("GLSL compile failed: " + log);
    }
    glAttachShader(program, shader);
    glDeleteShader(shader);  // freed with the program
  }
  glLinkProgram(program);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = info_log(program, true);
    glDeleteProgram(program);
    gl.fail("GLSL link failed: " + log);
  }
  gl.check("linking a program");
  return program;
}

}  // namespace glint_gl
