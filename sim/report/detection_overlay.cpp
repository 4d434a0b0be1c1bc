#include "sim/report/detection_overlay.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "sim/report/image_previews.h"

namespace etasim {

cv::Mat DetectionOverlay(const SensorFrame& f, const Detections& d, double near_m, double far_m) {
  // A stereo device has no depth image: its left camera is what the detector looked at.
  cv::Mat base;
  if (!f.depth.empty())
    base = ColorizeDepth(f.depth, near_m, far_m);
  else if (!f.left.empty())
    cv::cvtColor(f.left, base, cv::COLOR_GRAY2BGR);
  else
    base = cv::Mat(f.intrinsics.height, f.intrinsics.width, CV_8UC3, cv::Scalar::all(0));
  // Grey depth underneath so the tints read: ground blue, walls red, other planes grey,
  // obstacles yellow, people magenta, stairs / drops green.
  cv::Mat grey;
  cv::cvtColor(base, grey, cv::COLOR_BGR2GRAY);
  cv::cvtColor(grey, base, cv::COLOR_GRAY2BGR);
  const cv::Vec3b tint[] = {{0, 0, 0},     {255, 120, 0}, {0, 0, 230}, {160, 160, 160},
                            {0, 220, 255}, {255, 0, 255}, {0, 200, 0}};
  // Labels come at the detector's block size: an odd-sized depth image has a last row or column
  // they do not cover, which stays untinted.
  const bool labelled = !d.labels.empty() && d.labels.type() == CV_8UC1;
  const int rows = labelled ? std::min(base.rows, d.labels.rows) : 0;
  const int cols = labelled ? std::min(base.cols, d.labels.cols) : 0;
  for (int v = 0; v < rows; ++v)
    for (int u = 0; u < cols; ++u) {
      const uint8_t l = d.labels.at<uint8_t>(v, u);
      if (l == 0 || l > 6) continue;
      cv::Vec3b& px = base.at<cv::Vec3b>(v, u);
      for (int k = 0; k < 3; ++k) px[k] = uint8_t((px[k] + 2 * tint[l][k]) / 3);
    }
  char text[128];
  for (const auto& o : d.obstacles) {
    const cv::Scalar c = o.moving ? cv::Scalar(255, 0, 255) : cv::Scalar(0, 255, 255);
    cv::rectangle(base, o.rect, c, 2);
    std::snprintf(text, sizeof text, "%s %.2f m", o.moving ? "moving" : "obstacle", o.distance);
    cv::putText(base, text, {o.rect.x, std::max(12, o.rect.y - 4)}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                c, 1, cv::LINE_AA);
  }
  const Warning& w = d.warning;
  if (w.cls == Warning::Class::kNone)
    std::snprintf(text, sizeof text, "t=%.2f  warning: none", d.timestamp);
  else
    std::snprintf(text, sizeof text, "t=%.2f  warning: %s %s %s %.2f m", d.timestamp,
                  std::string(ToString(w.cls)).c_str(), std::string(ToString(w.direction)).c_str(),
                  std::string(ToString(w.level)).c_str(), w.distance);
  cv::rectangle(base, {0, 0, base.cols, 26}, {0, 0, 0}, cv::FILLED);
  cv::putText(base, text, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {255, 255, 255}, 1, cv::LINE_AA);
  if (!d.ground_found)
    cv::putText(base, "no ground", {6, 44}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 255}, 1,
                cv::LINE_AA);
  return base;
}

}  // namespace etasim
