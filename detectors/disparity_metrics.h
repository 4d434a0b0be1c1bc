#pragma once
// How close an estimated disparity is to the truth, in the terms of the stereo benchmarks
// (Middlebury's bad-pixel rates, KITTI's coverage): what `etasim disparity --truth` reports.

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <opencv2/core.hpp>

namespace etasim {

struct DisparityMetrics {
  int64_t truth_pixels = 0;  ///< pixels with a truth value
  int64_t both_pixels = 0;   ///< pixels with a truth value and an estimate
  /// both_pixels / truth_pixels: how much of the truth the matcher covers (0 when no truth).
  double coverage = 0;
  /// Over the pixels both have: the fraction with |estimate - truth| > 1 px, resp. > 2 px
  /// (strictly greater, as Middlebury counts a bad pixel), and the mean |estimate - truth|, px.
  /// All 0 when both_pixels is 0.
  double bad1 = 0, bad2 = 0, mean_abs_error_px = 0;
};

/// `estimate`, `truth`: CV_32FC1 of the same size, NaN = none (std::invalid_argument otherwise).
DisparityMetrics CompareDisparity(const cv::Mat& estimate, const cv::Mat& truth);

void to_json(nlohmann::json& j, const DisparityMetrics& m);

}  // namespace etasim
