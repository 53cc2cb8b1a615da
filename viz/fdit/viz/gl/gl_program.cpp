#include "fdit/viz/gl/gl_program.h"

#include <stdexcept>

#include "fdit/viz/gl/gl_api.h"

namespace fdit::viz {
namespace {

GLuint compile(GLenum kind, const std::string& source, const std::string& who) {
  const GLuint shader = glCreateShader(kind);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(who + ": shader does not compile: " + log);
  }
  return shader;
}

}  // namespace

GlslDialect defaultGlslDialect() {
#ifdef __EMSCRIPTEN__
  return GlslDialect::kGlslEs300;
#else
  return GlslDialect::kGlsl330Core;
#endif
}

std::string glslPrefix(GlslDialect dialect) {
  if (dialect == GlslDialect::kGlslEs300) {
    return "#version 300 es\nprecision highp float;\nprecision highp int;\n";
  }
  return "#version 330 core\n";
}

unsigned linkGlProgram(GlslDialect dialect, const char* vertex_body, const char* fragment_body,
                       const std::string& who) {
  const std::string prefix = glslPrefix(dialect);
  const GLuint vs = compile(GL_VERTEX_SHADER, prefix + vertex_body, who);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, prefix + fragment_body, who);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    throw std::runtime_error(who + ": shaders do not link: " + log);
  }
  return program;
}

}  // namespace fdit::viz
