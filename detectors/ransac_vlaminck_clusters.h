#pragma once
// The Euclidean clustering step of the Vlaminck baseline (detectors/ransac_vlaminck.h): the
// clusters PCL's EuclideanClusterExtraction finds (points joined when at most `tolerance`
// apart, transitively; clusters of min_size..max_size points, largest first), with the
// neighbours looked up in a grid of tolerance-sized cells instead of a kd-tree. Two points
// within the tolerance lie in the same or adjacent cells, so the 27 cells around a point hold
// every neighbour the kd-tree's radius search returns: the clusters are the same
// (tests/detectors/ransac_vlaminck_clusters_test.cpp), the kd-tree's build and searches, the
// slowest stage of the baseline, are gone.

#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace etasim {

std::vector<pcl::PointIndices> EuclideanClustersOnGrid(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                                       double tolerance, int min_size,
                                                       int max_size);

}  // namespace etasim
