#include "fdit/viz/arm3d/offscreen_view.h"

// The gl* entry points come straight from libOSMesa (docs/design.md, "Toolchain facts": no libGL in
// the process).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fdit/viz/arm3d/unit_meshes.h"
#include "fdit/viz/common/image_budget.h"
#include "fdit/viz/gl/gl_program.h"
#include "fdit/viz/gl/osmesa_surface.h"

namespace fdit::viz {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat4 u_view_projection;
uniform mat3 u_normal;
out vec3 v_world;
out vec3 v_normal;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = u_normal * a_normal;
  gl_Position = u_view_projection * world;
}
)";

// Lit: a key light, a fill light and ambient, with a little specular. Grid: lines every
// 0.25 m and stronger ones every metre, anti-aliased by their screen-space width.
const char* kFragmentShader = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
uniform vec4 u_color;
uniform vec3 u_eye;
uniform vec3 u_key;
uniform vec3 u_fill;
uniform int u_grid;
out vec4 o_color;
float lines(vec2 p) {
  vec2 g = abs(fract(p - 0.5) - 0.5) / fwidth(p);
  return 1.0 - min(min(g.x, g.y), 1.0);
}
void main() {
  if (u_grid == 1) {
    float a = max(0.35 * lines(v_world.xy * 4.0), 0.7 * lines(v_world.xy));
    if (a < 0.01) discard;
    o_color = vec4(u_color.rgb, a * u_color.a);
    return;
  }
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_eye - v_world);
  if (dot(n, v) < 0.0) n = -n;
  float diffuse = 0.62 * max(dot(n, u_key), 0.0) + 0.22 * max(dot(n, u_fill), 0.0) + 0.28;
  float specular = 0.18 * pow(max(dot(n, normalize(u_key + v)), 0.0), 48.0);
  o_color = vec4(min(u_color.rgb * diffuse + vec3(specular), vec3(1.0)), u_color.a);
}
)";

Eigen::Matrix4f scaled(const DrawItem& item) {
  Eigen::Vector3d s = item.size;
  if (item.kind == robot::Primitive::Kind::kCylinder)
    s = {item.size.x(), item.size.x(), item.size.z()};
  if (item.kind == robot::Primitive::Kind::kSphere) s = Eigen::Vector3d::Constant(item.size.x());
  Eigen::Affine3d m = item.pose * Eigen::Scaling(s);
  return m.matrix().cast<float>();
}

struct GpuMesh {
  GLuint vao = 0, vbo = 0;
  GLsizei count = 0;
};

}  // namespace

struct OffscreenView::Impl {
  std::unique_ptr<OsmesaSurface> surface;  // made on the first render, resized for each
  GLuint program = 0;
  std::map<robot::Primitive::Kind, GpuMesh> meshes;
  GpuMesh grid;
  GLint u_model = -1, u_view_projection = -1, u_normal = -1, u_color = -1, u_eye = -1, u_key = -1,
        u_fill = -1, u_grid = -1;

  void makeCurrent(int w, int h) {
    try {
      if (surface) {
        surface->resize(w, h);
      } else {
        surface = std::make_unique<OsmesaSurface>(w, h, 24);
      }
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("3D view: ") + e.what());
    }
    if (!program) setUp();
  }

  void setUp() {
    program = linkGlProgram(kVertexShader, kFragmentShader, "3D view");
    u_model = glGetUniformLocation(program, "u_model");
    u_view_projection = glGetUniformLocation(program, "u_view_projection");
    u_normal = glGetUniformLocation(program, "u_normal");
    u_color = glGetUniformLocation(program, "u_color");
    u_eye = glGetUniformLocation(program, "u_eye");
    u_key = glGetUniformLocation(program, "u_key");
    u_fill = glGetUniformLocation(program, "u_fill");
    u_grid = glGetUniformLocation(program, "u_grid");
    meshes[robot::Primitive::Kind::kBox] = upload(unitBox());
    meshes[robot::Primitive::Kind::kCylinder] = upload(unitCylinder());
    meshes[robot::Primitive::Kind::kSphere] = upload(unitSphere());
    Mesh plane;
    plane.vertices = {-1, -1, 0, 0, 0, 1, 1, -1, 0, 0, 0, 1, 1,  1, 0, 0, 0, 1,
                      -1, -1, 0, 0, 0, 1, 1, 1,  0, 0, 0, 1, -1, 1, 0, 0, 0, 1};
    grid = upload(plane);
  }

  static GpuMesh upload(const Mesh& m) {
    GpuMesh g;
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(float)),
                 m.vertices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    g.count = m.count();
    return g;
  }

  void draw(const DrawItem& item) const {
    const Eigen::Matrix4f model = scaled(item);
    const Eigen::Matrix3f normal = model.topLeftCorner<3, 3>().inverse().transpose();
    glUniformMatrix4fv(u_model, 1, GL_FALSE, model.data());
    glUniformMatrix3fv(u_normal, 1, GL_FALSE, normal.data());
    glUniform4f(u_color, static_cast<float>(item.color.r), static_cast<float>(item.color.g),
                static_cast<float>(item.color.b), static_cast<float>(item.color.a));
    const GpuMesh& m = meshes.at(item.kind);
    glBindVertexArray(m.vao);
    glDrawArrays(GL_TRIANGLES, 0, m.count);
  }

  void drawGrid(const DrawList& drawing) const {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    if (!drawing.items.empty()) c = drawing.bounds().center();
    Eigen::Affine3d at = Eigen::Translation3d(c.x(), c.y(), 0.0015) * Eigen::Scaling(8.0, 8.0, 1.0);
    const Eigen::Matrix4f model = at.matrix().cast<float>();
    const Eigen::Matrix3f normal = Eigen::Matrix3f::Identity();
    glUniformMatrix4fv(u_model, 1, GL_FALSE, model.data());
    glUniformMatrix3fv(u_normal, 1, GL_FALSE, normal.data());
    glUniform4f(u_color, 0.35f, 0.36f, 0.38f, 0.8f);
    glUniform1i(u_grid, 1);
    glBindVertexArray(grid.vao);
    glDrawArrays(GL_TRIANGLES, 0, grid.count);
    glUniform1i(u_grid, 0);
  }
};

