#include "sim/report/image_previews.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "scenes/semantic_class.h"

namespace etasim {

cv::Mat ColorizeDepth(const cv::Mat& depth, double near_m, double far_m) {
  cv::Mat gray(depth.size(), CV_8U);
  cv::Mat invalid(depth.size(), CV_8U);
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const float z = depth.at<float>(v, u);
      const bool bad = !std::isfinite(z);
      invalid.at<uint8_t>(v, u) = bad;
      gray.at<uint8_t>(v, u) =
          bad ? 0 : cv::saturate_cast<uint8_t>(255.0 * (z - near_m) / (far_m - near_m));
    }
  cv::Mat color;
  cv::applyColorMap(gray, color, cv::COLORMAP_TURBO);
  color.setTo(cv::Scalar(0, 0, 0), invalid);
  return color;
}

cv::Mat ColorizeClasses(const cv::Mat& cls) {
  cv::Mat out(cls.size(), CV_8UC3);
  for (int v = 0; v < cls.rows; ++v)
    for (int u = 0; u < cls.cols; ++u) {
      const auto c = ClassColor(static_cast<SemanticClass>(cls.at<uint8_t>(v, u)));
      out.at<cv::Vec3b>(v, u) = cv::Vec3b(c[2], c[1], c[0]);
    }
  return out;
}

cv::Mat ViewIr(const cv::Mat& ir) {
  if (ir.empty()) return {};
  std::vector<uint16_t> values(ir.begin<uint16_t>(), ir.end<uint16_t>());
  const size_t k = values.size() * 99 / 100;
  std::nth_element(values.begin(), values.begin() + k, values.end());
  const double top = std::max<double>(1.0, values[k]);
  cv::Mat out;
  ir.convertTo(out, CV_8U, 255.0 / top);
  cv::cvtColor(out, out, cv::COLOR_GRAY2BGR);
  return out;
}

namespace {
cv::Mat Captioned(const cv::Mat& img, const std::string& text, cv::Size size) {
  cv::Mat out = cv::Mat::zeros(size, CV_8UC3);
  if (!img.empty()) cv::resize(img, out, size, 0, 0, cv::INTER_NEAREST);
  cv::putText(out, text, {8, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 3, cv::LINE_AA);
  cv::putText(out, text, {8, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {255, 255, 255}, 1, cv::LINE_AA);
  return out;
}
}  // namespace

cv::Mat Overview(const Frame& f, double near_m, double far_m) {
  const cv::Size s(f.observed.depth.cols, f.observed.depth.rows);
  char t[64];
  std::snprintf(t, sizeof t, "t = %.2f s", f.observed.timestamp);
  cv::Mat top, bottom, all;
  cv::hconcat(Captioned(f.observed.rgb, std::string("RGB  ") + t, s),
              Captioned(ColorizeDepth(f.observed.depth, near_m, far_m),
                        "Kinect depth (black: no reading)", s),
              top);
  cv::hconcat(Captioned(ColorizeClasses(f.truth.cls), "ground-truth classes", s),
              Captioned(ViewIr(f.observed.ir), "IR (speckle + sunlight)", s), bottom);
  cv::vconcat(top, bottom, all);
  return all;
}

}  // namespace etasim
