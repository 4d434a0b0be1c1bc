#pragma once
// Images for people to look at: colourised depth, class colours, IR, and a 2x2 overview.

#include <opencv2/core.hpp>

#include "sensors/sensor_frame.h"

namespace etasim {

/// Turbo-coloured depth (near = blue .. far = red) over [near, far] m; no reading = black.
cv::Mat ColorizeDepth(const cv::Mat& depth, double near_m, double far_m);
/// Class-coloured label image (BGR) from a CV_8U class image.
cv::Mat ColorizeClasses(const cv::Mat& cls);
/// 8-bit view of a 16-bit IR image (auto-scaled to its 99th percentile).
cv::Mat ViewIr(const cv::Mat& ir);
/// RGB | depth / labels | IR, each with a caption.
cv::Mat Overview(const Frame& frame, double near_m, double far_m);

}  // namespace etasim
