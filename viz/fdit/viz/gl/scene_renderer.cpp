#include "fdit/viz/gl/scene_renderer.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "fdit/viz/gl/gl_api.h"
#include "fdit/viz/gl/unit_meshes.h"

namespace fdit::viz {
namespace {

// Per vertex: position and normal of the unit shape. Per instance: the model matrix (four
// columns), the normal matrix (three) and the colour.
const char* kVertexShader = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 i_model0;
layout(location = 3) in vec4 i_model1;
layout(location = 4) in vec4 i_model2;
layout(location = 5) in vec4 i_model3;
layout(location = 6) in vec3 i_normal0;
layout(location = 7) in vec3 i_normal1;
layout(location = 8) in vec3 i_normal2;
layout(location = 9) in vec4 i_color;
uniform mat4 u_view_projection;
out vec3 v_world;
out vec3 v_normal;
out vec4 v_color;
void main() {
  vec4 world = mat4(i_model0, i_model1, i_model2, i_model3) * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = mat3(i_normal0, i_normal1, i_normal2) * a_normal;
  v_color = i_color;
  gl_Position = u_view_projection * world;
}
)";

// Lit: a key light, a fill light and ambient, with a little specular. No `discard`: a
// software rasteriser (llvmpipe, SwiftShader) tests depth before it shades only for shaders
// that never discard, and the solids hide most of what is drawn behind them.
const char* kLitFragmentShader = R"(
in vec3 v_world;
in vec3 v_normal;
in vec4 v_color;
uniform vec3 u_eye;
uniform vec3 u_key;
uniform vec3 u_fill;
out vec4 o_color;
void main() {
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_eye - v_world);
  if (dot(n, v) < 0.0) n = -n;
  float diffuse = 0.62 * max(dot(n, u_key), 0.0) + 0.22 * max(dot(n, u_fill), 0.0) + 0.28;
  float specular = 0.18 * pow(max(dot(n, normalize(u_key + v)), 0.0), 48.0);
  o_color = vec4(min(v_color.rgb * diffuse + vec3(specular), vec3(1.0)), v_color.a);
}
)";

// The ground grid, a program of its own: lines every 0.25 m and stronger ones every metre,
// anti-aliased by their screen-space width; between them nothing.
const char* kGridFragmentShader = R"(
in vec3 v_world;
in vec3 v_normal;
in vec4 v_color;
out vec4 o_color;
float lines(vec2 p) {
  vec2 g = abs(fract(p - 0.5) - 0.5) / fwidth(p);
  return 1.0 - min(min(g.x, g.y), 1.0);
}
void main() {
  float a = max(0.35 * lines(v_world.xy * 4.0), 0.7 * lines(v_world.xy));
  if (a < 0.01) discard;
  o_color = vec4(v_color.rgb, a * v_color.a);
}
)";

constexpr int kInstanceFloats = 16 + 9 + 4;

struct Instance {
  float data[kInstanceFloats];
};

Instance instanceOf(const DrawItem& item) {
  Eigen::Vector3d s = item.size;
  if (item.shape == Shape::kCylinder || item.shape == Shape::kCone) {
    s = {item.size.x(), item.size.x(), item.size.z()};
  }
  if (item.shape == Shape::kSphere) s = Eigen::Vector3d::Constant(item.size.x());
  const Eigen::Affine3d placed = item.pose * Eigen::Scaling(s);
  const Eigen::Matrix4f model = placed.matrix().cast<float>();
  const Eigen::Matrix3f normal = model.topLeftCorner<3, 3>().inverse().transpose();
  Instance out{};
  std::copy(model.data(), model.data() + 16, out.data);
  std::copy(normal.data(), normal.data() + 9, out.data + 16);
  out.data[25] = static_cast<float>(item.color.r);
  out.data[26] = static_cast<float>(item.color.g);
  out.data[27] = static_cast<float>(item.color.b);
  out.data[28] = static_cast<float>(item.color.a);
  return out;
}

// Which mesh an item uses: its shape, and for spheres whether coarse.
using MeshKey = std::pair<Shape, bool>;

