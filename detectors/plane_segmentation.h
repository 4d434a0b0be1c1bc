#pragma once
// Seed 000's obstacle detector (section 3.2; seed 001 chapter 3): organized cloud at 2x2
// blocks, gravity from the accelerometer, multi-plane segmentation, ground and walls from the
// planes, refinement of plane membership by point distance, people from the player mask,
// Euclidean clustering of the rest on the organized grid, and fusion into one warning. It
// keeps working when no ground is visible, which is its point against the Vlaminck baseline.

#include <memory>

#include "detectors/detector.h"
#include "detectors/plane_extraction.h"

namespace etasim {

struct PlaneSegmentationOptions {
  /** Block size of the downsampling (seed 000 section 3.2.1: 2x2, 76 800 points at VGA);
      never below 320 px wide (QVGA input is used as it is). */
  int downsample = 2;
  /** Plane path: "fast" (etasim's cell-based extractor, the default: it agrees with the PCL
      path on every built-in scene, tests/detectors/plane_paths_agreement_test.cpp) or "pcl"
      (integral-image normals + OrganizedMultiPlaneSegmentation, the seed's, the reference). */
  enum class Planes { kFast, kPcl };
  Planes planes = Planes::kFast;
  PlaneExtractionOptions extraction;

  /** Ground: normal within this angle of gravity, rad (seed 000: "almost 0 degree"). */
  double ground_angle = 0.1745;
  /** Ground: at least this many points at full resolution (seed 000: 10 000). */
  int ground_min_points = 10000;
  /** Ground: this far below the sensor, m (seed 000: 0.8-1.2 m for a belt-worn Kinect;
      MakeDetector re-centres the band on the device's mount height). */
  double ground_height_min = 0.8;
  double ground_height_max = 1.2;
  /** Walls: normal within this angle of horizontal, rad; at least this many points at full
      resolution, this vertical extent and this horizontal extent (m): stair risers, box faces,
      door leaves and bins that OMPS fits a plane to stay obstacles; a wall 1 m ahead of a belt
      camera still shows 0.86 m of height and 1.1 m of width. A plane cut by the top of the
      image counts as tall: a walker's camera looking down sees walls only near the floor. */
  double wall_angle = 0.1745;
  int wall_min_points = 4000;
  double wall_min_extent = 0.7;
  double wall_min_width = 1.0;
  /** Refinement: points this close to the ground or a wall join it, m; at least 3 sigma of
      the sensor's depth noise at the point's depth (seed 000 section 3.2.3). */
  double refine_distance = 0.03;
  /** Points this close to a wall join it, m: fixtures on walls (handrails 5-9 cm out, switches,
      frames) are part of the wall, not obstacles in the way. */
  double wall_refine_distance = 0.10;
  /** Clustering: neighbours on the organized grid closer than this join a cluster, m (scaled
      with depth, as PCL's EuclideanClusterComparator does). */
  double cluster_distance = 0.05;
  /** The size threshold of fusion: obstacles need this many points at full resolution. */
  int min_obstacle_points = 600;
  /** Obstacle points lie between these heights above the ground, m: floor noise below, the
      ceiling and fixtures over a walker's head above (a sign at 1.55-1.85 m still counts). */
  double min_obstacle_height = 0.05;
  double max_obstacle_height = 2.0;
  /** Stairs: horizontal planes offset from the ground by a rise in this range are steps, m
      (building codes: 0.10-0.22 m risers). Offsets beyond max are drops. */
  double step_min_rise = 0.06;
  double step_max_rise = 0.25;
  /** Horizontal planes below the ground this far or more make a drop-off, m. */
  double drop_min_depth = 0.06;
  /** A drop is also reported where the ground ends ahead and, where the floor would continue,
      at least this fraction of the image shows nothing or something below the floor (a dark
      stairwell returns no depth at all). */
  double drop_hole_fraction = 0.7;
  /** Use the Kinect SDK's player mask for people (seed 000 section 3.2.4). */
  bool use_player_mask = true;
  /** Height of the sensor above the floor when no ground is found, m. */
  double assumed_sensor_height = 1.0;
  WarningOptions warning;

  /// The user-facing schema (`device.detector_options`), declared once.
  static const OptionTable<PlaneSegmentationOptions>& Table();
  void Validate() const;  ///< std::invalid_argument naming every bad field
};

class PlaneSegmentation final : public Detector {
 public:
  explicit PlaneSegmentation(PlaneSegmentationOptions options);
  /// The detector of a device worn at `mounting`, options read from `options` (may be null).
  static std::unique_ptr<Detector> Make(YamlMap* options, const DeviceMounting& mounting);
  std::string_view name() const override { return "plane_segmentation"; }
  Detections Detect(const SensorFrame& frame) override;
  const PlaneSegmentationOptions& options() const { return options_; }

 private:
  PlaneSegmentationOptions options_;
  std::unique_ptr<PlaneExtractor> extractor_;
  /// The frame's cloud and the clustering's input (everything but obstacle candidates masked),
  /// both reused across frames instead of allocated and copied per frame: together 2 % of
  /// detect time (`etasim bench trial`); the copy alone showed as a third of Detect's own
  /// profile samples, but its cost mostly moved to the next allocation.
  std::shared_ptr<pcl::PointCloud<pcl::PointXYZ>> masked_;
  std::shared_ptr<pcl::PointCloud<pcl::PointXYZ>> cloud_;
};

}  // namespace etasim
