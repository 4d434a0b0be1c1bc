#include "sim/engine/valid_depth.h"

#include <cmath>
#include <limits>

namespace etasim {

// A reading within this many pixels of the true disparity is valid (Middlebury's bad-1).
constexpr double kDisparityTolerance = 1.0;

double DepthCount::fraction() const {
  if (!measured || in_range == 0) return std::numeric_limits<double>::quiet_NaN();
  return double(valid) / double(in_range);
}

DepthCount CountValidDepth(const Frame& f, const SensorOptions& sensor) {
  DepthCount out;
  const auto* kinect = std::get_if<KinectOptions>(&sensor);
  if (!kinect || f.observed.depth.empty() || f.observed.depth.size() != f.truth.depth.size())
    return out;
  out.measured = true;
  const double lo = MinRange(sensor), hi = MaxRange(sensor);
  const double fb = f.observed.intrinsics.fx * kinect->baseline;
  const cv::Mat& truth = f.truth.depth;
  for (int v = 0; v < truth.rows; ++v) {
    const float* z = truth.ptr<float>(v);
    const float* d = f.observed.depth.ptr<float>(v);
    for (int u = 0; u < truth.cols; ++u) {
      if (!(z[u] >= lo && z[u] <= hi)) continue;  // NaN (no surface) is out of range too
      ++out.in_range;
      if (std::isfinite(d[u]) && d[u] > 0 && std::abs(fb / d[u] - fb / z[u]) <= kDisparityTolerance)
        ++out.valid;
    }
  }
  return out;
}

}  // namespace etasim