MeshKey meshKey(const DrawItem& item) {
  return {item.shape, item.shape == Shape::kSphere && item.coarse};
}

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei count = 0;  // indices
};

}  // namespace

struct GlSceneRenderer::Gpu {
  GLuint lit = 0, grid_program = 0;
  GLuint instances = 0;  // one stream buffer, refilled for each draw call
  std::map<MeshKey, GpuMesh> meshes;
  GpuMesh grid;
  GLint u_view_projection = -1, u_eye = -1, u_key = -1, u_fill = -1;
  GLint u_grid_view_projection = -1;

  explicit Gpu(GlslDialect dialect) {
    lit = linkGlProgram(dialect, kVertexShader, kLitFragmentShader, "3D view");
    u_view_projection = glGetUniformLocation(lit, "u_view_projection");
    u_eye = glGetUniformLocation(lit, "u_eye");
    u_key = glGetUniformLocation(lit, "u_key");
    u_fill = glGetUniformLocation(lit, "u_fill");
    grid_program = linkGlProgram(dialect, kVertexShader, kGridFragmentShader, "3D view grid");
    u_grid_view_projection = glGetUniformLocation(grid_program, "u_view_projection");
    glGenBuffers(1, &instances);
    meshes[{Shape::kBox, false}] = upload(unitBox());
    meshes[{Shape::kCylinder, false}] = upload(unitCylinder());
    meshes[{Shape::kCone, false}] = upload(unitCone());
    meshes[{Shape::kSphere, false}] = upload(unitSphere());
    meshes[{Shape::kSphere, true}] = upload(unitSphere(10, 6));
    Mesh plane;
    plane.vertices = {-1, -1, 0, 0, 0, 1, 1, -1, 0, 0, 0, 1, 1,  1, 0, 0, 0, 1,
                      -1, -1, 0, 0, 0, 1, 1, 1,  0, 0, 0, 1, -1, 1, 0, 0, 0, 1};
    grid = upload(plane);
  }

  ~Gpu() {
    auto release = [](GpuMesh& m) {
      glDeleteBuffers(1, &m.vbo);
      glDeleteBuffers(1, &m.ibo);
      glDeleteVertexArrays(1, &m.vao);
    };
    for (auto& [key, mesh] : meshes) release(mesh);
    release(grid);
    glDeleteBuffers(1, &instances);
    glDeleteProgram(lit);
    glDeleteProgram(grid_program);
  }

  GpuMesh upload(const Mesh& triangles) const {
    const IndexedMesh m = indexedMesh(triangles);
    GpuMesh g;
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(float)),
                 m.vertices.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &g.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);  // part of the vertex array's state
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint16_t)),
                 m.indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    // The per-instance attributes come from the shared instance buffer.
    glBindBuffer(GL_ARRAY_BUFFER, instances);
    constexpr auto stride = static_cast<GLsizei>(sizeof(Instance));
    auto attribute = [](GLuint location, GLint size, int first_float) {
      glEnableVertexAttribArray(location);
      glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<const void*>(first_float * sizeof(float)));
      glVertexAttribDivisor(location, 1);
    };
    for (int c = 0; c < 4; ++c) attribute(2 + c, 4, 4 * c);
    for (int c = 0; c < 3; ++c) attribute(6 + c, 3, 16 + 3 * c);
    attribute(9, 4, 25);
    glBindVertexArray(0);
    g.count = static_cast<GLsizei>(m.indices.size());
    return g;
  }

  void drawInstances(const GpuMesh& mesh, const std::vector<Instance>& batch) const {
    if (batch.empty()) return;
    glBindBuffer(GL_ARRAY_BUFFER, instances);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(batch.size() * sizeof(Instance)),
                 batch.data(), GL_STREAM_DRAW);
    glBindVertexArray(mesh.vao);
    glDrawElementsInstanced(GL_TRIANGLES, mesh.count, GL_UNSIGNED_SHORT, nullptr,
                            static_cast<GLsizei>(batch.size()));
  }

  // Every item of one layer, one call a mesh.
  void drawItems(const std::vector<const DrawItem*>& items) const {
    std::map<MeshKey, std::vector<Instance>> batches;
    for (const DrawItem* item : items) batches[meshKey(*item)].push_back(instanceOf(*item));
    for (const auto& [key, batch] : batches) drawInstances(meshes.at(key), batch);
  }

  void drawGrid(const DrawList& drawing, const Eigen::Matrix4f& view_projection) const {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    if (!drawing.items.empty()) c = drawing.bounds().center();
    DrawItem plane;
    plane.shape = Shape::kBox;  // only its instance data is used
    plane.size = Eigen::Vector3d(8.0, 8.0, 1.0);
    plane.pose = Eigen::Translation3d(c.x(), c.y(), 0.0015) * Eigen::Isometry3d::Identity();
    plane.color = {0.35, 0.36, 0.38, 0.8};
    glUseProgram(grid_program);
    glUniformMatrix4fv(u_grid_view_projection, 1, GL_FALSE, view_projection.data());
    drawInstances(grid, {instanceOf(plane)});
    glUseProgram(lit);
  }
};

