// ports/gl/program.cpp -- GLSL compile and link (see the header).
#include "gl/program.h"

#include <GL/glcorearb.h>

#include <sstream>

#include "gl/glsl_library.h"

namespace glint_gl {

std::string glsl_file(const std::string& name) {
  const auto file = kGlslLibrary.find(name);
  if (file == kGlslLibrary.end()) throw GlError("GLSL: no " + name + " in include/glint/port/glsl");
  return file->second;
}

namespace {

// Throws (EglContext::fail) with the object's log unless it compiled or linked.
void require(EglContext& gl, GLuint object, bool program) {
  GLint ok = GL_FALSE;
  program ? glGetProgramiv(object, GL_LINK_STATUS, &ok)
          : glGetShaderiv(object, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return;
  char log[4096] = {};
  program ? glGetProgramInfoLog(object, sizeof log, nullptr, log)
          : glGetShaderInfoLog(object, sizeof log, nullptr, log);
  gl.fail(std::string(program ? "GLSL link failed: " : "GLSL compile failed: ") + log);
}

// `text` with each #include "NAME" line replaced by the library's NAME (resolved the same way)
// and the lines that only glslc reads, #version and the include extension, left out.
std::string resolve_includes(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("#version") || line.starts_with("#extension GL_GOOGLE_include_directive"))
      continue;
    if (!line.starts_with("#include \"")) {
      out += line + "\n";
      continue;
    }
    out += resolve_includes(glsl_file(line.substr(10, line.find('"', 10) - 10)));
  }
  return out;
}

}  // namespace

GlProgram build_program(EglContext& gl, const std::vector<std::pair<uint32_t, std::string>>& stages,
                        const std::string& defines) {
  GlProgram program(glCreateProgram());
  for (const auto& [stage, body] : stages) {
    const std::string source = "#version 450 core\n" + defines + resolve_includes(body);
    const char* text = source.c_str();
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    // Attached, the shader goes with the program, also when it did not compile (a throw).
    glAttachShader(program.get(), shader);
    glDeleteShader(shader);
    require(gl, shader, false);
  }
  glLinkProgram(program.get());
  require(gl, program.get(), true);
  gl.check("linking a program");
  return program;
}

}  // namespace glint_gl
