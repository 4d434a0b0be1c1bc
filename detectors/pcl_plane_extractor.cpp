#include <pcl/features/integral_image_normal.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "detectors/plane_extraction.h"

namespace etasim {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void PlaneExtractionOptions::Validate() const {
  std::ostringstream bad;
  auto need = [&](bool ok, const char* name, double v, const char* allowed) {
    if (!ok)
      bad << (bad.tellp() > 0 ? "; " : "") << name << " = " << v << " (allowed " << allowed << ")";
  };
  need(min_inliers >= 3, "min_inliers", min_inliers, ">= 3");
  need(std::isfinite(angular_threshold) && angular_threshold > 0 && angular_threshold < 1.5,
       "angular_threshold", angular_threshold, "0..1.5 rad");
  need(std::isfinite(distance_threshold) && distance_threshold > 0 && distance_threshold < 1,
       "distance_threshold", distance_threshold, "0..1 m");
  need(std::isfinite(max_curvature) && max_curvature > 0, "max_curvature", max_curvature, "> 0");
  need(std::isfinite(normal_smoothing) && normal_smoothing >= 1, "normal_smoothing",
       normal_smoothing, ">= 1");
  need(std::isfinite(max_depth_change) && max_depth_change > 0, "max_depth_change",
       max_depth_change, "> 0");
  if (bad.tellp() > 0) throw std::invalid_argument(bad.str());
}

Eigen::Vector4f OrientTowardsOrigin(Eigen::Vector4f p) {
  const float n = p.head<3>().norm();
  if (n > 0) p /= n;
  if (p[3] < 0) p = -p;
  return p;
}

PclPlaneExtractor::PclPlaneExtractor(PlaneExtractionOptions options) : options_(options) {
  options_.Validate();
}

PlaneExtraction PclPlaneExtractor::Extract(const pcl::PointCloud<pcl::PointXYZ>& cloud_in) {
  PlaneExtraction out;
  auto cloud = cloud_in.makeShared();
  auto t0 = std::chrono::steady_clock::now();
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setNormalEstimationMethod(ne.AVERAGE_3D_GRADIENT);
  ne.setMaxDepthChangeFactor(float(options_.max_depth_change));
  ne.setNormalSmoothingSize(float(options_.normal_smoothing));
  ne.setDepthDependentSmoothing(false);  // true reads out of bounds in PCL 1.13.0 (NOTES-PCL.md)
  ne.setInputCloud(cloud);
  ne.compute(*normals);
  out.timings_ms.emplace_back("normals", MsSince(t0));

  t0 = std::chrono::steady_clock::now();
  pcl::OrganizedMultiPlaneSegmentation<pcl::PointXYZ, pcl::Normal, pcl::Label> mps;
  mps.setMinInliers(unsigned(options_.min_inliers));
  mps.setAngularThreshold(options_.angular_threshold);
  mps.setDistanceThreshold(options_.distance_threshold);
  mps.setMaximumCurvature(options_.max_curvature);
  mps.setInputNormals(normals);
  mps.setInputCloud(cloud);
  // Eigen-aligned vector: destroying a plain std::vector<PlanarRegion> crashes with Debian's PCL.
  std::vector<pcl::PlanarRegion<pcl::PointXYZ>,
              Eigen::aligned_allocator<pcl::PlanarRegion<pcl::PointXYZ>>>
      regions;
  std::vector<pcl::ModelCoefficients> coefficients;
  std::vector<pcl::PointIndices> inliers, label_indices, boundary_indices;
  pcl::PointCloud<pcl::Label>::Ptr labels(new pcl::PointCloud<pcl::Label>);
  mps.segmentAndRefine(regions, coefficients, inliers, labels, label_indices, boundary_indices);
  out.timings_ms.emplace_back("plane_segmentation", MsSince(t0));

  out.labels = cv::Mat(int(cloud->height), int(cloud->width), CV_32S, cv::Scalar(-1));
  for (size_t i = 0; i < inliers.size() && i < coefficients.size(); ++i) {
    const auto& c = coefficients[i].values;
    if (c.size() < 4) continue;
    PlaneRegion r;
    r.coefficients = OrientTowardsOrigin({c[0], c[1], c[2], c[3]});
    r.inliers = int(inliers[i].indices.size());
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    const int index = int(out.planes.size());
    for (int k : inliers[i].indices) {
      const auto& p = cloud->points[size_t(k)];
      sum += Eigen::Vector3f(p.x, p.y, p.z);
      out.labels.at<int>(k / int(cloud->width), k % int(cloud->width)) = index;
    }
    r.centroid = r.inliers > 0 ? Eigen::Vector3f(sum / float(r.inliers)) : Eigen::Vector3f::Zero();
    out.planes.push_back(r);
  }
  return out;
}

}  // namespace etasim
