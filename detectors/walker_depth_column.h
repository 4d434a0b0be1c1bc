#pragma once
// Seed 004 section IV-B, Algorithm 1 (approach 1 of the smart walker): the depth image's centre
// column band averaged per row, error values (no depth) dropped, then walked bottom to top
// computing the slope between averaged values `difference` rows apart. A slope below
// obstacle_slope (the depth decreasing or standing still: a face rising from the floor) is an
// obstacle, reported at the minimum averaged depth beyond the anomaly; a slope above drop_slope
// (a sudden jump of depth) is a drop, reported just before the jump. With nothing found the path
// is free.
//
// Distances: the seed reports the averaged depth value itself (along the optical axis of its
// tilted camera). Detections and the Warning carry the horizontal distance from the sensor
// (detectors/warning.h), so the row found is back-projected at the band centre and rotated into
// the gravity frame from the accelerometer (detectors/user_frame.h): the camera pitch is not
// assumed, it is measured.

#include <memory>

#include "detectors/detector.h"
#include "detectors/walker_distance.h"

namespace etasim {

struct WalkerDepthColumnOptions {
  /** Width of the centre band as a fraction of the image width. Seed 004 (Fig. 3,
      Algorithm 1's widthOfColumn) gives no value; etasim's 0.1 is 64 px at 640x480, 0.11 m
      wide at 2 m: wide enough for obstacles close to but not on the centre line (seed 004
      section IV-B), narrow enough that a 2 m corridor's side walls stay out of it to 4 m. */
  double column_fraction = 0.1;
  /** A row's average needs at least this fraction of the band's pixels with depth; rows below
      it are error rows and are dropped (seed 004: "We remove these error state values"). */
  double min_valid_fraction = 0.5;
  /** Rows between the two averaged values of one slope (the seed's differenceQuotient(i,
      difference)): the Kinect's depth is quantised in disparity, identical on a whole floor
      row, so slopes over single rows would see plateaus on an empty floor at 3 m. */
  int difference = 8;
  /** Slopes are depth change per radian of view elevation (rows / fy), m/rad, so thresholds do
      not depend on resolution (at 640x480, 1 row = 1/580 rad). The floor seen by the walker
      mount rises from ~0.9 m/rad at the bottom row to ~17 m/rad at 4 m. Below obstacle_slope
      the depth decreases or plateaus: an obstacle (seed 004 section IV-B). */
  double obstacle_slope = 0.3;
  /** Above drop_slope the depth jumps: a drop (seed 004: "sharp increases in depth values"). */
  double drop_slope = 25.0;
  /** Averaged depths beyond this are ignored, m (the Kinect's range, seed 004 section IV-C). */
  double max_depth = 4.0;
  /** Height of the sensor above the floor, m: only for the depth of a drop; Make sets it from
      the mount. */
  double sensor_height = 0.8;
  /** The obstacle's distance: horizontal from the sensor, or the seed's averaged depth value of
      the row found (detectors/walker_distance.h). */
  WalkerDistance distance = WalkerDistance::kHorizontal;
  WarningOptions warning;

  /// The user-facing schema (`device.detector_options`), declared once.
  static const OptionTable<WalkerDepthColumnOptions>& Table();
  void Validate() const {
    Table().Validate(*this);
  }  ///< std::invalid_argument naming every bad field
};

class WalkerDepthColumn final : public Detector {
 public:
  explicit WalkerDepthColumn(WalkerDepthColumnOptions options);
  /// The detector of a device worn at `mounting`, options read from `options` (may be null).
  static std::unique_ptr<Detector> Make(YamlMap* options, const DeviceMounting& mounting);
  std::string_view name() const override { return "walker_depth_column"; }
  Detections Detect(const SensorFrame& frame) override;
  const WalkerDepthColumnOptions& options() const { return options_; }

 private:
  WalkerDepthColumnOptions options_;
};

}  // namespace etasim
