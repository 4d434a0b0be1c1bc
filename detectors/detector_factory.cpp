// Builds detectors by name with their options read strictly from YAML.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "detectors/detector.h"
#include "detectors/plane_segmentation.h"
#include "detectors/ransac_vlaminck.h"
#include "scenes/input_error.h"
#include "scenes/yaml_reader.h"

namespace etasim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
// Bounds of the options' lengths, m: warning distances go a little past the Kinect's 10 m at
// most; heights are of a sensor worn by a person.
const Range kWarningDistance = {0, 20, true};
const Range kMountHeight = {0, 3, true};
const Range kRise = {0, 1, true};

WarningOptions ReadWarning(YamlMap m, WarningOptions w) {
  w.near_max = m.Number("near_max", w.near_max, kWarningDistance);
  w.medium_max = m.Number("medium_max", w.medium_max, kWarningDistance);
  w.far_max = m.Number("far_max", w.far_max, kWarningDistance);
  w.front_half_width = m.Number("front_half_width", w.front_half_width, Range::Between(0.05, 5));
  w.blocked_distance = m.Number("blocked_distance", w.blocked_distance, kWarningDistance);
  w.head_height_min = m.Number("head_height_min", w.head_height_min, Range::Between(0.3, 2.5));
  m.Finish();
  return w;
}

PlaneSegmentationOptions ReadPlaneSegmentation(YamlMap* m, const DeviceMounting& mount) {
  PlaneSegmentationOptions o;
  // Seed 000's 0.8-1.2 m band is for a belt at ~1 m: keep its +-0.2 m around the mount height.
  o.ground_height_min = mount.sensor_height - 0.2;
  o.ground_height_max = mount.sensor_height + 0.2;
  o.assumed_sensor_height = mount.sensor_height;
  if (!m) return o;
  const std::string planes = m->Choice("planes", "fast", {"fast", "pcl"});
  o.planes = planes == "fast" ? PlaneSegmentationOptions::Planes::kFast : PlaneSegmentationOptions::Planes::kPcl;
  o.downsample = m->Integer("downsample", o.downsample, Range::Between(1, 8));
  o.extraction.min_inliers = m->Integer("min_plane_inliers", o.extraction.min_inliers, Range::Between(3, 1e7));
  o.extraction.angular_threshold = m->Number("angular_threshold_deg", o.extraction.angular_threshold / kDeg, {0, 60, true}) * kDeg;
  o.extraction.distance_threshold = m->Number("distance_threshold", o.extraction.distance_threshold, {0, 0.5, true});
  o.ground_angle = m->Number("ground_angle_deg", o.ground_angle / kDeg, {0, 60, true}) * kDeg;
  o.ground_min_points = m->Integer("ground_min_points", o.ground_min_points, Range::Between(1, 1e7));
  o.ground_height_min = m->Number("ground_height_min", o.ground_height_min, kMountHeight);
  o.ground_height_max = m->Number("ground_height_max", o.ground_height_max, kMountHeight);
  o.wall_angle = m->Number("wall_angle_deg", o.wall_angle / kDeg, {0, 60, true}) * kDeg;
  o.wall_min_points = m->Integer("wall_min_points", o.wall_min_points, Range::Between(1, 1e7));
  o.wall_min_extent = m->Number("wall_min_extent", o.wall_min_extent, Range::Between(0, 10));
  o.wall_min_width = m->Number("wall_min_width", o.wall_min_width, Range::Between(0, 50));
  o.refine_distance = m->Number("refine_distance", o.refine_distance, Range::Between(0, 0.5));
  o.wall_refine_distance = m->Number("wall_refine_distance", o.wall_refine_distance, Range::Between(0, 0.5));
  o.drop_hole_fraction = m->Number("drop_hole_fraction", o.drop_hole_fraction, {0, 1, true});
  o.cluster_distance = m->Number("cluster_distance", o.cluster_distance, {0, 1, true});
  o.min_obstacle_points = m->Integer("min_obstacle_points", o.min_obstacle_points, Range::Between(1, 1e7));
  o.min_obstacle_height = m->Number("min_obstacle_height", o.min_obstacle_height, Range::Between(0, 2));
  o.max_obstacle_height = m->Number("max_obstacle_height", o.max_obstacle_height, Range::Between(0.1, 10));
  o.step_min_rise = m->Number("step_min_rise", o.step_min_rise, kRise);
  o.step_max_rise = m->Number("step_max_rise", o.step_max_rise, kRise);
  o.drop_min_depth = m->Number("drop_min_depth", o.drop_min_depth, kMountHeight);
  o.use_player_mask = m->Bool("use_player_mask", o.use_player_mask);
  o.warning = ReadWarning(m->Map("warning"), o.warning);
  return o;
}

