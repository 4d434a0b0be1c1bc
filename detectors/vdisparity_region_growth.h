#pragma once
// Seed 002's obstacle detector (sections 2.2-2.8): the Kinect depth map as 8 bits
// (detectors/v_disparity.h), morphological closing, V-disparity with a least-squares quadratic
// ground curve and the ground height threshold TH1 (eq. 3), descending stairs from vertical
// depth jumps (TH3) and a Hough line, edge removal (eq. 4, TH2), ground removal (eq. 5), the
// range cut (< 3 m), seeds by eq. (6) and seeded region growth, and rising stairs from the
// hierarchical depth of a region. Output: obstacles, stairs up/down and one Warning; seed 002's
// four classes (Table 6) follow from the warning's class (detectors/evaluation.h SituationOf).

#include <memory>

#include "detectors/detector.h"
#include "detectors/v_disparity.h"

namespace etasim {

struct VDisparityRegionGrowthOptions {
  /** Full scale of the 8-bit depth map, m: P = 255 z / max_depth (the Kinect's 4.0 m range,
      seed 002 section 3). */
  double max_depth = 4.0;
  /** Side of the square structuring element of the closing (section 2.2; the seed gives no
      size), px at 640 wide. */
  int closing_size = 5;
  /** TH1's offset below the ground curve, levels (eq. 3: 35). */
  int ground_offset = 35;
  /** TH2: a pixel whose summed absolute difference to its 8 neighbours reaches this is an edge
      and is removed (eq. 4: 15). Region growth joins 8-neighbours that differ by less. */
  int edge_threshold = 15;
  /** TH3: a pixel below one at least this many levels farther is a possible stair-edge point
      (section 2.5: 50). */
  int drop_threshold = 50;
  /** n of eq. (5): the ground ramp is checked over this many rows (10). */
  int ground_window = 10;
  /** Eq. (5): the ground's value rises by at least this over the window, levels (2). */
  int ground_rise = 2;
  /** Only what is nearer than this is labelled, m (section 2.7: 3 m). */
  double max_range = 3.0;
  /** Region pixels at least this far below the floor the user stands on are a tread of a
      flight down or the floor past a drop, not an obstacle (seed 002 Table 6: no descending
      flight is called an obstacle; section 3.2: an obstacle "affects the path of a user").
      Where they lie ahead they are reported as stairs down at the nearest. m: 0.10 is below
      the lowest riser of a flight (0.15 m on seed 002's path) and above the floor's height
      noise within 3 m (the Kinect's depth noise at a grazing ray). */
  double descent_depth = 0.10;
  /** RANSAC inlier distance of the ground plane in 3D (seed 002 section 2.6), m: half the
      descent_depth, so that a landing and the floor a flight below it are two planes. */
  double floor_inlier_distance = 0.05;
  /** Descending stairs: the Hough line of possible points (section 2.5) is at most this far
      from horizontal, rad, and at least this long (px at 640 wide), with this many votes. */
  double stair_line_angle = 0.2618;
  int stair_line_length = 64;
  int stair_line_votes = 30;
  /** Regions smaller than this are not objects, px at 640x480. */
  int min_region_pixels = 500;
  /** Rising stairs (section 2.8, "hierarchical from top to bottom and from large to small"): a
      region whose row-median depth falls from top to bottom in at least stair_min_steps
      plateaus (risers: each at least stair_plateau_rows rows at 480 high within the Kinect's
      noise of its first row; a 16 cm riser at 3 m spans 30), plateaus stair_min_run apart in
      depth (m). Regions in front of a flight, no higher than its lowest point and at most
      stair_max_run nearer, are its lower steps (m). */
  int stair_min_steps = 2;
  int stair_plateau_rows = 10;
  double stair_min_run = 0.15;
  double stair_max_run = 0.45;
  /** Rising stairs: the tallest riser, m. A building's stair rises at most 0.22 m (UK Approved
      Document K, Table 1.1: private stairs 0.15-0.22 m; general access 0.17 m); 0.25 leaves
      the Kinect's noise and the gait's pitch a margin. Taller uniform faces are not risers. */
  double stair_max_rise = 0.25;
  GroundCurveOptions ground_curve;
  WarningOptions warning;

  /// The user-facing schema (`device.detector_options`), declared once.
  static const OptionTable<VDisparityRegionGrowthOptions>& Table();
  void Validate() const {
    Table().Validate(*this);
  }  ///< std::invalid_argument naming every bad field
};

/// The intermediate images of one frame (for tests and figures), CV_8U at the input size.
struct VDisparityStages {
  cv::Mat p8, closed, no_edges, no_ground, possible_stair_points;
  VDisparity vdisparity;
  GroundCurve ground;
};

class VDisparityRegionGrowth final : public Detector {
 public:
  explicit VDisparityRegionGrowth(VDisparityRegionGrowthOptions options,
                                  double sensor_height = 1.0);
  /// The detector of a device worn at `mounting`, options read from `options` (may be null).
  static std::unique_ptr<Detector> Make(YamlMap* options, const DeviceMounting& mounting);
  std::string_view name() const override { return "vdisparity_region_growth"; }
  Detections Detect(const SensorFrame& frame) override;
  /// Detect, keeping the intermediate images in *stages.
  Detections Detect(const SensorFrame& frame, VDisparityStages* stages);
  const VDisparityRegionGrowthOptions& options() const { return options_; }

 private:
  VDisparityRegionGrowthOptions options_;
  double sensor_height_;  ///< m, when the ground pixels give none
};

}  // namespace etasim
