#pragma once
// Multi-plane extraction on an organized cloud: the interface both plane paths of
// plane_segmentation implement (PCL's integral-image normals + OrganizedMultiPlaneSegmentation,
// and etasim's own cell-based extractor), so one can be held against the other.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

namespace etasim {

struct PlaneRegion {
  /// n . x + d = 0 in the cloud's (camera) frame, |n| = 1, oriented so the sensor origin lies
  /// on the positive side (d > 0).
  Eigen::Vector4f coefficients{0, 0, -1, 1};
  Eigen::Vector3f centroid{0, 0, 0};
  int inliers = 0;
};

struct PlaneExtraction {
  std::vector<PlaneRegion> planes;
  cv::Mat labels;  ///< CV_32S, cloud size: index into planes, -1 for no plane
  std::vector<std::pair<std::string, double>> timings_ms;
};

struct PlaneExtractionOptions {
  /** Smallest plane, in points of the cloud it runs on (at 320x240: seed 000's 10 000-point
      ground at 640x480 is 2 500 here; smaller planes find walls, steps, box faces). */
  int min_inliers = 300;
  /** Largest angle between normals of one plane, rad (PCL OMPS default 3 deg). */
  double angular_threshold = 0.0524;
  /** Largest point-to-plane distance of members, m (grows with the sensor's noise). */
  double distance_threshold = 0.02;
  /** PCL: maximum surface curvature of plane points; integral-image normal smoothing (px) and
      depth-change factor. */
  double max_curvature = 0.01;
  double normal_smoothing = 10.0;
  double max_depth_change = 0.02;

  void Validate() const;
};

class PlaneExtractor {
 public:
  virtual ~PlaneExtractor() = default;
  virtual PlaneExtraction Extract(const pcl::PointCloud<pcl::PointXYZ>& cloud) = 0;
};

/// The reference path (seed 000 section 3.2.2, Trevor et al. 2013): PCL integral-image normals
/// (AVERAGE_3D_GRADIENT) and OrganizedMultiPlaneSegmentation::segmentAndRefine.
class PclPlaneExtractor final : public PlaneExtractor {
 public:
  explicit PclPlaneExtractor(PlaneExtractionOptions options);
  PlaneExtraction Extract(const pcl::PointCloud<pcl::PointXYZ>& cloud) override;

 private:
  PlaneExtractionOptions options_;
};

/// Orients a plane so the origin is on its positive side and normalises it.
Eigen::Vector4f OrientTowardsOrigin(Eigen::Vector4f plane);

}  // namespace etasim