ViewSize parseViewSize(const std::string& text) {
  ViewSize size;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> size.width >> x >> size.height) || x != 'x' || !in.eof() || size.width < 16 ||
      size.height < 16 || size.width > 8192 || size.height > 8192) {
    throw std::invalid_argument("expected WIDTHxHEIGHT, each 16..8192");
  }
  return size;
}

void checkViewBudget(const ViewSize& size) {
  // llvmpipe's largest framebuffer; in memory, the colour and depth buffers of the
  // supersampled view (4 bytes a pixel each) and the image read back from them.
  constexpr int kMaxSide = 16384;
  constexpr std::uint64_t kBytesPerPixel = 4 + 4 + 4;
  const double s = size.supersample;
  checkImageBudget(size.width * s, size.height * s, kBytesPerPixel, kMaxSide);
}

OffscreenView::OffscreenView() : impl_(std::make_unique<Impl>()) {}
OffscreenView::~OffscreenView() = default;

RgbImage OffscreenView::render(const DrawList& drawing, const Camera& camera,
                               const ViewSize& size) {
  if (size.width < 1 || size.height < 1 || size.supersample < 1) {
    throw std::invalid_argument("3D view: size and supersampling must be positive");
  }
  checkViewBudget(size);
  const int s = size.supersample, w = size.width * s, h = size.height * s;
  Impl& m = *impl_;
  m.makeCurrent(w, h);

  glViewport(0, 0, w, h);
  glClearColor(static_cast<float>(drawing.background.r), static_cast<float>(drawing.background.g),
               static_cast<float>(drawing.background.b), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glUseProgram(m.program);

  const Eigen::Matrix4f vp =
      (camera.projection(static_cast<double>(w) / h, 0.05, 50) * camera.view()).cast<float>();
  glUniformMatrix4fv(m.u_view_projection, 1, GL_FALSE, vp.data());
  // Key light from above, behind the viewer's left shoulder; fill from the right.
  const Eigen::Vector3d forward = (camera.target - camera.eye).normalized();
  const Eigen::Vector3d right = forward.cross(camera.up).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const Eigen::Vector3f key =
      (-0.45 * right + 0.75 * up - 0.5 * forward).normalized().cast<float>();
  const Eigen::Vector3f fill = (0.7 * right + 0.1 * up - 0.7 * forward).normalized().cast<float>();
  glUniform3f(m.u_eye, static_cast<float>(camera.eye.x()), static_cast<float>(camera.eye.y()),
              static_cast<float>(camera.eye.z()));
  glUniform3f(m.u_key, key.x(), key.y(), key.z());
  glUniform3f(m.u_fill, fill.x(), fill.y(), fill.z());
  glUniform1i(m.u_grid, 0);

  // Opaque solids first; then the grid over them; then ghosts, farthest first.
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  std::map<int, std::vector<const DrawItem*>> ghosts;
  for (const DrawItem& item : drawing.items) {
    if (item.ghost == 0) {
      m.draw(item);
    } else {
      ghosts[item.ghost].push_back(&item);
    }
  }
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  if (drawing.ground_grid) {
    glDepthMask(GL_FALSE);
    m.drawGrid(drawing);
  }
  std::vector<std::pair<double, int>> order;
  for (const auto& [id, items] : ghosts) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const DrawItem* item : items) c += item->pose.translation();
    order.emplace_back((c / static_cast<double>(items.size()) - camera.eye).norm(), id);
  }
  std::sort(order.rbegin(), order.rend());
  // Each ghost is one translucent layer: its nearest surface only, found by a depth pass.
  // Ghosts share coplanar faces (a base sliding along x): a polygon offset growing with the
  // drawing order settles those ties the same way at every pixel, so no z-fighting stripes.
  glEnable(GL_POLYGON_OFFSET_FILL);
  float offset = 0;
  for (const auto& [distance, id] : order) {
    offset -= 2;
    glPolygonOffset(0, offset);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    for (const DrawItem* item : ghosts[id]) m.draw(*item);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_LEQUAL);
    for (const DrawItem* item : ghosts[id]) m.draw(*item);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDepthMask(GL_TRUE);
  // Average s x s blocks and turn the rows top down.
  return m.surface->read(s);
}

}  // namespace fdit::viz