GlSceneRenderer::GlSceneRenderer(GlslDialect dialect) : gpu_(std::make_unique<Gpu>(dialect)) {}
GlSceneRenderer::~GlSceneRenderer() = default;

void GlSceneRenderer::draw(const DrawList& drawing, const Camera& camera, int width, int height) {
  if (width < 1 || height < 1) throw std::invalid_argument("3D view: the size must be positive");
  const Gpu& g = *gpu_;
  glViewport(0, 0, width, height);
  glClearColor(static_cast<float>(drawing.background.r), static_cast<float>(drawing.background.g),
               static_cast<float>(drawing.background.b), 1.0f);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glUseProgram(g.lit);

  const Eigen::Matrix4f vp =
      (camera.projection(static_cast<double>(width) / height) * camera.view()).cast<float>();
  glUniformMatrix4fv(g.u_view_projection, 1, GL_FALSE, vp.data());
  // Key light from above, behind the viewer's left shoulder; fill from the right.
  const Eigen::Vector3d forward = (camera.target - camera.eye).normalized();
  const Eigen::Vector3d right = forward.cross(camera.up).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const Eigen::Vector3f key =
      (-0.45 * right + 0.75 * up - 0.5 * forward).normalized().cast<float>();
  const Eigen::Vector3f fill = (0.7 * right + 0.1 * up - 0.7 * forward).normalized().cast<float>();
  glUniform3f(g.u_eye, static_cast<float>(camera.eye.x()), static_cast<float>(camera.eye.y()),
              static_cast<float>(camera.eye.z()));
  glUniform3f(g.u_key, key.x(), key.y(), key.z());
  glUniform3f(g.u_fill, fill.x(), fill.y(), fill.z());

  // Opaque solids first; then the grid over them; then translucent layers, farthest first.
  glDisable(GL_BLEND);
  glDepthFunc(GL_LESS);
  std::vector<const DrawItem*> opaque;
  std::map<int, std::vector<const DrawItem*>> layers;
  for (const DrawItem& item : drawing.items) {
    (item.layer == 0 ? opaque : layers[item.layer]).push_back(&item);
  }
  g.drawItems(opaque);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (drawing.ground_grid) {
    glDepthMask(GL_FALSE);
    g.drawGrid(drawing, vp);
  }
  std::vector<std::pair<double, int>> order;
  for (const auto& [id, items] : layers) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const DrawItem* item : items) c += item->pose.translation();
    order.emplace_back((c / static_cast<double>(items.size()) - camera.eye).norm(), id);
  }
  std::sort(order.rbegin(), order.rend());
  // Each layer is one translucent surface: its nearest faces only, found by a depth pass.
  // Layers share coplanar faces (a base sliding along x): a polygon offset growing with the
  // drawing order settles those ties the same way at every pixel, so no z-fighting stripes.
  glEnable(GL_POLYGON_OFFSET_FILL);
  float offset = 0;
  for (const auto& [distance, id] : order) {
    offset -= 2;
    glPolygonOffset(0, offset);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    g.drawItems(layers[id]);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_LEQUAL);
    g.drawItems(layers[id]);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glBindVertexArray(0);
}

}  // namespace fdit::viz
