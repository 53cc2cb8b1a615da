#pragma once

// Draws ImGui's draw data with OpenGL 3.3 core (or ES 3.0: the shaders come in both dialects,
// gl/gl_program.h): a small renderer of our own for the offscreen inspector and the web page.
// ImGui's prebuilt OpenGL 3 backend cannot be used offscreen: its loader looks for libGL, which
// must not enter an OSMesa process (docs/design.md, "Toolchain facts"); this one calls the gl*
// functions libOSMesa exports. In a browser, ImGui's backend reads a dozen GL states back every
// frame to restore them, each a round trip to the GPU process (36 ms a frame on SwiftShader);
// this one sets what it needs and reads nothing. The windowed fdit-inspect uses ImGui's own.

#include <cstdint>

#include "fdit/viz/gl/gl_program.h"

struct ImDrawData;

namespace fdit::viz {

class Gl3Renderer {
 public:
  // Needs a current GL 3.3 context and the current ImGui context; uploads ImGui's font
  // atlas (build it first) and tells ImGui it can draw meshes past 64k vertices.
  // std::runtime_error when the shaders do not build.
  explicit Gl3Renderer(GlslDialect dialect = defaultGlslDialect());
  ~Gl3Renderer();
  Gl3Renderer(const Gl3Renderer&) = delete;
  Gl3Renderer& operator=(const Gl3Renderer&) = delete;

  // Into the current framebuffer, which is `width` x `height` pixels.
  void render(const ImDrawData& data, int width, int height);

 private:
  std::uint32_t program_ = 0, vao_ = 0, vbo_ = 0, ebo_ = 0, font_texture_ = 0;
  int u_projection_ = -1, u_texture_ = -1;
  GlslDialect dialect_;
};

}  // namespace fdit::viz
