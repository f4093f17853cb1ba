// ports/gl/program.h -- the one place GLSL is compiled and linked, for the port and for the
// llvmpipe benchmark peer (studies/llvmpipe_bench).
//
// Every stage's source is "#version 450 core\n", then `defines` (the fault builds' switches:
// lines of "#define NAME"), then the stage's text with its #include "NAME" lines replaced by
// the kit's GLSL files of that name (include/glint/port/glsl, which glslc reads for glint-vk),
// and the lines only glslc reads (#version, the include extension) left out. A stage that does
// not compile, or a program that does not link, throws GlError with the compiler's log
// (EglContext::fail).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "gl/egl_context.h"
#include "gl/gl_object.h"

namespace glint_gl {

// The text of include/glint/port/glsl/NAME ("phong.frag"); throws GlError for no such file.
std::string glsl_file(const std::string& name);

// stages: (GL_VERTEX_SHADER, source), (GL_FRAGMENT_SHADER, ...), or one GL_COMPUTE_SHADER.
GlProgram build_program(EglContext& gl, const std::vector<std::pair<uint32_t, std::string>>& stages,
                        const std::string& defines = "");

}  // namespace glint_gl
