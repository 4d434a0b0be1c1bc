#include "detectors/v_disparity.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

namespace etasim {

cv::Mat DepthTo255(const cv::Mat& depth, double max_depth) {
  CV_Assert(depth.type() == CV_32FC1 && max_depth > 0);
  cv::Mat p(depth.size(), CV_8U);
  const float k = float(255.0 / max_depth);
  for (int v = 0; v < depth.rows; ++v) {
    const float* z = depth.ptr<float>(v);
    uint8_t* o = p.ptr<uint8_t>(v);
    for (int u = 0; u < depth.cols; ++u) {
      const float x = z[u] * k;
      // NaN and non-positive depths are "no reading"; a reading never maps to 0.
      o[u] = !(x > 0) ? 0 : uint8_t(std::clamp(std::lround(x), 1l, 255l));
    }
  }
  return p;
}

VDisparity ComputeVDisparity(const cv::Mat& p8) {
  CV_Assert(p8.type() == CV_8UC1);
  VDisparity r;
  r.counts = cv::Mat::zeros(p8.rows, 256, CV_32S);
  for (int v = 0; v < p8.rows; ++v) {
    const uint8_t* p = p8.ptr<uint8_t>(v);
    int* c = r.counts.ptr<int>(v);
    for (int u = 0; u < p8.cols; ++u) ++c[p[u]];
  }
  // Eq. (1): the cumulative value over its maximum, the image width.
  r.counts.convertTo(r.image, CV_8U, 255.0 / std::max(1, p8.cols));
  return r;
}

GroundCurve FitQuadratic(const double* v, const double* d, int n) {
  GroundCurve g;
  if (n < 3) return g;
  // Normal equations in a centred, scaled row coordinate: v^4 over 480 rows loses digits.
  double mean = 0;
  for (int i = 0; i < n; ++i) mean += v[i];
  mean /= n;
  double scale = 1;
  for (int i = 0; i < n; ++i) scale = std::max(scale, std::abs(v[i] - mean));
  cv::Matx33d A = cv::Matx33d::zeros();
  cv::Vec3d b(0, 0, 0);
  for (int i = 0; i < n; ++i) {
    const double t = (v[i] - mean) / scale;
    const cv::Vec3d x(t * t, t, 1);
    A += x * x.t();
    b += x * d[i];
  }
  cv::Vec3d s;
  if (!cv::solve(A, b, s, cv::DECOMP_CHOLESKY)) return g;
  // d = s0 t^2 + s1 t + s2 with t = (v - mean) / scale, expanded into powers of v.
  const double k = 1.0 / scale;
  g.a = s[0] * k * k;
  g.b = s[1] * k - 2 * s[0] * k * k * mean;
  g.c = s[0] * k * k * mean * mean - s[1] * k * mean + s[2];
  g.found = true;
  return g;
}

GroundCurve FitGroundCurve(const cv::Mat& counts, const GroundCurveOptions& o) {
  CV_Assert(counts.type() == CV_32SC1 && counts.cols == 256);
  int width = 0;
  for (int p = 0; p < 256; ++p) width += counts.at<int>(0, p);
  const int min_count = std::max(1, int(std::ceil(o.min_fraction * width)));
  constexpr int kNoiseDown = 2;  // levels the strip may fall going up (quantisation, noise)
  std::vector<double> rows, values;
  int prev = -1, flat = 0;
  for (int v = counts.rows - 1; v >= 0; --v) {
    const int* c = counts.ptr<int>(v);
    const int lo = prev < 0 ? 1 : std::max(1, prev - kNoiseDown),
              hi = prev < 0 ? 255 : std::min(255, prev + o.max_step);
    int best = -1;
    for (int p = hi; p >= lo; --p)
      if (c[p] >= min_count) {
        best = p;
        break;
      }
    if (best < 0) {
      if (prev < 0) continue;  // nothing at the bottom yet (no depth there)
      break;
    }
    flat = best > prev ? 0 : flat + 1;
    if (flat > o.max_flat_rows) break;
    rows.push_back(v), values.push_back(best);
    prev = std::max(prev, best);
  }
  // The flat tail is the wall the ground ran into.
  const size_t keep = rows.size() - size_t(std::min<int>(flat, int(rows.size())));
  rows.resize(keep), values.resize(keep);
  if (int(rows.size()) < o.min_rows) return {};
  GroundCurve g = FitQuadratic(rows.data(), values.data(), int(rows.size()));
  g.row_max = int(rows.front()), g.row_min = int(rows.back());
  return g;
}

}  // namespace etasim
