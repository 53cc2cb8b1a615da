#include "fdit/viz/inspector/gl3_renderer.h"

#include <imgui.h>

#include <cstddef>
#include <stdexcept>
#include <string>

#include "fdit/viz/gl/gl_api.h"
#include "fdit/viz/gl/gl_program.h"

namespace fdit::viz {
namespace {

const char* kVertexShader = R"(
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_colour;
uniform mat4 u_projection;
out vec2 v_uv;
out vec4 v_colour;
void main() {
  v_uv = a_uv;
  v_colour = a_colour;
  gl_Position = u_projection * vec4(a_position, 0.0, 1.0);
}
)";

// ImGui's vertices are straight (not premultiplied) colours times a texel of the font atlas,
// which is white wherever there is no glyph.
const char* kFragmentShader = R"(
in vec2 v_uv;
in vec4 v_colour;
uniform sampler2D u_texture;
out vec4 o_colour;
void main() {
  o_colour = v_colour * texture(u_texture, v_uv);
}
)";

}  // namespace

Gl3Renderer::Gl3Renderer(GlslDialect dialect) : dialect_(dialect) {
  program_ = linkGlProgram(dialect, kVertexShader, kFragmentShader, "inspector");
  u_projection_ = glGetUniformLocation(program_, "u_projection");
  u_texture_ = glGetUniformLocation(program_, "u_texture");

  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glEnableVertexAttribArray(2);
  const auto stride = static_cast<GLsizei>(sizeof(ImDrawVert));
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(ImDrawVert, pos)));
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(ImDrawVert, uv)));
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                        reinterpret_cast<const void*>(offsetof(ImDrawVert, col)));

  ImGuiIO& io = ImGui::GetIO();
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  glGenTextures(1, &font_texture_);
  glBindTexture(GL_TEXTURE_2D, font_texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(font_texture_)));
  io.BackendRendererName = "fdit_gl3";
  // OpenGL ES 3.0 has no base-vertex draws: there ImGui splits large meshes itself.
  if (dialect_ != GlslDialect::kGlslEs300)
    io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
}

Gl3Renderer::~Gl3Renderer() {
  glDeleteTextures(1, &font_texture_);
  glDeleteBuffers(1, &vbo_);
  glDeleteBuffers(1, &ebo_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
}

void Gl3Renderer::render(const ImDrawData& data, int width, int height) {
  if (width <= 0 || height <= 0) return;
  glViewport(0, 0, width, height);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_SCISSOR_TEST);
  glUseProgram(program_);
  glUniform1i(u_texture_, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);

  // ImGui's screen (y down, from DisplayPos) onto clip space; the framebuffer's pixels may be
  // finer than ImGui's units by FramebufferScale.
  const float l = data.DisplayPos.x, r = l + data.DisplaySize.x;
  const float t = data.DisplayPos.y, b = t + data.DisplaySize.y;
  const float projection[16] = {2 / (r - l), 0, 0, 0,  0, 2 / (t - b),       0,
                                0,           0, 0, -1, 0, (r + l) / (l - r), (t + b) / (b - t),
                                0,           1};
  glUniformMatrix4fv(u_projection_, 1, GL_FALSE, projection);
  const ImVec2 scale = data.FramebufferScale;
  const GLenum index_type = sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;

  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList* list = data.CmdLists[n];
    glBufferData(
        GL_ARRAY_BUFFER,
        static_cast<GLsizeiptr>(list->VtxBuffer.Size) * static_cast<GLsizeiptr>(sizeof(ImDrawVert)),
        list->VtxBuffer.Data, GL_STREAM_DRAW);
    glBufferData(
        GL_ELEMENT_ARRAY_BUFFER,
        static_cast<GLsizeiptr>(list->IdxBuffer.Size) * static_cast<GLsizeiptr>(sizeof(ImDrawIdx)),
        list->IdxBuffer.Data, GL_STREAM_DRAW);
    for (const ImDrawCmd& cmd : list->CmdBuffer) {
      if (cmd.UserCallback != nullptr) {
        if (cmd.UserCallback != ImDrawCallback_ResetRenderState) cmd.UserCallback(list, &cmd);
        continue;
      }
      const float x0 = (cmd.ClipRect.x - l) * scale.x, y0 = (cmd.ClipRect.y - t) * scale.y;
      const float x1 = (cmd.ClipRect.z - l) * scale.x, y1 = (cmd.ClipRect.w - t) * scale.y;
      if (x1 <= x0 || y1 <= y0) continue;
      // GL's scissor box is counted from the bottom row.
      glScissor(static_cast<GLint>(x0), static_cast<GLint>(height - y1),
                static_cast<GLsizei>(x1 - x0), static_cast<GLsizei>(y1 - y0));
      glBindTexture(GL_TEXTURE_2D,
                    static_cast<GLuint>(reinterpret_cast<std::intptr_t>(cmd.GetTexID())));
      const auto* first = reinterpret_cast<const void*>(static_cast<std::uintptr_t>(cmd.IdxOffset) *
                                                        sizeof(ImDrawIdx));
      if (cmd.VtxOffset == 0) {
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount), index_type, first);
      } else {
#ifdef __EMSCRIPTEN__
        continue;  // not asked for: RendererHasVtxOffset is off in ES
#else
        glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount), index_type,
                                 first, static_cast<GLint>(cmd.VtxOffset));
#endif
      }
    }
  }
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace fdit::viz
