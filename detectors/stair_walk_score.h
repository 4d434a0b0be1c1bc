#pragma once
// Stair detection rate and distance error over a walk towards stairs (seed 001 section 4.2.2
// reports a detection rate; its abstract 82.9 % and 493 ms per frame). Truth from the scenario's
// flights and the camera's true pose, never from the detector; the caller renders the frames
// (tests/detectors/stair_rgbd_test.cpp; `etasim reproduce detection` can loop the same way).

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "detectors/detections.h"
#include "scenes/scenario.h"
#include "sensors/pinhole.h"

namespace etasim {

/// The first flight ahead of a camera walking along the corridor (+y).
struct StairTruth {
  bool ahead = false;
  bool up = false;
  double distance = 0.0;  ///< m, horizontal from the camera to the first step edge (nosing)
  /** A camera H above the floor sees a strip run - rise D / H of each tread below a top nosing
      D away, none beyond D = H run / rise: true for flights up, and for flights down while at
      least a fifth of each tread is in sight (depth cannot see steps it cannot see). */
  bool treads_visible = false;
  /** The first step edge (its middle on the camera's walking line) projects into the image:
      a chest camera loses a flight's first edge below its view within ~1.3 m. */
  bool edge_in_view = false;
  bool in_sight() const { return treads_visible && edge_in_view; }
};
StairTruth TrueStairsAhead(const Scenario& scenario, const Eigen::Isometry3d& X_WC,
                           const PinholeIntrinsics& K);

struct StairWalkScore {
  /// Frames with a first step edge in [min_distance, max_distance] m are positives; frames
  /// with none within max_distance + 1 m are negatives; the rest are not scored.
  double min_distance = 0.8;
  double max_distance = 3.0;
  /** Count only positives whose treads and first edge are in sight (StairTruth::in_sight). */
  bool visible_only = false;
  int positives = 0, detected = 0, wrong_direction = 0;
  int negatives = 0, false_alarms = 0;
  double abs_error_sum = 0.0, max_abs_error = 0.0;

  void Add(const Detections& d, const StairTruth& truth);
  double Rate() const { return positives ? double(detected) / positives : 0.0; }
  double MeanAbsError() const { return detected ? abs_error_sum / detected : 0.0; }
  double FalseAlarmRate() const { return negatives ? double(false_alarms) / negatives : 0.0; }
  nlohmann::json ToJson() const;
  /// The same frames scored over the whole window and over the frames with treads in sight.
  static std::pair<StairWalkScore, StairWalkScore> Pair(double min_distance = 0.8,
                                                        double max_distance = 3.0);
};

}  // namespace etasim
