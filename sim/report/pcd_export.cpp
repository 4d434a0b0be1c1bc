#include "sim/report/pcd_export.h"

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace etasim {

void WriteFramePcd(const SensorFrame& f, const std::string& path) {
  const int w = f.depth.cols, h = f.depth.rows;
  pcl::PointCloud<pcl::PointXYZRGB> cloud(w, h);
  cloud.is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      auto& p = cloud.at(u, v);
      const float z = f.depth.at<float>(v, u);
      if (!std::isfinite(z)) {
        p.x = p.y = p.z = nan;
      } else {
        const Eigen::Vector3d x = f.intrinsics.Unproject(u, v, z);
        p.x = float(x.x()), p.y = float(x.y()), p.z = float(x.z());
      }
      if (!f.rgb.empty()) {
        const cv::Vec3b c = f.rgb.at<cv::Vec3b>(v, u);
        p.b = c[0], p.g = c[1], p.r = c[2];
      }
    }
  if (pcl::io::savePCDFileBinary(path, cloud) != 0)
    throw std::runtime_error("cannot write " + path);
}

}  // namespace etasim
