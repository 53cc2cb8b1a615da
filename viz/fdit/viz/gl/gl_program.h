#pragma once

#include <string>

namespace fdit::viz {

// Which shading language a context takes. The shaders of this folder are written once, in the
// subset GLSL 3.30 core and GLSL ES 3.00 share (in/out, layout locations, fwidth, inverse-free),
// and get their first lines from the dialect: "#version 330 core" for desktop OpenGL 3.3
// (OSMesa, a GLFW window), "#version 300 es" with default precisions for WebGL2.
enum class GlslDialect { kGlsl330Core, kGlslEs300 };

// The dialect of the build: ES under Emscripten, else 3.30 core.
GlslDialect defaultGlslDialect();

// The lines a shader body needs in front of it in `dialect` (version, precision).
std::string glslPrefix(GlslDialect dialect);

// Compiles a vertex and a fragment shader body (no #version line: the dialect's prefix is put
// in front) and links them into a program in the current context; the shaders are deleted
// once linked. std::runtime_error, prefixed with `who` ("3D view", "inspector"), when either
// does not compile or they do not link.
unsigned linkGlProgram(GlslDialect dialect, const char* vertex_body, const char* fragment_body,
                       const std::string& who);

}  // namespace fdit::viz
