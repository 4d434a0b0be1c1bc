#pragma once
// Depth image to organized point cloud, as seed 000 section 3.2.1 builds it: 2x2 block
// downsampling (VGA -> 320x240, 76 800 points) and NaN for pixels without depth.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <opencv2/core.hpp>

#include "sensors/pinhole.h"

namespace etasim {

/// Block-average of the valid pixels of every factor x factor block (NaN where fewer than
/// `min_valid` are valid).
cv::Mat DownsampleDepth(const cv::Mat& depth, int factor, int min_valid = 1);

/// Fills holes of one pixel with the mean of their valid 4-neighbours (at least 3 needed).
/// Scattered single-pixel holes make PCL's integral-image normals NaN around them, after
/// which OrganizedMultiPlaneSegmentation finds no planes at all (NOTES-PCL.md).
void FillIsolatedHoles(cv::Mat& depth);

/// Organized cloud in the camera frame (x right, y down, z forward), NaN in x, y and z where
/// there is no depth, is_dense = false.
pcl::PointCloud<pcl::PointXYZ>::Ptr ToOrganizedCloud(const cv::Mat& depth,
                                                     const PinholeIntrinsics& K);
/// The same into `cloud`, reusing its points when it already has the depth's size.
void ToOrganizedCloud(const cv::Mat& depth, const PinholeIntrinsics& K,
                      pcl::PointCloud<pcl::PointXYZ>& cloud);

/// Nearest-neighbour upsampling of a label or mask image back to full resolution.
cv::Mat UpsampleNearest(const cv::Mat& small, int factor);

}  // namespace etasim
