#include "fdit/viz/gl/unit_meshes.h"

#include <cmath>
#include <map>
#include <stdexcept>

namespace fdit::viz {
namespace {

constexpr float kPi = 3.14159265358979f;

void vertex(Mesh& m, float x, float y, float z, float nx, float ny, float nz) {
  m.vertices.insert(m.vertices.end(), {x, y, z, nx, ny, nz});
}

}  // namespace

IndexedMesh indexedMesh(const Mesh& mesh) {
  IndexedMesh out;
  std::map<std::vector<float>, std::uint16_t> seen;
  for (std::size_t v = 0; v + 6 <= mesh.vertices.size(); v += 6) {
    std::vector<float> key(mesh.vertices.begin() + static_cast<std::ptrdiff_t>(v),
                           mesh.vertices.begin() + static_cast<std::ptrdiff_t>(v + 6));
    auto found = seen.find(key);
    if (found == seen.end()) {
      if (seen.size() > 0xFFFF) throw std::invalid_argument("a mesh of over 65536 vertices");
      found = seen.emplace(key, static_cast<std::uint16_t>(seen.size())).first;
      out.vertices.insert(out.vertices.end(), key.begin(), key.end());
    }
    out.indices.push_back(found->second);
  }
  return out;
}

Mesh unitBox() {
  Mesh m;
  // Each face: outward normal n along axis a with sign s; corners from the other two axes.
  for (int a = 0; a < 3; ++a) {
    for (const float s : {-1.0f, 1.0f}) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      float corner[4][3];
      const float uv[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (int k = 0; k < 4; ++k) {
        corner[k][a] = 0.5f * s;
        corner[k][b] = 0.5f * uv[k][0];
        corner[k][c] = 0.5f * uv[k][1] * s;  // flipping keeps the winding outward
      }
      float n[3] = {0, 0, 0};
      n[a] = s;
      for (const int k : {0, 1, 2, 0, 2, 3}) {
        vertex(m, corner[k][0], corner[k][1], corner[k][2], n[0], n[1], n[2]);
      }
    }
  }
  return m;
}

Mesh unitCylinder(int segments) {
  Mesh m;
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2 * kPi * i / segments, a1 = 2 * kPi * (i + 1) / segments;
    const float c0 = std::cos(a0), s0 = std::sin(a0), c1 = std::cos(a1), s1 = std::sin(a1);
    // Side: two triangles with smooth normals.
    vertex(m, c0, s0, -0.5f, c0, s0, 0);
    vertex(m, c1, s1, -0.5f, c1, s1, 0);
    vertex(m, c1, s1, 0.5f, c1, s1, 0);
    vertex(m, c0, s0, -0.5f, c0, s0, 0);
    vertex(m, c1, s1, 0.5f, c1, s1, 0);
    vertex(m, c0, s0, 0.5f, c0, s0, 0);
    // Caps.
    vertex(m, 0, 0, 0.5f, 0, 0, 1);
    vertex(m, c0, s0, 0.5f, 0, 0, 1);
    vertex(m, c1, s1, 0.5f, 0, 0, 1);
    vertex(m, 0, 0, -0.5f, 0, 0, -1);
    vertex(m, c1, s1, -0.5f, 0, 0, -1);
    vertex(m, c0, s0, -0.5f, 0, 0, -1);
  }
  return m;
}

Mesh unitSphere(int slices, int stacks) {
  Mesh m;
  auto point = [&](int i, int j, float out[3]) {
    const float theta = kPi * j / stacks, phi = 2 * kPi * i / slices;
    out[0] = std::sin(theta) * std::cos(phi);
    out[1] = std::sin(theta) * std::sin(phi);
    out[2] = std::cos(theta);
  };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      float p[4][3];
      point(i, j, p[0]);
      point(i, j + 1, p[1]);
      point(i + 1, j + 1, p[2]);
      point(i + 1, j, p[3]);
      for (const int k : {0, 1, 2, 0, 2, 3}) {
        vertex(m, p[k][0], p[k][1], p[k][2], p[k][0], p[k][1], p[k][2]);
      }
    }
  }
  return m;
}

Mesh unitCone(int segments) {
  Mesh m;
  // The side's normal leans up by the slope: radius 1 over height 1.
  const float k = 1 / std::sqrt(2.0f);
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2 * kPi * i / segments, a1 = 2 * kPi * (i + 1) / segments;
    const float am = 0.5f * (a0 + a1);
    const float c0 = std::cos(a0), s0 = std::sin(a0), c1 = std::cos(a1), s1 = std::sin(a1);
    vertex(m, c0, s0, -0.5f, k * c0, k * s0, k);
    vertex(m, c1, s1, -0.5f, k * c1, k * s1, k);
    vertex(m, 0, 0, 0.5f, k * std::cos(am), k * std::sin(am), k);
    vertex(m, 0, 0, -0.5f, 0, 0, -1);
    vertex(m, c1, s1, -0.5f, 0, 0, -1);
    vertex(m, c0, s0, -0.5f, 0, 0, -1);
  }
  return m;
}

}  // namespace fdit::viz
