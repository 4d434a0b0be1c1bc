#include "scenes/mesh.h"

#include <cmath>
#include <numbers>

namespace etasim {

void TriangleMesh::Append(const TriangleMesh& other) {
  const int base = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

TriangleMesh& TriangleMesh::Transform(const Eigen::Isometry3f& X) {
  for (auto& v : vertices) v = X * v;
  return *this;
}

TriangleMesh& TriangleMesh::Scale(const Eigen::Vector3f& s) {
  for (auto& v : vertices) v = v.cwiseProduct(s);
  return *this;
}

Aabb TriangleMesh::Bounds() const {
  Aabb b;
  for (const auto& v : vertices) b.Extend(v);
  return b;
}

bool TriangleMesh::IndicesInRange() const {
  const int n = int(vertices.size());
  for (const auto& t : triangles)
    if ((t.array() < 0).any() || (t.array() >= n).any()) return false;
  return true;
}

TriangleMesh MakeBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                            i & 4 ? hi.z() : lo.z());
  // Faces as quads (a, b, c, d) counter-clockwise from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

TriangleMesh MakeQuad(const Eigen::Vector3f& corner, const Eigen::Vector3f& u,
                      const Eigen::Vector3f& v) {
  TriangleMesh m;
  m.vertices = {corner, corner + u, corner + u + v, corner + v};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TriangleMesh MakeFrustum(float r0, float r1, float h, int segments) {
  TriangleMesh m;
  const float step = 2.0f * std::numbers::pi_v<float> / static_cast<float>(segments);
  for (int i = 0; i < segments; ++i) {
    const float a = step * static_cast<float>(i);
    m.vertices.emplace_back(r0 * std::cos(a), r0 * std::sin(a), 0.0f);
    m.vertices.emplace_back(r1 * std::cos(a), r1 * std::sin(a), h);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0f, 0.0f, 0.0f);
  m.vertices.emplace_back(0.0f, 0.0f, h);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
    m.triangles.emplace_back(b0, b1, t1);
    m.triangles.emplace_back(b0, t1, t0);
    m.triangles.emplace_back(bottom, b1, b0);
    m.triangles.emplace_back(bottom + 1, t0, t1);
  }
  return m;
}

TriangleMesh MakeEllipsoid(const Eigen::Vector3f& s, int rings, int segments) {
  TriangleMesh m;
  const float pi = std::numbers::pi_v<float>;
  m.vertices.emplace_back(0.0f, 0.0f, -s.z());
  for (int r = 1; r < rings; ++r) {
    const float phi = -pi / 2 + pi * static_cast<float>(r) / static_cast<float>(rings);
    for (int k = 0; k < segments; ++k) {
      const float th = 2 * pi * static_cast<float>(k) / static_cast<float>(segments);
      m.vertices.emplace_back(s.x() * std::cos(phi) * std::cos(th),
                              s.y() * std::cos(phi) * std::sin(th), s.z() * std::sin(phi));
    }
  }
  const int top = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0f, 0.0f, s.z());
  auto idx = [&](int r, int k) { return 1 + (r - 1) * segments + (k % segments); };
  for (int k = 0; k < segments; ++k) m.triangles.emplace_back(0, idx(1, k + 1), idx(1, k));
  for (int r = 1; r < rings - 1; ++r)
    for (int k = 0; k < segments; ++k) {
      m.triangles.emplace_back(idx(r, k), idx(r, k + 1), idx(r + 1, k + 1));
      m.triangles.emplace_back(idx(r, k), idx(r + 1, k + 1), idx(r + 1, k));
    }
  for (int k = 0; k < segments; ++k)
    m.triangles.emplace_back(top, idx(rings - 1, k), idx(rings - 1, k + 1));
  return m;
}

TriangleMesh MakeLimb(float r, float length, int segments) {
  TriangleMesh m = MakeCylinder(r, length, segments);
  m.Transform(Eigen::Isometry3f(Eigen::Translation3f(0, 0, -length)));
  TriangleMesh top = MakeEllipsoid({r, r, r}, 6, segments);
  TriangleMesh bottom = top;
  bottom.Transform(Eigen::Isometry3f(Eigen::Translation3f(0, 0, -length)));
  m.Append(top);
  m.Append(bottom);
  return m;
}

Eigen::Isometry3f PlanarPose(float x, float y, float z, float yaw) {
  Eigen::Isometry3f X = Eigen::Isometry3f::Identity();
  X.translate(Eigen::Vector3f(x, y, z));
  X.rotate(Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()));
  return X;
}

}  // namespace etasim
