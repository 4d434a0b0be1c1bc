#include "detectors/ransac_vlaminck_clusters.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace etasim {

std::vector<pcl::PointIndices> EuclideanClustersOnGrid(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                                       double tolerance, int min_size,
                                                       int max_size) {
  std::vector<pcl::PointIndices> clusters;
  const size_t n = cloud.size();
  if (n == 0) return clusters;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (const auto& p : cloud.points) {
    const Eigen::Vector3d q(p.x, p.y, p.z);
    lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  }
  // Cells of at least the tolerance (larger only where 21 bits per axis would not span the
  // cloud): neighbours then lie in the 3x3x3 cells around a point. Keys pack x, y, z with z
  // last, so the three cells (x, y, z-1..z+1) are one run of the sorted keys; coordinates
  // start at 1 so that x-1 etc. stay non-negative.
  constexpr int64_t kAxis = int64_t(1) << 21;
  const double cell = std::max(tolerance, (hi - lo).maxCoeff() / double(kAxis - 4));
  auto coord = [&](float v, int axis) {
    return int64_t(std::floor((double(v) - lo[axis]) / cell)) + 1;
  };
  auto key = [](int64_t x, int64_t y, int64_t z) { return (x << 42) | (y << 21) | z; };
  std::vector<std::pair<int64_t, int>> sorted(n);
  for (size_t i = 0; i < n; ++i) {
    const auto& p = cloud.points[i];
    sorted[i] = {key(coord(p.x, 0), coord(p.y, 1), coord(p.z, 2)), int(i)};
  }
  std::sort(sorted.begin(), sorted.end());
  const double tol2 = tolerance * tolerance;
  std::vector<uint8_t> done(n, 0);
  std::vector<int> queue;
  for (size_t seed = 0; seed < n; ++seed) {
    if (done[seed]) continue;
    queue.assign(1, int(seed));
    done[seed] = 1;
    for (size_t q = 0; q < queue.size(); ++q) {
      const auto& p = cloud.points[size_t(queue[q])];
      const int64_t x = coord(p.x, 0), y = coord(p.y, 1), z = coord(p.z, 2);
      for (int64_t dx = -1; dx <= 1; ++dx)
        for (int64_t dy = -1; dy <= 1; ++dy) {
          const int64_t first = key(x + dx, y + dy, z - 1), last = key(x + dx, y + dy, z + 1);
          auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(first, -1));
          for (; it != sorted.end() && it->first <= last; ++it) {
            const int j = it->second;
            if (done[size_t(j)]) continue;
            const auto& r = cloud.points[size_t(j)];
            const double ex = double(r.x) - p.x, ey = double(r.y) - p.y, ez = double(r.z) - p.z;
            if (ex * ex + ey * ey + ez * ez <= tol2) done[size_t(j)] = 1, queue.push_back(j);
          }
        }
    }
    if (int(queue.size()) >= min_size && int(queue.size()) <= max_size) {
      pcl::PointIndices c;
      c.indices = queue;
      std::sort(c.indices.begin(), c.indices.end());
      clusters.push_back(std::move(c));
    }
  }
  // Largest first, as EuclideanClusterExtraction returns them.
  std::stable_sort(clusters.begin(), clusters.end(), [](const auto& a, const auto& b) {
    return a.indices.size() > b.indices.size();
  });
  return clusters;
}

}  // namespace etasim
