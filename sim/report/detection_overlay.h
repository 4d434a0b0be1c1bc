#pragma once
// Detection overlays for people to look at: depth with the planes tinted, obstacle boxes with
// their distances, and the warning.

#include <opencv2/core.hpp>

#include "detectors/detections.h"
#include "sensors/sensor_frame.h"

namespace etasim {

cv::Mat DetectionOverlay(const SensorFrame& frame, const Detections& d, double near_m,
                         double far_m);

}  // namespace etasim
