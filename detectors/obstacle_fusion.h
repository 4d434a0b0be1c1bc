#pragma once
// Shared steps of the detectors: an obstacle from its points, and the fusion of everything
// found into the one Warning (seed 000 section 3.2.5: keep the nearest obstacle above a size
// threshold, then quantise its distance and direction).

#include <opencv2/core.hpp>
#include <vector>

#include "detectors/detections.h"
#include "detectors/user_frame.h"

namespace etasim {

/// Builds an obstacle from camera-frame points and their pixel mask (full resolution).
DetectedObstacle MakeObstacle(const std::vector<Eigen::Vector3f>& points_C, const UserFrame& frame,
                              const cv::Mat& mask, bool moving);

/// Height above the floor of an obstacle's lowest point, m; 0 when the image cuts it off at
/// the bottom (what is below the view is unknown: assume it stands on the floor).
double BottomHeight(const DetectedObstacle& o, double ground_height, int image_rows);

/// The warning for `d`: the nearest of its obstacles, stairs, drop and blocking wall within
/// options.far_max; at equal distance a fall (drop, stairs down) outranks the rest.
Warning FuseWarning(const Detections& d, const WarningOptions& options);

}  // namespace etasim
