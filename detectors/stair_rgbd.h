#pragma once
// Seed 001's stair detector (section 3.7): stair edges in colour (detectors/stair_edges.h:
// Gabor, threshold, thinning, Hough, the chirp group of lines) fused with step planes in
// depth (3.7.3-3.7.4). Depth: the cloud in the walking band, heights from the accelerometer's
// gravity; horizontal levels are sharp peaks of the height histogram that reach some way
// along the walking direction (a riser or a person spreads over heights); steps are levels at
// consistent multiples of one rise from the floor, each farther than the one before. Up or
// down from the sign of the rises; distance to the first step edge, horizontal.
//
// Fusion: two consistent step levels are stairs on their own; one level needs a chirp group
// whose lines lie on the steps. Lines without step levels (floor stripes, mats, posters) are
// never stairs.

#include <memory>

#include "detectors/detector.h"
#include "detectors/stair_edges.h"

namespace etasim {

struct StairRgbdOptions {
  StairEdgeOptions edges;
  /** Depth is read every `depth_step` pixels in both directions (2: 320x240 of a VGA frame). */
  int depth_step = 2;
  /** The walking band: points within this lateral distance of the walking line, m (a step
      edge must cross it to be in the way; a little wider than the 0.35 m front sector). */
  double band_half_width = 0.4;
  /** Points between these horizontal distances, m (Kinect v1: 0.8-4 m is reliable). */
  double min_distance = 0.4;
  double max_distance = 4.5;
  /** Floor: the nearest level within this of the mount height below the sensor, m; under
      half a rise, or the first tread is taken for the floor when the floor is out of view. */
  double floor_search = 0.08;
  /** Height histogram bin, m; a level is the sum of the bins within +-level_half_width. */
  double bin = 0.01;
  double level_half_width = 0.02;
  /** A level: at least this many points (at the processing resolution, 320x240 for VGA). */
  int min_level_points = 120;
  /** A level's points stand out: at least this times the mean of the bins 3-6 cm away. */
  double level_prominence = 2.5;
  /** A level reaches at least this far along the walking direction, m (a tread; a riser or a
      person at one height is a few cm deep). */
  double min_tread_depth = 0.04;
  /** Rises of a flight, m (building codes: 0.10-0.22 m risers; as plane_segmentation). */
  double step_min_rise = 0.06;
  double step_max_rise = 0.25;
  /** A level k rises above the floor is within this share of a rise of k x rise. */
  double rise_tolerance = 0.25;
  /** Levels needed without colour support, and with it. */
  int min_levels_depth_only = 2;
  int min_levels_with_colour = 1;
  /** Colour support: at least this many lines of the chirp group lie, by their depth, between
      the first step and the last level (+- 0.3 m). */
  int min_supporting_lines = 2;
  WarningOptions warning;

  /// The user-facing schema (`device.detector_options`), declared once.
  static const OptionTable<StairRgbdOptions>& Table();
  void Validate() const;  ///< std::invalid_argument naming every bad field
};

class StairRgbd final : public Detector {
 public:
  explicit StairRgbd(StairRgbdOptions options);
  /// The detector of a device worn at `mounting` (its height is the floor prior).
  static std::unique_ptr<Detector> Make(YamlMap* options, const DeviceMounting& mounting);
  std::string_view name() const override { return "stair_rgbd"; }
  Detections Detect(const SensorFrame& frame) override;
  const StairRgbdOptions& options() const { return options_; }
  /// The colour stage's result of the last Detect (for tests and debugging images).
  const StairEdges& last_edges() const { return edges_; }

 private:
  StairRgbdOptions options_;
  double sensor_height_ = 1.0;
  StairEdges edges_;
};

}  // namespace etasim
