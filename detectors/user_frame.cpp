#include "detectors/user_frame.h"

namespace etasim {

UserFrame UserFrame::FromAccelerometer(const Eigen::Vector3d& accel_C) {
  UserFrame f;
  if (accel_C.norm() < 1.0) return f;  // free fall or a broken reading: assume level
  const Eigen::Vector3f down = accel_C.cast<float>().normalized();
  f.up_C = -down;
  // Forward: the optical axis with its vertical part removed (a camera looking straight
  // down has none; fall back to camera -y, the image's "up" direction).
  Eigen::Vector3f fwd = Eigen::Vector3f::UnitZ() - down * down.z();
  if (fwd.norm() < 1e-3f) fwd = -Eigen::Vector3f::UnitY() - down * (-down.y());
  fwd.normalize();
  const Eigen::Vector3f right = down.cross(fwd);
  f.R_GC.row(0) = right;
  f.R_GC.row(1) = down;
  f.R_GC.row(2) = fwd;
  return f;
}

}  // namespace etasim
