#pragma once
// The accelerometer every device model carries: what trials read to level the camera.

#include <Eigen/Geometry>

#include "sensors/body_mount.h"
#include "sensors/counter_rng.h"

namespace etasim {

/// Gravity minus the camera's own acceleration, in the camera frame, plus white noise of
/// `noise` m/s^2 per axis from `rng` (counters 0..2): a level camera at rest reads (0, +9.81, 0).
inline Eigen::Vector3d AccelerometerReading(const MountedCamera& camera, double noise,
                                            const CounterRng& rng) {
  const Eigen::Vector3d g_W(0, 0, -9.81);
  const Eigen::Matrix3d R_CW = camera.X_WC.linear().transpose();
  return R_CW * (g_W - camera.accel_W) +
         noise * Eigen::Vector3d(rng.Gaussian(0), rng.Gaussian(1), rng.Gaussian(2));
}

}  // namespace etasim
