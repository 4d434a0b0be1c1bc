#include "detectors/walker_pointcloud.h"

#include <pcl/filters/passthrough.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "detectors/obstacle_fusion.h"
#include "detectors/organized_cloud.h"
#include "detectors/stage_timer.h"
#include "detectors/user_frame.h"

namespace etasim {
const OptionTable<WalkerPointcloudOptions>& WalkerPointcloudOptions::Table() {
  using O = WalkerPointcloudOptions;
  const Range count = Range::Between(1, 1e7), length = {0, 10, true};
  static const auto t =
      OptionTable<O>()
          .Number("half_width", &O::half_width, "m", length,
                  "pass-through: |x| at most this (camera frame)")
          .Number("min_z", &O::min_z, "m", Range::Between(0, 10),
                  "pass-through: z at least this (camera frame)")
          .Number("max_z", &O::max_z, "m", length, "pass-through: z at most this (camera frame)")
          .Number("voxel", &O::voxel, "m", Range::Between(0.002, 0.5), "voxel grid leaf")
          .Number("ransac_distance", &O::ransac_distance, "m", {0, 0.5, true},
                  "RANSAC inlier distance of the floor")
          .Integer("ransac_iterations", &O::ransac_iterations, "", Range::Between(1, 1e6),
                   "RANSAC iterations")
          .Angle("plane_angle_deg", &O::plane_angle, {0, 60, true},
                 "floor normal within this of perpendicular to forward")
          .Integer("min_floor_voxels", &O::min_floor_voxels, "voxels", count,
                   "fewer floor voxels: no floor, a close warning")
          .Number("min_obstacle_height", &O::min_obstacle_height, "m", {0, 2, true},
                  "obstacle points: this high above the floor")
          .Integer("min_obstacle_voxels", &O::min_obstacle_voxels, "voxels", count,
                   "obstacles: at least this many voxels")
          .Choice<WalkerDistance>(
              "distance", &O::distance, WalkerDistanceNames(),
              "horizontal from the sensor, or camera_z: the minimum z as seed 004 prints it")
          .Section<WarningOptions>("warning", &O::warning, WarningOptions::Table(),
                                   "quantisation of the warning")
          .Rule([](const O& o) {
            return Need(o.max_z > o.min_z, "max_z", o.max_z, "> min_z = " + FormatValue(o.min_z));
          });
  return t;
}

std::unique_ptr<Detector> WalkerPointcloud::Make(YamlMap* m, const DeviceMounting&) {
  WalkerPointcloudOptions o;
  if (m) WalkerPointcloudOptions::Table().Read(*m, o);
  return std::make_unique<WalkerPointcloud>(o);
}

WalkerPointcloud::WalkerPointcloud(WalkerPointcloudOptions options) : options_(std::move(options)) {
  options_.Validate();
}

Detections WalkerPointcloud::Detect(const SensorFrame& f) {
  const WalkerPointcloudOptions& o = options_;
  Detections d;
  d.timestamp = f.timestamp;
  StageTimer timer(d);
  const UserFrame uf = UserFrame::FromAccelerometer(f.accel);
  d.up_C = uf.up_C;
  const int W = f.depth.cols, H = f.depth.rows;
  d.labels = cv::Mat::zeros(H, W, CV_8U);

  // The cloud (OpenNI's organized cloud), the two pass-through filters, the voxel grid.
  const auto organized = ToOrganizedCloud(f.depth, f.intrinsics);
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  Cloud::Ptr path(new Cloud), ranged(new Cloud), voxels(new Cloud);
  pcl::PassThrough<pcl::PointXYZ> pass;
  pass.setInputCloud(organized);
  pass.setFilterFieldName("x");
  pass.setFilterLimits(float(-o.half_width), float(o.half_width));
  pass.filter(*path);
  pass.setInputCloud(path);
  pass.setFilterFieldName("z");
  pass.setFilterLimits(float(o.min_z), float(o.max_z));
  pass.filter(*ranged);
  timer.Lap("pass_through");
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(ranged);
  grid.setLeafSize(float(o.voxel), float(o.voxel), float(o.voxel));
  grid.filter(*voxels);
  timer.Lap("voxel_grid");

  // The floor: the largest plane parallel to the forward axis.
  Eigen::Vector4f plane(0, 0, 0, 0);
  int floor_voxels = 0;
  if (voxels->size() >= 3) {
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_PARALLEL_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setAxis(uf.R_GC.row(2).transpose());  // z_G in the camera frame
    seg.setEpsAngle(o.plane_angle);
    seg.setDistanceThreshold(o.ransac_distance);
    seg.setMaxIterations(o.ransac_iterations);
    seg.setInputCloud(voxels);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients c;
    seg.segment(inliers, c);
    if (c.values.size() == 4) {
      plane = Eigen::Vector4f(c.values[0], c.values[1], c.values[2], c.values[3]);
      plane /= plane.head<3>().norm();
      if (plane[3] < 0) plane = -plane;  // n . p + d > 0 on the sensor's side: height above it
      floor_voxels = int(inliers.indices.size());
    }
  }
  timer.Lap("ransac_floor");

  if (floor_voxels < o.min_floor_voxels) {
    // "The user is warned of an obstacle at close range" (seed 004 section IV-C).
    d.blocked_at = o.min_z;
    d.warning = FuseWarning(d, o.warning);
    timer.Finish();
    return d;
  }
  d.ground_found = true;
  DetectedPlane floor;
  floor.kind = DetectedPlane::Kind::kGround;
  floor.coefficients_C = plane;
  floor.normal_G = uf.ToG(plane.head<3>());
  floor.height = plane[3];
  floor.inliers = floor_voxels;
  d.planes.push_back(floor);

  // What stands above the floor: counted on the voxels (the seed's threshold), drawn and
  // measured on the pixels of the same pass-through (the mask the evaluation reads).
  int obstacle_voxels = 0;
  float nearest_z = std::numeric_limits<float>::infinity();  // of the remaining voxels
  for (const auto& p : voxels->points)
    if (plane.head<3>().dot(p.getVector3fMap()) + plane[3] >= o.min_obstacle_height)
      ++obstacle_voxels, nearest_z = std::min(nearest_z, p.z);
  if (obstacle_voxels >= o.min_obstacle_voxels) {
    cv::Mat mask = cv::Mat::zeros(H, W, CV_8U);
    std::vector<Eigen::Vector3f> pts;
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const Eigen::Vector3f p = organized->at(u, v).getVector3fMap();
        if (!std::isfinite(p.z()) || std::abs(p.x()) > o.half_width || p.z() < o.min_z ||
            p.z() > o.max_z)
          continue;
        const bool above = plane.head<3>().dot(p) + plane[3] >= o.min_obstacle_height;
        d.labels.at<uint8_t>(v, u) = above ? kLabelObstacle : kLabelGround;
        if (above) mask.at<uint8_t>(v, u) = 255, pts.push_back(p);
      }
    DetectedObstacle ob = MakeObstacle(pts, uf, mask, false);
    ob.points = obstacle_voxels;
    // "We iterate through all points and identify the minimum z value" (seed 004 IV-C): the
    // points left after the voxel grid and the floor's removal.
    if (o.distance == WalkerDistance::kCameraZ) ob.distance = nearest_z;
    ob.bottom_height = BottomHeight(ob, plane[3], H);
    d.obstacles.push_back(std::move(ob));
  }
  timer.Lap("obstacles");
  d.warning = FuseWarning(d, o.warning);
  timer.Finish();
  return d;
}

}  // namespace etasim
