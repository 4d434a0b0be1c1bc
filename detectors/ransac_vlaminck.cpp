#include "detectors/ransac_vlaminck.h"

#include <pcl/filters/extract_indices.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "detectors/obstacle_fusion.h"
#include "detectors/organized_cloud.h"
#include "detectors/ransac_vlaminck_clusters.h"
#include "detectors/user_frame.h"

namespace etasim {
namespace {

using Clock = std::chrono::steady_clock;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

double Ms(Clock::time_point& t) {
  const auto now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - t).count();
  t = now;
  return ms;
}

// One RANSAC plane with an axis constraint; returns inlier indices and the coefficients.
bool FitPlane(const Cloud::Ptr& cloud, int model, const Eigen::Vector3f& axis, double eps,
              double distance, int iterations, pcl::PointIndices& inliers, Eigen::Vector4f& plane) {
  if (cloud->size() < 10) return false;
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(model);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setAxis(axis);
  seg.setEpsAngle(eps);  // 0 would mean no constraint at all (NOTES-PCL.md)
  seg.setDistanceThreshold(distance);
  seg.setMaxIterations(iterations);
  seg.setInputCloud(cloud);
  pcl::ModelCoefficients c;
  seg.segment(inliers, c);
  if (inliers.indices.empty() || c.values.size() < 4) return false;
  plane = Eigen::Vector4f(c.values[0], c.values[1], c.values[2], c.values[3]);
  const float n = plane.head<3>().norm();
  plane /= n;
  if (plane[3] < 0) plane = -plane;  // the sensor on the positive side
  return true;
}

}  // namespace

const OptionTable<RansacVlaminckOptions>& RansacVlaminckOptions::Table() {
  using R = RansacVlaminckOptions;
  const Range count = Range::Between(1, 1e7), height = {0, 3, true}, angle = {0, 60, true};
  static const auto t =
      OptionTable<R>()
          .Integer("downsample", &R::downsample, "px", Range::Between(1, 8),
                   "block size of the downsampling")
          .Number("voxel", &R::voxel, "m", Range::Between(0.005, 0.5), "voxel grid leaf")
          .Number("max_depth", &R::max_depth, "m", {0, 10, true},
                  "points are used up to this depth")
          .Number("ransac_distance", &R::ransac_distance, "m", {0, 0.5, true},
                  "RANSAC inlier distance")
          .Integer("ransac_iterations", &R::ransac_iterations, "", Range::Between(1, 1e6),
                   "RANSAC iterations per plane")
          .Angle("ground_angle_deg", &R::ground_angle, angle,
                 "ground: normal within this angle of gravity")
          .Number("ground_height_min", &R::ground_height_min, "m", height,
                  "ground: at least this far below the sensor")
          .Number("ground_height_max", &R::ground_height_max, "m", height,
                  "ground: at most this far below the sensor")
          .Integer("ground_min_voxels", &R::ground_min_voxels, "voxels", count,
                   "ground: at least this many voxels")
          .Angle("wall_angle_deg", &R::wall_angle, angle,
                 "walls: normal within this angle of horizontal")
          .Integer("wall_min_voxels", &R::wall_min_voxels, "voxels", count,
                   "walls: at least this many voxels")
          .Integer("max_walls", &R::max_walls, "", Range::Between(0, 100),
                   "at most this many walls are removed")
          .Number("cluster_tolerance", &R::cluster_tolerance, "m", {0, 1, true},
                  "Euclidean clustering tolerance")
          .Integer("min_obstacle_voxels", &R::min_obstacle_voxels, "voxels", count,
                   "obstacles: at least this many voxels")
          .Number("min_obstacle_height", &R::min_obstacle_height, "m", Range::Between(0, 2),
                  "obstacle points: lowest height")
          .Number("max_obstacle_height", &R::max_obstacle_height, "m", Range::Between(0.1, 10),
                  "obstacle points: highest height")
          .Section<WarningOptions>("warning", &R::warning, WarningOptions::Table(),
                                   "quantisation of the warning")
          .Rule([](const R& o) {
            return Need(o.ground_height_max > o.ground_height_min, "ground_height_max",
                        o.ground_height_max,
                        "> ground_height_min = " + FormatValue(o.ground_height_min));
          })
          .Rule([](const R& o) {
            return Need(o.max_obstacle_height > o.min_obstacle_height, "max_obstacle_height",
                        o.max_obstacle_height,
                        "> min_obstacle_height = " + FormatValue(o.min_obstacle_height));
          });
  return t;
}

std::unique_ptr<Detector> RansacVlaminck::Make(YamlMap* m, const DeviceMounting& mount) {
  RansacVlaminckOptions o;
  o.ground_height_min = mount.sensor_height - 0.2;
  o.ground_height_max = mount.sensor_height + 0.2;
  if (m) RansacVlaminckOptions::Table().Read(*m, o);
  return std::make_unique<RansacVlaminck>(o);
}

RansacVlaminck::RansacVlaminck(RansacVlaminckOptions options) : options_(std::move(options)) {
  options_.Validate();
}

