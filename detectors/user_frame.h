#pragma once
// The gravity-aligned user frame G from the accelerometer (seed 000 section 3.2.1 rotates by
// the Kinect's gravity vector): origin at the sensor, y_G down, z_G forward (horizontal), x_G
// right. Planes are classified by rotating their coefficients into G, never the cloud
// (rotating the cloud breaks PCL's organized depth-jump logic, which reads point.z).

#include <Eigen/Geometry>

#include "scenes/rotate3.h"

namespace etasim {

struct UserFrame {
  Eigen::Matrix3f R_GC = Eigen::Matrix3f::Identity();  ///< rotates camera-frame vectors into G
  Eigen::Vector3f up_C{0, -1, 0};                      ///< unit up in the camera frame

  /// From an accelerometer reading in the camera frame (gravity minus acceleration, m/s^2).
  /// A reading too small to carry a direction gives the level-camera frame.
  static UserFrame FromAccelerometer(const Eigen::Vector3d& accel_C);
  Eigen::Vector3f ToG(const Eigen::Vector3f& p_C) const {
    return Rotate3(R_GC, p_C);
  }  // per point: inline
  /// Height of a camera-frame point above the sensor (+ up), m.
  float Up(const Eigen::Vector3f& p_C) const { return up_C.dot(p_C); }
};

}  // namespace etasim
