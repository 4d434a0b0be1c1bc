#pragma once
// R v for 3x3 float matrices, spelled out. In the per-pixel and per-point loops GCC leaves
// Eigen's fixed-size product as an out-of-line call; this is the same sums in Eigen's order
// (its unrolled reduction halves the row: R(i,0) v0 + (R(i,1) v1 + R(i,2) v2)), so the same
// floats, inline.

#include <Eigen/Core>

namespace etasim {

inline Eigen::Vector3f Rotate3(const Eigen::Matrix3f& R, const Eigen::Vector3f& v) {
  return {R(0, 0) * v.x() + (R(0, 1) * v.y() + R(0, 2) * v.z()),
          R(1, 0) * v.x() + (R(1, 1) * v.y() + R(1, 2) * v.z()),
          R(2, 0) * v.x() + (R(2, 1) * v.y() + R(2, 2) * v.z())};
}

}  // namespace etasim
