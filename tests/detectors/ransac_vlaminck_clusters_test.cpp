// The grid clustering of the Vlaminck baseline (detectors/ransac_vlaminck_clusters.h) finds
// exactly the clusters of PCL's EuclideanClusterExtraction with its kd-tree, the step it
// replaces.
#include "detectors/ransac_vlaminck_clusters.h"

#include <gtest/gtest.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <random>

namespace etasim {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

std::vector<pcl::PointIndices> Pcl(const Cloud::Ptr& cloud, double tolerance, int min_size,
                                   int max_size) {
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(cloud);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(tolerance);
  ec.setMinClusterSize(min_size);
  ec.setMaxClusterSize(max_size);
  ec.setSearchMethod(tree);
  ec.setInputCloud(cloud);
  std::vector<pcl::PointIndices> out;
  ec.extract(out);
  return out;
}

// The clusters as sorted index lists, sorted: the same partition compares equal whatever
// order equal-sized clusters come in.
std::vector<std::vector<int>> Canonical(const std::vector<pcl::PointIndices>& c) {
  std::vector<std::vector<int>> out;
  for (const auto& i : c) {
    out.push_back(i.indices);
    std::sort(out.back().begin(), out.back().end());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Blobs of points (spacing near the tolerance, so chains join and break) and scattered noise,
// spread over a Kinect's view.
Cloud::Ptr Blobs(unsigned seed, int blobs, int points_per_blob, double spread) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> where(-2, 2), depth(0.5, 4), u(-1, 1);
  Cloud::Ptr c(new Cloud);
  for (int b = 0; b < blobs; ++b) {
    const float cx = where(rng), cy = where(rng) * 0.5f, cz = depth(rng);
    for (int k = 0; k < points_per_blob; ++k)
      c->push_back(
          {cx + float(spread) * u(rng), cy + float(spread) * u(rng), cz + float(spread) * u(rng)});
  }
  for (int k = 0; k < 300; ++k) c->push_back({where(rng), where(rng), depth(rng)});
  return c;
}

TEST(RansacVlaminckClusters, SameClustersAsPclsKdTreeSearch) {
  int compared = 0;
  for (unsigned seed = 1; seed <= 12; ++seed)
    for (double tolerance : {0.03, 0.06, 0.15}) {
      const Cloud::Ptr cloud = Blobs(seed, 8, 150 + 40 * int(seed), 0.25);
      for (auto [lo, hi] : {std::pair{1, 100000}, std::pair{40, 100000}, std::pair{5, 60}}) {
        const auto ours = EuclideanClustersOnGrid(*cloud, tolerance, lo, hi);
        const auto pcl = Pcl(cloud, tolerance, lo, hi);
        ASSERT_EQ(Canonical(ours), Canonical(pcl))
            << "seed " << seed << " tolerance " << tolerance << " sizes " << lo << ".." << hi;
        ASSERT_EQ(ours.size(), pcl.size());
        for (size_t k = 0; k < ours.size(); ++k)
          EXPECT_EQ(ours[k].indices.size(), pcl[k].indices.size()) << "largest first, as PCL";
        compared += int(pcl.size());
      }
    }
  EXPECT_GT(compared, 500) << "the comparison saw clusters";
}

TEST(RansacVlaminckClusters, EmptyAndSinglePoints) {
  EXPECT_TRUE(EuclideanClustersOnGrid(Cloud(), 0.06, 1, 10).empty());
  Cloud two;
  two.push_back({0, 0, 1});
  two.push_back({0, 0, 1.0599f});
  ASSERT_EQ(EuclideanClustersOnGrid(two, 0.06, 1, 10).size(), 1u);
  two.points[1].z = 1.0601f;
  EXPECT_EQ(EuclideanClustersOnGrid(two, 0.06, 1, 10).size(), 2u);
  EXPECT_EQ(EuclideanClustersOnGrid(two, 0.06, 2, 10).size(), 0u) << "min size";
}

}  // namespace
}  // namespace etasim