Detections RansacVlaminck::Detect(const SensorFrame& f) {
  const RansacVlaminckOptions& o = options_;
  Detections d;
  d.timestamp = f.timestamp;
  const auto start = Clock::now();
  auto t = start;
  const UserFrame uf = UserFrame::FromAccelerometer(f.accel);
  d.up_C = uf.up_C;
  const PinholeIntrinsics& K = f.intrinsics;
  const int W = f.depth.cols, H = f.depth.rows;

  // The cloud of the blocks (seed 000 §4.4: both methods ran on 2x2 blocks, 76 800 points at
  // VGA), each point with its block pixel for the back-projection; labels are upsampled to the
  // full image at the end, as plane_segmentation does.
  const int ds = std::max(1, std::min(o.downsample, W / 320));
  const cv::Mat small = DownsampleDepth(f.depth, ds);
  const PinholeIntrinsics K2 = K.Downsampled(ds);
  const int Ws = small.cols, Hs = small.rows;
  Cloud::Ptr blocks(new Cloud);
  std::vector<int> pixel_of;
  blocks->reserve(size_t(Ws) * Hs);
  pixel_of.reserve(size_t(Ws) * Hs);
  for (int v = 0; v < Hs; ++v)
    for (int u = 0; u < Ws; ++u) {
      const float z = small.at<float>(v, u);
      if (!std::isfinite(z) || z > o.max_depth) continue;
      blocks->push_back({float((u - K2.cx) / K2.fx * z), float((v - K2.cy) / K2.fy * z), z});
      pixel_of.push_back(v * Ws + u);
    }
  // Voxel grid (with its leaf layout saved, to back-project voxel labels onto pixels).
  Cloud::Ptr voxels(new Cloud);
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(blocks);
  grid.setLeafSize(float(o.voxel), float(o.voxel), float(o.voxel));
  grid.setSaveLeafLayout(true);
  grid.filter(*voxels);
  d.timings_ms.emplace_back("voxel_grid", Ms(t));

  // The ground: RANSAC for a plane perpendicular to gravity, checked for height and size.
  std::vector<uint8_t> voxel_label(voxels->size(), kLabelObstacle);
  pcl::PointIndices ground;
  Eigen::Vector4f gp;
  const bool have = FitPlane(voxels, pcl::SACMODEL_PERPENDICULAR_PLANE, uf.up_C, o.ground_angle,
                             o.ransac_distance, o.ransac_iterations, ground, gp);
  const double ground_height = have ? gp[3] * gp.head<3>().dot(uf.up_C) : 0.0;
  d.ground_found = have && int(ground.indices.size()) >= o.ground_min_voxels &&
                   ground_height >= o.ground_height_min && ground_height <= o.ground_height_max;
  d.timings_ms.emplace_back("ransac_ground", Ms(t));
  if (!d.ground_found) {
    // Vlaminck et al. assume obstacles stand on the ground: without it, nothing is reported.
    d.labels = cv::Mat::zeros(H, W, CV_8U);
    d.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    return d;
  }
  DetectedPlane ground_plane;
  ground_plane.kind = DetectedPlane::Kind::kGround;
  ground_plane.coefficients_C = gp;
  ground_plane.normal_G = uf.ToG(gp.head<3>());
  ground_plane.height = ground_height;
  ground_plane.inliers = int(ground.indices.size());
  d.planes.push_back(ground_plane);
  for (int k : ground.indices) voxel_label[size_t(k)] = kLabelGround;

  // Walls: planes parallel to gravity, removed one after the other.
  std::vector<int> remaining;
  for (size_t i = 0; i < voxels->size(); ++i)
    if (voxel_label[i] == kLabelObstacle) remaining.push_back(int(i));
  for (int w = 0; w < o.max_walls; ++w) {
    Cloud::Ptr rest(new Cloud);
    for (int i : remaining) rest->push_back(voxels->points[size_t(i)]);
    pcl::PointIndices in;
    Eigen::Vector4f wp;
    if (!FitPlane(rest, pcl::SACMODEL_PARALLEL_PLANE, uf.up_C, o.wall_angle, o.ransac_distance,
                  o.ransac_iterations, in, wp))
      break;
    if (int(in.indices.size()) < o.wall_min_voxels) break;
    DetectedPlane wall;
    wall.kind = DetectedPlane::Kind::kWall;
    wall.coefficients_C = wp;
    wall.normal_G = uf.ToG(wp.head<3>());
    wall.inliers = int(in.indices.size());
    double nearest = 1e9;
    for (int k : in.indices) {
      const int vi = remaining[size_t(k)];
      voxel_label[size_t(vi)] = kLabelWall;
      const auto& p = voxels->points[size_t(vi)];
      const Eigen::Vector3f g = uf.ToG({p.x, p.y, p.z});
      if (std::abs(g.x()) <= o.warning.front_half_width)
        nearest = std::min(nearest, double(std::hypot(g.x(), g.z())));
    }
    if (wall.normal_G.z() < -0.8f && nearest <= o.warning.blocked_distance &&
        (!d.blocked_at || nearest < *d.blocked_at))
      d.blocked_at = nearest;
    d.planes.push_back(wall);
    std::vector<int> next;
    for (int i : remaining)
      if (voxel_label[size_t(i)] == kLabelObstacle) next.push_back(i);
    remaining.swap(next);
  }
  d.timings_ms.emplace_back("ransac_walls", Ms(t));

  // Obstacles: Euclidean clusters of the rest, between the floor and head height.
  Cloud::Ptr rest(new Cloud);
  std::vector<int> rest_voxel;
  for (int i : remaining) {
    const auto& p = voxels->points[size_t(i)];
    const double h = ground_height + uf.Up({p.x, p.y, p.z});
    if (h < o.min_obstacle_height || h > o.max_obstacle_height) {
      voxel_label[size_t(i)] = kLabelNone;
      continue;
    }
    rest->push_back(p);
    rest_voxel.push_back(i);
  }
  std::vector<int> cluster_of_voxel(voxels->size(), -1);
  // PCL's EuclideanClusterExtraction's clusters, its kd-tree replaced by a cell grid
  // (detectors/ransac_vlaminck_clusters.h): the kd-tree was most of the frame's time.
  const std::vector<pcl::PointIndices> clusters =
      EuclideanClustersOnGrid(*rest, o.cluster_tolerance, o.min_obstacle_voxels, int(rest->size()));
  for (size_t c = 0; c < clusters.size(); ++c)
    for (int k : clusters[c].indices) cluster_of_voxel[size_t(rest_voxel[size_t(k)])] = int(c);
  for (size_t i = 0; i < voxels->size(); ++i)
    if (voxel_label[i] == kLabelObstacle && cluster_of_voxel[i] < 0) voxel_label[i] = kLabelNone;
  d.timings_ms.emplace_back("clustering", Ms(t));

  // Back-projection of the voxel results onto the image (seed 000 section 4.4): onto the
  // blocks, then nearest-neighbour up to the full image.
  cv::Mat small_labels = cv::Mat::zeros(Hs, Ws, CV_8U);
  std::vector<cv::Mat> masks(clusters.size());
  std::vector<std::vector<Eigen::Vector3f>> points(clusters.size());
  for (auto& m : masks) m = cv::Mat::zeros(Hs, Ws, CV_8U);
  const Eigen::Vector3i lo = grid.getMinBoxCoordinates(), hi = grid.getMaxBoxCoordinates();
  const Eigen::Vector3i mul = grid.getDivisionMultiplier();
  const std::vector<int> layout = grid.getLeafLayout();
  for (size_t i = 0; i < blocks->size(); ++i) {
    const auto& p = blocks->points[i];
    // PCL's index arithmetic wraps for cells outside the grid box: check the box first.
    const Eigen::Vector3i ijk = grid.getGridCoordinates(p.x, p.y, p.z);
    if (ijk.x() < lo.x() || ijk.y() < lo.y() || ijk.z() < lo.z() || ijk.x() > hi.x() ||
        ijk.y() > hi.y() || ijk.z() > hi.z())
      continue;
    // getCentroidIndexAt() without its 128-bit load of a 3-int vector (GCC -Warray-bounds).
    const int cell =
        (ijk.x() - lo.x()) * mul.x() + (ijk.y() - lo.y()) * mul.y() + (ijk.z() - lo.z()) * mul.z();
    const int vi = cell >= 0 && cell < int(layout.size()) ? layout[size_t(cell)] : -1;
    if (vi < 0) continue;
    const int px = pixel_of[i];
    small_labels.ptr<uint8_t>()[px] = voxel_label[size_t(vi)];
    if (const int c = cluster_of_voxel[size_t(vi)];
        c >= 0 && voxel_label[size_t(vi)] == kLabelObstacle) {
      masks[size_t(c)].ptr<uint8_t>()[px] = 255;
      points[size_t(c)].push_back({p.x, p.y, p.z});
    }
  }
  // A width or height not a multiple of the block leaves its last pixels unlabelled.
  const auto full_size = [&](const cv::Mat& m) {
    if (ds == 1) return m;
    cv::Mat out = cv::Mat::zeros(H, W, CV_8U);
    UpsampleNearest(m, ds).copyTo(out(cv::Rect(0, 0, Ws * ds, Hs * ds)));
    return out;
  };
  d.labels = full_size(small_labels);
  for (size_t c = 0; c < clusters.size(); ++c) {
    DetectedObstacle ob = MakeObstacle(points[c], uf, full_size(masks[c]), false);
    ob.points = int(clusters[c].indices.size());
    ob.bottom_height = BottomHeight(ob, ground_height, H);
    d.obstacles.push_back(std::move(ob));
  }
  d.warning = FuseWarning(d, o.warning);
  d.timings_ms.emplace_back("fusion", Ms(t));
  d.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return d;
}

}  // namespace etasim
