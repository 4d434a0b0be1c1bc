#pragma once
// Seed 000's baseline [24] (Vlaminck et al., IC3D 2013): voxel-grid downsampling, RANSAC
// planes (the ground constrained to gravity, then walls parallel to it), Euclidean clustering
// of what is left. It needs the ground: when no ground plane is found the frame reports
// nothing, as the seed describes ("the obstacle detection process will terminate").

#include "detectors/detector.h"

namespace etasim {

struct RansacVlaminckOptions {
  /** Block size of the depth downsampling before the cloud is built, px (seed 000 §4.4 timed
      both methods on 640x480 in 2x2 blocks, 76 800 points; 1 = every pixel); never below
      320 px wide, as plane_segmentation (QVGA input is used as it is). */
  int downsample = 2;
  /** Voxel grid leaf, m (NOTES-PCL: 3 cm VoxelGrid 4.7 ms at 320x240). */
  double voxel = 0.03;
  /** Points are used up to this depth, m (Kinect range). */
  double max_depth = 4.0;
  /** RANSAC inlier distance, m, and iterations per plane. */
  double ransac_distance = 0.03;
  int ransac_iterations = 200;
  /** Ground: normal within this angle of gravity, rad; this far below the sensor, m; at least
      this many voxels (seed 000's 10 000 points at VGA over 3 cm voxels: ~800). */
  double ground_angle = 0.1745;
  double ground_height_min = 0.8;
  double ground_height_max = 1.2;
  int ground_min_voxels = 800;
  /** Walls: planes parallel to gravity (within the angle) with at least this many voxels
      (1.35 m^2 at 3 cm: more than any box face or door leaf); at most max_walls are removed. */
  double wall_angle = 0.1745;
  int wall_min_voxels = 1500;
  int max_walls = 4;
  /** Clustering tolerance, m, and the size threshold in voxels. */
  double cluster_tolerance = 0.06;
  int min_obstacle_voxels = 40;
  /** Obstacles lie between these heights above the ground, m. */
  double min_obstacle_height = 0.05;
  double max_obstacle_height = 2.0;
  WarningOptions warning;

  /// The user-facing schema (`device.detector_options`), declared once.
  static const OptionTable<RansacVlaminckOptions>& Table();
  void Validate() const {
    Table().Validate(*this);
  }  ///< std::invalid_argument naming every bad field
};

class RansacVlaminck final : public Detector {
 public:
  explicit RansacVlaminck(RansacVlaminckOptions options);
  /// The detector of a device worn at `mounting`, options read from `options` (may be null).
  static std::unique_ptr<Detector> Make(YamlMap* options, const DeviceMounting& mounting);
  std::string_view name() const override { return "ransac_vlaminck"; }
  Detections Detect(const SensorFrame& frame) override;

 private:
  RansacVlaminckOptions options_;
};

}  // namespace etasim