RansacVlaminckOptions ReadRansac(YamlMap* m, const DeviceMounting& mount) {
  RansacVlaminckOptions o;
  o.ground_height_min = mount.sensor_height - 0.2;
  o.ground_height_max = mount.sensor_height + 0.2;
  if (!m) return o;
  o.voxel = m->Number("voxel", o.voxel, Range::Between(0.005, 0.5));
  o.max_depth = m->Number("max_depth", o.max_depth, {0, 10, true});
  o.ransac_distance = m->Number("ransac_distance", o.ransac_distance, {0, 0.5, true});
  o.ransac_iterations = m->Integer("ransac_iterations", o.ransac_iterations, Range::Between(1, 1e6));
  o.ground_angle = m->Number("ground_angle_deg", o.ground_angle / kDeg, {0, 60, true}) * kDeg;
  o.ground_height_min = m->Number("ground_height_min", o.ground_height_min, kMountHeight);
  o.ground_height_max = m->Number("ground_height_max", o.ground_height_max, kMountHeight);
  o.ground_min_voxels = m->Integer("ground_min_voxels", o.ground_min_voxels, Range::Between(1, 1e7));
  o.wall_angle = m->Number("wall_angle_deg", o.wall_angle / kDeg, {0, 60, true}) * kDeg;
  o.wall_min_voxels = m->Integer("wall_min_voxels", o.wall_min_voxels, Range::Between(1, 1e7));
  o.max_walls = m->Integer("max_walls", o.max_walls, Range::Between(0, 100));
  o.cluster_tolerance = m->Number("cluster_tolerance", o.cluster_tolerance, {0, 1, true});
  o.min_obstacle_voxels = m->Integer("min_obstacle_voxels", o.min_obstacle_voxels, Range::Between(1, 1e7));
  o.min_obstacle_height = m->Number("min_obstacle_height", o.min_obstacle_height, Range::Between(0, 2));
  o.max_obstacle_height = m->Number("max_obstacle_height", o.max_obstacle_height, Range::Between(0.1, 10));
  o.warning = ReadWarning(m->Map("warning"), o.warning);
  return o;
}

}  // namespace

const std::vector<std::string>& DetectorNames() {
  static const std::vector<std::string> names = {"plane_segmentation", "ransac_vlaminck"};
  return names;
}

std::unique_ptr<Detector> MakeDetector(const std::string& name, YamlMap* options, const DeviceMounting& mounting,
                                       const std::string& file, int line) {
  std::string allowed;
  for (const auto& n : DetectorNames()) allowed += (allowed.empty() ? "" : ", ") + n;
  try {
    if (name == "plane_segmentation") {
      auto o = ReadPlaneSegmentation(options, mounting);
      if (options) options->Finish();
      return std::make_unique<PlaneSegmentation>(o);
    }
    if (name == "ransac_vlaminck") {
      auto o = ReadRansac(options, mounting);
      if (options) options->Finish();
      return std::make_unique<RansacVlaminck>(o);
    }
  } catch (const std::invalid_argument& e) {
    ThrowInputError(options ? options->file() : file, options ? options->line() : line,
                    options ? options->path() : "detector", e.what());
  }
  ThrowInputError(file, line, "detector", "'" + name + "' is not a detector (allowed: " + allowed + ")");
}

}  // namespace etasim
