#include "core/sim/mesh.h"

#include <algorithm>
#include <cmath>

namespace ag::sim {
namespace {
constexpr float kPiF = 3.14159265358979f;
}

void Mesh::Append(const Mesh& other) {
  const int base = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles)
    triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

float Mesh::Radius() const {
  float r = 0;
  for (const auto& v : vertices) r = std::max(r, v.position.norm());
  return r;
}

Mesh MakeEllipsoid(const Eigen::Vector3f& s, int rings, int segments, const UvFunction& uv) {
  return MakeEllipsoidPart(s, rings, segments, 0.0f, 2.0f * kPiF, uv);
}

Mesh MakeEllipsoidPart(const Eigen::Vector3f& s, int rings, int segments, float lon_start,
                       float lon_end, const UvFunction& uv) {
  Mesh m;
  for (int i = 0; i <= rings; ++i) {
    const float lat = kPiF * (static_cast<float>(i) / rings - 0.5f);  // -pi/2 (bottom) .. pi/2
    for (int j = 0; j <= segments; ++j) {
      const float lon = lon_start + (lon_end - lon_start) * static_cast<float>(j) / segments;
      // Unit sphere direction; longitude 0 faces +z.
      const Eigen::Vector3f d(std::cos(lat) * std::sin(lon), std::sin(lat),
                              std::cos(lat) * std::cos(lon));
      Vertex v;
      v.position = d.cwiseProduct(s);
      v.normal = d.cwiseQuotient(s).normalized();  // gradient of the implicit surface
      v.uv = uv ? uv(v.position, v.normal)
                : Eigen::Vector2f(256.0f * j / segments, 256.0f * (rings - i) / rings);
      m.vertices.push_back(v);
    }
  }
  const int row = segments + 1;
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const int a = i * row + j, b = a + 1, c = a + row, d = c + 1;
      if (i > 0) m.triangles.push_back({a, b, d});
      if (i < rings - 1) m.triangles.push_back({a, d, c});
    }
  }
  return m;
}

Mesh MakeQuad(float w, float h, float tw, float th) {
  Mesh m;
  const Eigen::Vector3f n(0, 0, 1);
  m.vertices = {{{-w / 2, -h / 2, 0}, n, {0, th}},
                {{w / 2, -h / 2, 0}, n, {tw, th}},
                {{w / 2, h / 2, 0}, n, {tw, 0}},
                {{-w / 2, h / 2, 0}, n, {0, 0}}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

Mesh MakeBox(const Eigen::Vector3f& size, float tpm) {
  Mesh m;
  const Eigen::Vector3f h = size / 2;
  // Each face: normal, and two in-plane axes (u, v) with their half extents.
  struct Face {
    Eigen::Vector3f n, u, v;
  };
  const Face faces[6] = {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
                         {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                         {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
  for (const Face& f : faces) {
    const float du = std::abs(f.u.dot(h)), dv = std::abs(f.v.dot(h));
    const Eigen::Vector3f centre = f.n.cwiseProduct(h);
    const int base = static_cast<int>(m.vertices.size());
    const float su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
    for (int k = 0; k < 4; ++k) {
      Vertex vert;
      vert.position = centre + su[k] * du * f.u + sv[k] * dv * f.v;
      vert.normal = f.n;
      vert.uv = Eigen::Vector2f((su[k] + 1) * du * tpm, (1 - sv[k]) * dv * tpm);
      m.vertices.push_back(vert);
    }
    m.triangles.push_back({base, base + 1, base + 2});
    m.triangles.push_back({base, base + 2, base + 3});
  }
  return m;
}

Mesh MakeCylinder(float r, float height, int segments, float tw, float th) {
  Mesh m;
  for (int j = 0; j <= segments; ++j) {
    const float a = 2.0f * kPiF * j / segments;
    const Eigen::Vector3f n(std::sin(a), 0, std::cos(a));
    const float u = tw * j / segments;
    m.vertices.push_back({Eigen::Vector3f(r * n.x(), 0, r * n.z()), n, {u, th}});
    m.vertices.push_back({Eigen::Vector3f(r * n.x(), height, r * n.z()), n, {u, 0}});
  }
  for (int j = 0; j < segments; ++j) {
    const int a = 2 * j, b = a + 1, c = a + 2, d = a + 3;
    m.triangles.push_back({a, c, d});
    m.triangles.push_back({a, d, b});
  }
  for (int cap = 0; cap < 2; ++cap) {
    const float y = cap ? height : 0.0f;
    const Eigen::Vector3f n(0, cap ? 1.0f : -1.0f, 0);
    const int centre = static_cast<int>(m.vertices.size());
    m.vertices.push_back({Eigen::Vector3f(0, y, 0), n, {tw / 2, th / 2}});
    for (int j = 0; j <= segments; ++j) {
      const float a = 2.0f * kPiF * j / segments;
      m.vertices.push_back(
          {Eigen::Vector3f(r * std::sin(a), y, r * std::cos(a)),
           n,
           {tw / 2 + 0.25f * tw * std::sin(a), th / 2 + 0.25f * th * std::cos(a)}});
    }
    for (int j = 0; j < segments; ++j) {
      if (cap)
        m.triangles.push_back({centre, centre + 1 + j, centre + 2 + j});
      else
        m.triangles.push_back({centre, centre + 2 + j, centre + 1 + j});
    }
  }
  return m;
}

}  // namespace ag::sim
