#pragma once
// Seed 004 section IV-C (approach 2 of the smart walker): the depth image's point cloud,
// pass-through filters keeping the walker's path (x within +-0.4 m: the 70 cm walker plus 5 cm
// each side) and the Kinect's accurate range (z 0.4-4.0 m), a 1 cm voxel grid, RANSAC for the
// largest plane parallel to the z axis (the floor), removed; what is left above a height
// threshold, if there are enough such points, is an obstacle at the nearest z. No floor plane
// at all means a drop or an obstacle filling the view: a close warning.
//
// "Parallel to the z axis": the seed's camera z axis points into the floor when the camera is
// angled down (seed 004 section III), so the axis used is z made horizontal with the
// accelerometer (z_G, detectors/user_frame.h), which is what the floor is parallel to. The
// pass-through stays in the camera frame, as the seed's. The distance reported is the nearest
// horizontal distance of the obstacle's points (detectors/warning.h), not their camera z.

#include <memory>

#include "detectors/detector.h"
#include "detectors/walker_distance.h"

namespace etasim {

struct WalkerPointcloudOptions {
  /** Pass-through on x (camera frame), m either side (seed 004 section IV-C: 0.4). */
  double half_width = 0.4;
  /** Pass-through on z (camera frame), m (seed 004 section IV-C: 0.4 and 4.0). */
  double min_z = 0.4;
  double max_z = 4.0;
  /** Voxel grid leaf, m (seed 004 section IV-C: 1 cm). */
  double voxel = 0.01;
  /** RANSAC: inlier distance, m, and iterations. The seed gives neither; 2 cm is 3 sigma of the
      Kinect's height noise on the floor at 3 m (depth noise times the sine of the ray's 15 deg
      grazing angle), 200 iterations find a plane holding a third of the points with
      probability 1 - 1e-12. */
  double ransac_distance = 0.02;
  int ransac_iterations = 200;
  /** The plane's normal within this angle of perpendicular to the forward axis z_G, rad. */
  double plane_angle = 0.1745;
  /** Fewer floor voxels than this: no floor (a drop or the view blocked, seed 004 IV-C). */
  int min_floor_voxels = 500;
  /** Points at least this high above the floor plane are obstacle points, m. */
  double min_obstacle_height = 0.05;
  /** At least this many obstacle voxels make an obstacle (seed 004: "if the number of
      remaining points are above a threshold value"; it gives no number). */
  int min_obstacle_voxels = 50;
  /** The obstacle's distance: horizontal from the sensor, or the seed's minimum camera z
      (detectors/walker_distance.h). */
  WalkerDistance distance = WalkerDistance::kHorizontal;
  WarningOptions warning;

  /// The user-facing schema (`device.detector_options`), declared once.
  static const OptionTable<WalkerPointcloudOptions>& Table();
  void Validate() const {
    Table().Validate(*this);
  }  ///< std::invalid_argument naming every bad field
};

class WalkerPointcloud final : public Detector {
 public:
  explicit WalkerPointcloud(WalkerPointcloudOptions options);
  /// The detector of a device worn at `mounting`, options read from `options` (may be null).
  static std::unique_ptr<Detector> Make(YamlMap* options, const DeviceMounting& mounting);
  std::string_view name() const override { return "walker_pointcloud"; }
  Detections Detect(const SensorFrame& frame) override;
  const WalkerPointcloudOptions& options() const { return options_; }

 private:
  WalkerPointcloudOptions options_;
};

}  // namespace etasim
