#pragma once
// Evaluation of a detector's Detections against the renderer's GroundTruth of the same frame,
// as the seeds evaluate their systems: pixel- and object-level precision / recall / F (seed 000
// section 4.4, Table 3), the distance of the warned thing against the truth (seed 004 section V:
// "within 10 centimeters") and the 4-class situation confusion matrix obstacle / upstairs /
// downstairs / barrier free (seed 002 section 3.7, Table 6). Independent of any detector (it
// reads only Detections) and of PCL.
//
// Ground truth (world W: x right, y forward, z up; camera C: OpenCV):
//  - An in-range pixel is one whose true depth (along the optical axis) lies within
//    [min_range, max_range]: the sensor cannot see anything else, so nothing else is asked of a
//    detector. Pixels out of range (or with no surface) are ignored by every measure below.
//  - Obstacle pixels: in-range pixels whose true class IsObstacle() (every obstacle kind, doors
//    and people; not floor, walls, ceiling, windows, stairs, handrails).
//  - Ground-truth objects: instances with at least min_object_pixels obstacle pixels (smaller
//    visible parts are not objects to find); an object's rectangle is the bounding box of those
//    pixels (seed 000 defines its objects by rectangles).
//  - Horizontal distance of a pixel: |(p_W - c_W).xy| with p_W = X_WC * unproject(u, v, true
//    depth) and c_W the camera centre, i.e. the distance ignoring world z, as a detector reports
//    it (DetectedObstacle::distance).
//  - "Ahead in the front sector": the forward component (along the camera's optical axis made
//    horizontal) is > 0 and the lateral component is within warning.front_half_width.
//  - Situation truth: downstairs (upstairs) if the scene's floor profile drops (rises) by more
//    than stairs_tolerance within situation_distance along the view direction from the walker,
//    whether or not the sensor sees it; otherwise, from in-range pixels ahead in the front
//    sector within situation_distance (horizontal): downstairs if at least min_situation_pixels
//    stairs pixels lie more than stairs_tolerance below the walker's floor (z of X_WB's
//    translation); else upstairs if as many lie more than stairs_tolerance above it; else obstacle
//    if as many pixels are obstacle pixels or wall pixels whose normal faces the user (angle
//    between the horizontal inverse view direction and the normal <= wall_facing_angle); else
//    barrier free.
//  - Situation prediction, from the Warning: stationary / moving / blocked -> obstacle,
//    stairs_up -> upstairs, stairs_down / drop -> downstairs, none -> barrier free; a warning
//    farther than situation_distance, or to the left or right, counts as barrier free.
//  - Distance truth of a warning: for stationary / moving, the warned obstacle is the detected
//    obstacle whose distance equals warning.distance (nearest if none is equal; among those with
//    the warning's moving flag if any); the ground-truth instance covering most of its mask (its
//    rect if it has no mask) is the warned thing and its true distance is the minimum horizontal
//    distance of that instance's in-range pixels. A mask lying mostly on no instance, the floor
//    or the ceiling is a false warning (no distance sample). For blocked the truth is the nearest
//    in-range wall pixel ahead in the front sector; for stairs_up / stairs_down / drop the nearest
//    in-range stairs pixel ahead in the front sector. No such pixel: no distance sample.

#include <array>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "detectors/detections.h"
#include "detectors/warning.h"
#include "scenes/scene.h"
#include "sensors/pinhole.h"
#include "sensors/sensor_frame.h"

namespace etasim {

struct EvaluationOptions {
  /** Nearest true depth that counts, m (Kinect v1 default range 0.8-4.0 m). @pre > 0 */
  double min_range = 0.8;
  /** Farthest true depth that counts, m. @pre > min_range */
  double max_range = 4.0;
  /** Fewest in-range obstacle pixels of an instance that make it an object to find (300 px
      at 640x480 is ~0.1% of the image: a 10 cm square at 2 m). Scale it with the resolution.
      @pre >= 1 */
  int min_object_pixels = 300;
  /** A detected rectangle matches a ground-truth one when IoU > this (seed 000: 0.5).
      @pre 0 <= iou_threshold < 1 */
  double iou_threshold = 0.5;
  /** What lies within this horizontal distance in the front sector is "ahead" for the
      situation, m: about 3-4 s of walking at 0.8-1 m/s. @pre > 0 */
  double situation_distance = 3.0;
  /** Stairs pixels more than this below (above) the walker's floor make downstairs (upstairs),
      m: well under one rise (0.15-0.18 m), well over floor unevenness. @pre > 0 */
  double stairs_tolerance = 0.05;
  /** A wall pixel blocks the way ahead when its normal is within this angle of the direction
      back towards the user (horizontal), rad (45 deg). @pre 0 < angle < pi/2 */
  double wall_facing_angle = 0.7853981633974483;
  /** Pixels of one kind needed to decide the situation (1: any pixel, as a strict reading of
      the truth). @pre >= 1 */
  int min_situation_pixels = 1;
  /** Reported distances within this of the truth count as right, m (seed 004: 10 cm). @pre > 0 */
  double distance_tolerance = 0.10;
  /** Front sector half width and the rest of the warning quantisation. */
  WarningOptions warning;

