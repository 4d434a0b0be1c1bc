#pragma once
// The disparity algorithm of seed 003 §IV (Fig. 7), stage by stage:
//  1. grey, rectified input (the caller converts and rectifies: seed 003 §IV pre-processing a-b);
//  2. cv::bilateralFilter of both images ("to enhance the edge information and remove noise", c);
//  3. Canny edges of the filtered left image (d);
//  4. at each left edge pixel, the SAD of a 9x9 window of the filtered grey images for every d in
//     0..110 (eq. 1), and winner-takes-all: the d of the smallest SAD, an integer;
//  5. "a bicubic interpolation technique ... to calculate the disparity at other non-edge
//     locations" (the fill below);
//  6. "linear mapping ... pixel values between 0 and 255": ScaleDisparity255.
// Reading of eq. 1: the paper matches "the edge detected images" and writes the SAD of I_l and
// I_r; SAD over binary edge maps ties for most d, so the SAD is taken over the filtered grey
// images and the edges choose WHERE to match (what "working on edge detected images helped to
// increase the processing speed" needs). Only the left edge map is used, so only it is computed.
// Candidates whose window leaves the right image (d > x - 4) are not searched; edge pixels
// whose window leaves the left image have no estimate.
//
// The fill. The paper names bicubic interpolation and nothing more; bicubic interpolation needs a
// regular grid, and edge pixels are scattered. So: the sparse disparities are reduced to a coarse
// grid (cells of fill_cell px; each cell the median of its edge disparities, robust to WTA
// outliers), empty cells take the mean of their filled neighbours, ring by ring, until every cell
// has a value, and cv::resize(INTER_CUBIC) brings the grid to full size. Edge pixels keep their
// matched value; the rest take the interpolated one, clamped to 0..max_disparity (bicubic
// overshoots). The map is dense, as the paper's is, unless the image has no edge at all (then all
// NaN: there is nothing to interpolate from).

#include <opencv2/core.hpp>

#include "detectors/stereo_matcher.h"

namespace etasim {

class Seed003Matcher : public StereoMatcher {
 public:
  /// Throws std::invalid_argument when the options are invalid.
  explicit Seed003Matcher(const StereoMatcherOptions& options);
  std::string_view name() const override { return "seed003"; }
  /// Stages 2-5: the dense, filled disparity.
  cv::Mat Match(const cv::Mat& left, const cv::Mat& right) override;
  /// Stages 2-4: disparity at left edge pixels only, NaN elsewhere.
  cv::Mat MatchEdges(const cv::Mat& left, const cv::Mat& right);
  /// The edge map (CV_8U, 255 = edge) of the last MatchEdges/Match call.
  const cv::Mat& edges() const { return edges_; }

 private:
  StereoMatcherOptions o_;
  cv::Mat left_f_, right_f_, edges_, padded_;  // reused between calls: no allocation per frame
};

/// Stages 2-3 alone: Canny edges (CV_8U, 255 = edge) of the bilateral-filtered image.
cv::Mat Seed003Edges(const cv::Mat& grey, const StereoMatcherOptions& options);

/// Stage 5 alone: fills a sparse CV_32F disparity (NaN = none) to a dense one, as above.
cv::Mat FillDisparityBicubic(const cv::Mat& sparse, int cell, int max_disparity);

/// The seed's 0..255 map (stage 6): CV_8U round(d * 255 / max_disparity), clamped to 0..255, so
/// d = max_disparity (110 px by default) maps to 255 and d = 0 to 0; NaN maps to 0 (no estimate
/// reads as "far"). On the default scale seed 003 Table 2's "mode > 130" means d > 56.1 px and
/// Table 3's "mode > 100" means d > 43.1 px.
cv::Mat ScaleDisparity255(const cv::Mat& disparity, int max_disparity = 110);

}  // namespace etasim
