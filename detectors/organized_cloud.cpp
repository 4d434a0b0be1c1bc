#include "detectors/organized_cloud.h"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "scenes/isa_dispatch.h"

namespace etasim {

cv::Mat DownsampleDepth(const cv::Mat& depth, int factor, int min_valid) {
  CV_Assert(depth.type() == CV_32F && factor >= 1);
  const int w = depth.cols / factor, h = depth.rows / factor;
  cv::Mat out(h, w, CV_32F);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  if (factor == 1 && min_valid <= 1) {
    // A QVGA frame already: the mean of one sample is the sample (0 + z == z), non-finite
    // values become NaN, as below.
    for (int v = 0; v < h; ++v) {
      const float* in = depth.ptr<float>(v);
      float* o = out.ptr<float>(v);
      for (int u = 0; u < w; ++u) o[u] = std::isfinite(in[u]) ? in[u] : nan;
    }
    return out;
  }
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

ETASIM_DISPATCH_BODY void FillIsolatedHolesBody(cv::Mat& depth) {
  // Reads the unfilled values only: the row above is kept as it was before this pass wrote
  // into it (filled pixels are never neighbours' inputs).
  const int w = depth.cols, h = depth.rows;
  if (w < 3 || h < 3) return;
  std::vector<float> above(depth.ptr<float>(0), depth.ptr<float>(0) + w), current(w);
  for (int v = 1; v + 1 < h; ++v) {
    float* row = depth.ptr<float>(v);
    const float* below = depth.ptr<float>(v + 1);
    std::copy(row, row + w, current.begin());
    for (int u = 1; u + 1 < w; ++u) {
      if (std::isfinite(current[u])) continue;
      float sum = 0;
      int n = 0;
      for (const float z : {above[u], below[u], current[u - 1], current[u + 1]})
        if (std::isfinite(z)) sum += z, ++n;
      if (n >= 3) row[u] = sum / float(n);
    }
    above.swap(current);
  }
}
ETASIM_DISPATCH(void, FillIsolatedHoles, (cv::Mat & depth), (depth), FillIsolatedHolesBody)

ETASIM_DISPATCH_BODY void ToOrganizedCloudBody(const cv::Mat& depth, const PinholeIntrinsics& K,
                                               pcl::PointCloud<pcl::PointXYZ>& cloud) {
  if (cloud.width != unsigned(depth.cols) || cloud.height != unsigned(depth.rows))
    cloud = pcl::PointCloud<pcl::PointXYZ>(depth.cols, depth.rows);
  cloud.is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // The ray of a pixel is (x_u, y_v, 1): one division per column and per row, not per pixel
  // (the same floats as dividing per pixel).
  std::vector<float> xs(depth.cols), ys(depth.rows);
  for (int u = 0; u < depth.cols; ++u) xs[u] = float((u - K.cx) / K.fx);
  for (int v = 0; v < depth.rows; ++v) ys[v] = float((v - K.cy) / K.fy);
  for (int v = 0; v < depth.rows; ++v) {
    const float* zr = depth.ptr<float>(v);
    pcl::PointXYZ* row = &cloud.at(0, v);
    const float yv = ys[v];
    for (int u = 0; u < depth.cols; ++u) {  // selects, no branch
      const float z = zr[u];
      const bool ok = std::isfinite(z);
      row[u].x = ok ? xs[u] * z : nan;
      row[u].y = ok ? yv * z : nan;
      row[u].z = ok ? z : nan;
    }
  }
}
ETASIM_DISPATCH(void, ToOrganizedCloud,
                (const cv::Mat& depth, const PinholeIntrinsics& K,
                 pcl::PointCloud<pcl::PointXYZ>& cloud),
                (depth, K, cloud), ToOrganizedCloudBody)

pcl::PointCloud<pcl::PointXYZ>::Ptr ToOrganizedCloud(const cv::Mat& depth,
                                                     const PinholeIntrinsics& K) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(depth.cols, depth.rows);
  ToOrganizedCloud(depth, K, *cloud);
  return cloud;
}

cv::Mat UpsampleNearest(const cv::Mat& small, int factor) {
  cv::Mat out;
  cv::resize(small, out, cv::Size(small.cols * factor, small.rows * factor), 0, 0,
             cv::INTER_NEAREST);
  return out;
}

}  // namespace etasim
