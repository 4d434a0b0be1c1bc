#pragma once
// Pinhole intrinsics, OpenCV camera frame C: x right, y down, z forward (docs/ARCHITECTURE.md §2).

#include <Eigen/Core>

namespace etasim {

struct PinholeIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 580.0, fy = 580.0;  ///< px
  double cx = 319.5, cy = 239.5;  ///< px; pixel centres are at integer coordinates.

  /// Unit-depth ray through pixel (u, v): (x/z, y/z, 1).
  Eigen::Vector3d Ray(double u, double v) const { return {(u - cx) / fx, (v - cy) / fy, 1.0}; }
  /// 3-D point in C of pixel (u, v) at depth z.
  Eigen::Vector3d Unproject(double u, double v, double z) const { return Ray(u, v) * z; }
  /// Pixel of a point in C (z > 0).
  Eigen::Vector2d Project(const Eigen::Vector3d& p) const {
    return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
  }
  /// Intrinsics of the image downsampled by an integer block factor (block averaging).
  PinholeIntrinsics Downsampled(int factor) const {
    PinholeIntrinsics k = *this;
    k.width = width / factor;
    k.height = height / factor;
    k.fx = fx / factor;
    k.fy = fy / factor;
    k.cx = (cx + 0.5) / factor - 0.5;
    k.cy = (cy + 0.5) / factor - 0.5;
    return k;
  }
};

}  // namespace etasim