  void Validate() const;  ///< throws std::invalid_argument naming the field
};

/// The 4 situations of seed 002 Table 6, in its order.
enum class Situation { kObstacle, kUpstairs, kDownstairs, kBarrierFree };
inline constexpr int kSituationCount = 4;
std::string_view ToString(Situation s);  ///< "obstacle", "upstairs", "downstairs", "barrier_free"
/// The situation a warning announces (ignoring its distance).
Situation SituationOf(Warning::Class c);

/// A ground-truth object of one frame.
struct TruthObject {
  InstanceId instance = 0;
  SemanticClass cls = SemanticClass::kNone;
  std::string name;
  bool moving = false;
  cv::Rect rect;        ///< bounding box of its in-range obstacle pixels
  int pixels = 0;       ///< in-range obstacle pixels
  double distance = 0;  ///< m, minimum horizontal distance of those pixels
};

struct ObjectMatch {
  int detected = -1;  ///< index into Detections::obstacles
  int truth = -1;     ///< index into FrameEvaluation::objects
  double iou = 0;
};

/// The reported distance of the warning against the truth.
struct DistanceCheck {
  Warning::Class cls = Warning::Class::kNone;
  double reported = 0;      ///< warning.distance, m
  double truth = 0;         ///< m
  double error = 0;         ///< reported - truth, m
  InstanceId instance = 0;  ///< the warned thing (0 for blocked / stairs / drop)
  SemanticClass truth_class = SemanticClass::kNone;
};

struct FrameEvaluation {
  double timestamp = 0;
  // Pixel level (in-range pixels only).
  int64_t pixel_tp = 0, pixel_fp = 0, pixel_fn = 0;
  // Object level.
  int object_tp = 0, object_fp = 0, object_fn = 0;
  std::vector<TruthObject> objects;
  std::vector<ObjectMatch> matches;
  // Distance of the warning.
  std::optional<DistanceCheck> distance;
  bool false_warning = false;  ///< a warning with nothing true to measure it against
  // Situation.
  Situation truth = Situation::kBarrierFree;
  Situation predicted = Situation::kBarrierFree;
  // Latency.
  double total_ms = 0;
  std::vector<std::pair<std::string, double>> timings_ms;
};

/// Evaluates one frame. `detections.labels` must be empty (then the union of the obstacle masks
/// is the detected pixels) or the size of the ground truth, as must the obstacle masks.
/// Throws std::invalid_argument on mismatched sizes or bad options.
FrameEvaluation Evaluate(const Detections& detections, const GroundTruth& truth, const Scene& scene,
                         const PinholeIntrinsics& intrinsics,
                         const EvaluationOptions& options = {});

/// Precision, recall and F of seed 000 eq. 1-3, as fractions; 0/0 is 0.
struct PrecisionRecall {
  int64_t tp = 0, fp = 0, fn = 0;
  double precision() const { return tp + fp > 0 ? double(tp) / double(tp + fp) : 0.0; }
  double recall() const { return tp + fn > 0 ? double(tp) / double(tp + fn) : 0.0; }
  double f() const {
    const double p = precision(), r = recall();
    return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
  }
};

/// Summary over a sequence. Empty statistics are 0 with a count of 0.
struct EvaluationSummary {
  int frames = 0;
  PrecisionRecall pixel, object;
  // Absolute distance errors, m. p95 is the nearest-rank 95th percentile.
  int distance_count = 0;
  double distance_mean = 0, distance_p95 = 0, distance_max = 0;
  double distance_within = 0;  ///< fraction of samples with |error| <= distance_tolerance
  double distance_tolerance = 0.10;
  int false_warnings = 0;
  /// confusion[truth][predicted], rows and columns in Situation order.
  std::array<std::array<int64_t, kSituationCount>, kSituationCount> confusion{};
  std::array<double, kSituationCount> recognition_rate{};  ///< diagonal / row sum (0 if empty)
  double accuracy = 0;                                     ///< trace / total
  /// False alarms (seed 004 section V: false positives slowed its users): of the frames whose
  /// truth is barrier free (nothing ahead within situation_distance), those in which the
  /// detector warned of an obstacle or stairs ahead. The confusion matrix's barrier-free row
  /// off its diagonal. A plain count and ratio: intervals belong to trials/statistics.h, which
  /// detectors do not depend on (false_alarms out of free_frames is all it needs).
  int64_t free_frames = 0, false_alarms = 0;
  double false_alarm_rate = 0;  ///< false_alarms / free_frames (0 with no free frame)
  // Latency per frame, ms; stage means over the frames that report the stage, in first-seen order.
  double latency_mean = 0, latency_p95 = 0;
  std::vector<std::pair<std::string, double>> stage_mean_ms;

  /// {"frames", "pixel": {"precision","recall","f","tp","fp","fn"}, "object": {...},
  ///  "distance_error_m": {"mean","p95","max","count","within_0_10","false_warnings"},
  ///  "confusion": {"labels","matrix" (rows truth, columns predicted),"recognition_rate",
  ///  "accuracy"}, "false_alarm": {"rate","alarms","free_frames"},
  ///  "latency_ms": {"mean","p95","per_stage": {name: mean}}}
  nlohmann::json ToJson() const;
  /// The confusion matrix laid out as seed 002 Table 6.
  std::string FormatTable() const;
};

/// Accumulates frame evaluations of a sequence.
class EvaluationAccumulator {
 public:
  explicit EvaluationAccumulator(EvaluationOptions options = {});
  const EvaluationOptions& options() const { return options_; }
  /// Evaluates a frame, adds it and returns it.
  FrameEvaluation Add(const Detections& detections, const GroundTruth& truth, const Scene& scene,
                      const PinholeIntrinsics& intrinsics);
  void Add(const FrameEvaluation& frame);
  int frames() const { return int(frames_.size()); }
  EvaluationSummary Summary() const;

 private:
  EvaluationOptions options_;
  std::vector<FrameEvaluation> frames_;
};

}  // namespace etasim
