#pragma once
// A frame as the device delivers it (what a detector may see) and the ground truth that
// travels beside it (what only the evaluator may see).

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>

#include "sensors/pinhole.h"

namespace etasim {

/// What the device sees. Images are row-major, width x height of `intrinsics`.
struct SensorFrame {
  uint64_t index = 0;
  double timestamp = 0.0;        ///< s since trial start.
  PinholeIntrinsics intrinsics;  ///< of the depth (IR) camera; RGB is registered to it.
  cv::Mat depth;                 ///< CV_32F, metres along the optical axis, NaN = no reading.
  cv::Mat ir;                    ///< CV_16U IR image (speckle pattern + sunlight); may be empty.
  cv::Mat rgb;                   ///< CV_8UC3 in OpenCV's BGR order; may be empty.
  cv::Mat player;  ///< CV_8U Kinect-SDK-like player index 0 = none, 1..6; may be empty.
  /** A stereo pair: CV_8U grey, rectified unless `stereo_raw`, `left` registered to
      `intrinsics`; both empty for a sensor without one. */
  cv::Mat left;
  cv::Mat right;
  double stereo_baseline = 0.0;  ///< m between the rectified cameras; 0 without a pair.
  /** The pair as the cameras took it (mount errors, lens distortion): a detector rectifies it
      first, with the device's calibration (detectors/stereo_rectifier.h). */
  bool stereo_raw = false;
  /** Accelerometer, m/s^2, camera frame: gravity minus linear acceleration, so a level camera
      at rest reads (0, +9.81, 0) (y is down). The Kinect SDK reports the same vector in g. */
  Eigen::Vector3d accel = Eigen::Vector3d(0, 9.81, 0);
};

/// Exact truth of every pixel, from the first surface each ray meets (glass included: a glass
/// door is there even though the IR pattern passes it).
struct GroundTruth {
  cv::Mat depth;      ///< CV_32F true depth along the optical axis, NaN = no surface.
  cv::Mat instance;   ///< CV_16U InstanceId, 0 = none.
  cv::Mat cls;        ///< CV_8U SemanticClass.
  cv::Mat normal;     ///< CV_32FC3 unit normal in camera frame C, facing the camera.
  cv::Mat disparity;  ///< CV_32F true disparity of the left image, px (NaN = none); stereo only.
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< camera pose in world.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< body pose in world.
};

struct Frame {
  SensorFrame observed;
  GroundTruth truth;
};

}  // namespace etasim
