#include "detectors/stereo_matcher.h"

#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <stdexcept>

#include "detectors/seed003_matcher.h"
#include "scenes/input_error.h"

namespace etasim {
namespace {

void CheckRange(const char* field, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi))  // also refuses NaN
    throw std::invalid_argument(std::string(field) + ": " + FormatValue(v) +
                                " is out of range (allowed " + FormatValue(lo) + ".." +
                                FormatValue(hi) + ")");
}

// OpenCV's matchers answer in fixed point, 1/16 px, with (min_disparity - 1) * 16 = -16 where
// they have none. Estimates above max_disparity (the 112-candidate search covers 0..111) are
// dropped so every matcher answers on the same range.
cv::Mat FromFixedPoint(const cv::Mat& fixed, int max_disparity) {
  cv::Mat out(fixed.size(), CV_32F);
  for (int y = 0; y < fixed.rows; ++y) {
    const int16_t* s = fixed.ptr<int16_t>(y);
    float* o = out.ptr<float>(y);
    for (int x = 0; x < fixed.cols; ++x) {
      const float d = float(s[x]) / 16.0f;
      o[x] = s[x] < 0 || d > float(max_disparity) ? std::numeric_limits<float>::quiet_NaN() : d;
    }
  }
  return out;
}

// OpenCV's cv::StereoBM or cv::StereoSGBM behind the interface.
class OpenCvMatcher : public StereoMatcher {
 public:
  OpenCvMatcher(std::string_view name, cv::Ptr<cv::StereoMatcher> m, int max_disparity)
      : name_(name), m_(std::move(m)), max_disparity_(max_disparity) {}
  std::string_view name() const override { return name_; }
  cv::Mat Match(const cv::Mat& left, const cv::Mat& right) override {
    CheckStereoPair(left, right);
    m_->compute(left, right, fixed_);
    return FromFixedPoint(fixed_, max_disparity_);
  }

 private:
  std::string_view name_;
  cv::Ptr<cv::StereoMatcher> m_;
  int max_disparity_;
  cv::Mat fixed_;
};

// cv::StereoBM with the values of OpenCV's sample (examples/cpp/stereo_match.cpp): x-Sobel
// prefilter capped at 31, left-right check within 1 px.
std::unique_ptr<StereoMatcher> MakeBm(const StereoMatcherOptions& o) {
  auto bm = cv::StereoBM::create(OpenCvDisparityCount(o.max_disparity), o.block_size);
  bm->setPreFilterCap(31);
  bm->setMinDisparity(0);
  bm->setTextureThreshold(o.texture_threshold);
  bm->setUniquenessRatio(o.bm_uniqueness_ratio);
  bm->setSpeckleWindowSize(o.speckle_window);
  bm->setSpeckleRange(o.speckle_range);
  bm->setDisp12MaxDiff(1);
  return std::make_unique<OpenCvMatcher>("bm", bm, o.max_disparity);
}

// cv::StereoSGBM (5 paths, MODE_SGBM) with the sample's smoothness penalties P1 = 8 w^2 and
// P2 = 32 w^2 for a grey image, prefilter cap 63 and left-right check within 1 px.
std::unique_ptr<StereoMatcher> MakeSgbm(const StereoMatcherOptions& o) {
  const int w2 = o.block_size * o.block_size;
  auto sgbm = cv::StereoSGBM::create(0, OpenCvDisparityCount(o.max_disparity), o.block_size, 8 * w2,
                                     32 * w2, 1, 63, o.sgbm_uniqueness_ratio, o.speckle_window,
                                     o.speckle_range, cv::StereoSGBM::MODE_SGBM);
  return std::make_unique<OpenCvMatcher>("sgbm", sgbm, o.max_disparity);
}

}  // namespace

void StereoMatcherOptions::Validate() const {
  CheckRange("max_disparity", max_disparity, 1, 255);
  CheckRange("block_size", block_size, 5, 15);  // StereoBM needs >= 5; 15^2 * 255 fits uint16 SADs
  if (block_size % 2 == 0)
    throw std::invalid_argument("block_size: " + std::to_string(block_size) +
                                " is even (allowed odd 5..15)");
  CheckRange("bilateral_diameter", bilateral_diameter, 1, 15);
  CheckRange("bilateral_sigma_color", bilateral_sigma_color, 1e-3, 1e4);
  CheckRange("bilateral_sigma_space", bilateral_sigma_space, 1e-3, 1e4);
  CheckRange("canny_low", canny_low, 0, 1e4);
  CheckRange("canny_high", canny_high, canny_low, 1e4);
  CheckRange("fill_cell", fill_cell, 1, 64);
  CheckRange("bm_uniqueness_ratio", bm_uniqueness_ratio, 0, 100);
  CheckRange("sgbm_uniqueness_ratio", sgbm_uniqueness_ratio, 0, 100);
  CheckRange("speckle_window", speckle_window, 0, 1e5);
  CheckRange("speckle_range", speckle_range, 0, 1024);
  CheckRange("texture_threshold", texture_threshold, 0, 1e6);
}

int OpenCvDisparityCount(int max_disparity) {
  return (max_disparity + 1 + 15) / 16 * 16;
}

void CheckStereoPair(const cv::Mat& left, const cv::Mat& right) {
  if (left.empty() || left.type() != CV_8UC1 || right.type() != CV_8UC1)
    throw std::invalid_argument("stereo matching needs two 8-bit grey images");
  if (left.size() != right.size())
    throw std::invalid_argument("stereo matching needs two images of the same size");
}

const std::vector<std::string>& StereoMatcherNames() {
  static const std::vector<std::string> names = {"seed003", "sgbm", "bm"};
  return names;
}

std::unique_ptr<StereoMatcher> MakeStereoMatcher(const std::string& name,
                                                 const StereoMatcherOptions& options) {
  try {
    options.Validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("stereo matcher option ") + e.what());
  }
  if (name == "seed003") return std::make_unique<Seed003Matcher>(options);
  if (name == "sgbm") return MakeSgbm(options);
  if (name == "bm") return MakeBm(options);
  std::string allowed;
  for (const auto& n : StereoMatcherNames()) allowed += (allowed.empty() ? "" : ", ") + n;
  throw InputError("--matcher: '" + name + "' is not a stereo matcher (allowed: " + allowed + ")");
}

}  // namespace etasim
