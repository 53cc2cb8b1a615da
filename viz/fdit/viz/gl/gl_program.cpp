#include "fdit/viz/gl/gl_program.h"

// The gl* entry points come straight from libOSMesa (docs/design.md, "Toolchain facts": no libGL in
// the process).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>

namespace fdit::viz {
namespace {

GLuint compile(GLenum kind, const char* source, const std::string& who) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(who + ": shader does not compile: " + log);
  }
  return shader;
}

}  // namespace

unsigned linkGlProgram(const char* vertex_source, const char* fragment_source,
                       const std::string& who) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source, who);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source, who);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error(who + ": shaders do not link");
  return program;
}

}  // namespace fdit::viz
