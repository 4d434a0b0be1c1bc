#pragma once
// Stereo matchers: a rectified grey pair in, the disparity of the LEFT image out. One interface
// for OpenCV's block matcher and semi-global matcher (the references) and the seed 003 edge
// matcher (detectors/seed003_matcher.h), chosen by name.

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace etasim {

/// The options of every matcher, declared once. Defaults are the seed's where seed 003 §IV
/// gives a value, otherwise the cited source's.
struct StereoMatcherOptions {
  /// Largest disparity searched, px, inclusive: candidates are d = 0..max_disparity. 110 is
  /// seed 003 §IV ("varying the value of d between 0 and 110", 111 candidates, obstacles at
  /// 2 m). OpenCV's matchers need a multiple of 16 candidates: they search 0..111 (112) and
  /// estimates above max_disparity are dropped, so all three answer on the same range.
  int max_disparity = 110;
  /// SAD window side, px (odd). Seed 003 §IV: "the window size of 9 x 9 gave the optimum
  /// results" at 640x480; used by bm and seed003, and as SGBM's block size.
  int block_size = 9;

  // seed003 only. Seed 003 §IV names the bilateral filter and Canny without parameters.
  /// cv::bilateralFilter diameter, px: 5, OpenCV's advice for real-time use ("large filters
  /// (d > 5) are very slow", cv::bilateralFilter documentation).
  int bilateral_diameter = 5;
  /// cv::bilateralFilter sigmas (grey levels, px): 50 each, inside the range where OpenCV's
  /// documentation says the filter smooths noise but keeps edges ("small (< 10) ... not much
  /// effect, large (> 150) ... cartoonish").
  double bilateral_sigma_color = 50.0;
  double bilateral_sigma_space = 50.0;
  /// Canny hysteresis thresholds on the filtered grey image: 50 / 150, the 1:3 low:high ratio
  /// Canny recommends (OpenCV's Canny tutorial), Sobel aperture 3.
  double canny_low = 50.0;
  double canny_high = 150.0;
  /// Side of the coarse grid cells of the bicubic fill, px (detectors/seed003_matcher.h): about
  /// the 9x9 window, so one cell holds one window's worth of edge disparities.
  int fill_cell = 8;

  // bm and sgbm only: OpenCV's own sample values (samples/cpp/stereo_match.cpp, shipped by
  // opencv-doc as examples/cpp/stereo_match.cpp).
  /// A best cost must beat the second best by this many percent, else no estimate (sample: 15
  /// for BM, 10 for SGBM).
  int bm_uniqueness_ratio = 15;
  int sgbm_uniqueness_ratio = 10;
  /// Speckle filter: blobs under 100 px whose disparity varies by more than 32/16 = 2 px are
  /// removed (the sample's 100 and 32).
  int speckle_window = 100;
  int speckle_range = 32;
  /// BM's texture threshold: windows whose summed |x-derivative| is under this are left without
  /// an estimate (the sample's 10): how passive stereo fails on texture-less walls.
  int texture_threshold = 10;

  /// Throws std::invalid_argument naming the field and its allowed range.
  void Validate() const;
};

class StereoMatcher {
 public:
  virtual ~StereoMatcher() = default;
  virtual std::string_view name() const = 0;
  /// `left`, `right`: rectified CV_8UC1 images of equal size (std::invalid_argument otherwise).
  /// Returns CV_32FC1 disparity in px of the left image (left x minus right x), NaN where the
  /// matcher has no estimate.
  virtual cv::Mat Match(const cv::Mat& left, const cv::Mat& right) = 0;
};

/// The registered names: "seed003", "sgbm", "bm".
const std::vector<std::string>& StereoMatcherNames();

/// The matcher called `name`; an unknown name or invalid options throw etasim::InputError
/// naming --matcher (resp. the option) and what is allowed.
std::unique_ptr<StereoMatcher> MakeStereoMatcher(const std::string& name,
                                                 const StereoMatcherOptions& options = {});

/// OpenCV's matchers need a multiple of 16 candidates: the smallest that covers 0..max_disparity.
int OpenCvDisparityCount(int max_disparity);

/// Throws std::invalid_argument unless left and right are non-empty CV_8UC1 of the same size.
void CheckStereoPair(const cv::Mat& left, const cv::Mat& right);

}  // namespace etasim
