#include "detectors/organized_cloud.h"

#include <cmath>
#include <limits>
#include <vector>
#include <opencv2/imgproc.hpp>

namespace etasim {

cv::Mat DownsampleDepth(const cv::Mat& depth, int factor, int min_valid) {
  CV_Assert(depth.type() == CV_32F && factor >= 1);
  const int w = depth.cols / factor, h = depth.rows / factor;
  cv::Mat out(h, w, CV_32F);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      float sum = 0;
      int n = 0;
      for (int dv = 0; dv < factor; ++dv) {
        const float* row = depth.ptr<float>(v * factor + dv) + u * factor;
        for (int du = 0; du < factor; ++du)
          if (std::isfinite(row[du])) sum += row[du], ++n;
      }
      out.at<float>(v, u) = n >= min_valid ? sum / float(n) : nan;
    }
  return out;
}

void FillIsolatedHoles(cv::Mat& depth) {
  cv::Mat src = depth.clone();
  for (int v = 1; v + 1 < depth.rows; ++v)
    for (int u = 1; u + 1 < depth.cols; ++u) {
      if (std::isfinite(src.at<float>(v, u))) continue;
      float sum = 0;
      int n = 0;
      for (const auto& [dv, du] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
        const float z = src.at<float>(v + dv, u + du);
        if (std::isfinite(z)) sum += z, ++n;
      }
      if (n >= 3) depth.at<float>(v, u) = sum / float(n);
    }
}

pcl::PointCloud<pcl::PointXYZ>::Ptr ToOrganizedCloud(const cv::Mat& depth, const PinholeIntrinsics& K) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(depth.cols, depth.rows);
  cloud->is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // The ray of a pixel is (x_u, y_v, 1): one division per column and per row, not per pixel
  // (the same floats as dividing per pixel).
  std::vector<float> xs(depth.cols), ys(depth.rows);
  for (int u = 0; u < depth.cols; ++u) xs[u] = float((u - K.cx) / K.fx);
  for (int v = 0; v < depth.rows; ++v) ys[v] = float((v - K.cy) / K.fy);
  for (int v = 0; v < depth.rows; ++v) {
    const float* zr = depth.ptr<float>(v);
    pcl::PointXYZ* row = &cloud->at(0, v);
    for (int u = 0; u < depth.cols; ++u) {
      const float z = zr[u];
      pcl::PointXYZ& p = row[u];
      if (!std::isfinite(z)) {
        p.x = p.y = p.z = nan;
        continue;
      }
      p.x = xs[u] * z;
      p.y = ys[v] * z;
      p.z = z;
    }
  }
  return cloud;
}

cv::Mat UpsampleNearest(const cv::Mat& small, int factor) {
  cv::Mat out;
  cv::resize(small, out, cv::Size(small.cols * factor, small.rows * factor), 0, 0, cv::INTER_NEAREST);
  return out;
}

}  // namespace etasim
