#pragma once
// Triangle meshes and the primitive shapes procedural geometry is built from.

#include <Eigen/Geometry>
#include <vector>

namespace etasim {

/// Axis-aligned box.
struct Aabb {
  Eigen::Vector3f min = Eigen::Vector3f::Constant(1e30f);
  Eigen::Vector3f max = Eigen::Vector3f::Constant(-1e30f);
  bool Empty() const { return (min.array() > max.array()).any(); }
  void Extend(const Eigen::Vector3f& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void Extend(const Aabb& b) {
    if (!b.Empty()) {
      Extend(b.min);
      Extend(b.max);
    }
  }
};

/// Indexed triangle mesh, counter-clockwise triangles seen from outside (normals point out).
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;

  void Append(const TriangleMesh& other);
  TriangleMesh& Transform(const Eigen::Isometry3f& X);
  /// Non-uniform scale about the origin (for sizing unit shapes); keeps winding (scales > 0).
  TriangleMesh& Scale(const Eigen::Vector3f& s);
  Aabb Bounds() const;
  bool Empty() const { return triangles.empty(); }
  /// Whether every triangle names vertices that exist (loaders check; consumers may assert).
  bool IndicesInRange() const;
};

// Primitive builders. All are closed surfaces unless stated, in their own frame.

/// Box between two corners.
TriangleMesh MakeBox(const Eigen::Vector3f& min, const Eigen::Vector3f& max);
/// Axis-aligned quad facing `normal` (+/- x, y or z); a single two-sided-by-intent rectangle.
TriangleMesh MakeQuad(const Eigen::Vector3f& corner, const Eigen::Vector3f& edge_u,
                      const Eigen::Vector3f& edge_v);
/// Frustum (cone section) around +z from z = 0 (radius r0) to z = h (radius r1), capped.
TriangleMesh MakeFrustum(float r0, float r1, float h, int segments = 24);
inline TriangleMesh MakeCylinder(float r, float h, int segments = 24) {
  return MakeFrustum(r, r, h, segments);
}
/// Ellipsoid centred at the origin with semi-axes (a, b, c).
TriangleMesh MakeEllipsoid(const Eigen::Vector3f& semi_axes, int rings = 10, int segments = 16);
/// Capsule-like limb: cylinder of radius r from the origin down to z = -length, rounded ends.
TriangleMesh MakeLimb(float r, float length, int segments = 12);

/// Rotation about world z by yaw (radians) followed by translation.
Eigen::Isometry3f PlanarPose(float x, float y, float z, float yaw);

}  // namespace etasim
