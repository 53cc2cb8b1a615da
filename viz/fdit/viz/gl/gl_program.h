#pragma once

#include <string>

namespace fdit::viz {

// Compiles a vertex and a fragment shader (GLSL 3.30) and links them into a program in the
// current context; the shaders are deleted once linked. std::runtime_error, prefixed with
// `who` ("3D view", "inspector"), when either does not compile or they do not link.
unsigned linkGlProgram(const char* vertex_source, const char* fragment_source,
                       const std::string& who);

}  // namespace fdit::viz
