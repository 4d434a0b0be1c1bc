#pragma once
// What one simulated walker's trial leaves behind: its path, its events and its metrics
// (docs/ARCHITECTURE.md §6). trials.jsonl holds one of these per line; results.json summarises
// them; report.html draws them.

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "detectors/detections.h"
#include "detectors/warning.h"
#include "sensors/sensor_frame.h"

namespace etasim {

struct PathSample {
  double t = 0;         ///< s
  double x = 0, y = 0;  ///< m, world
  double heading = 0;   ///< rad, atan2 convention of PlanarPose (0 = +y)
  double speed = 0;     ///< m/s
};

struct TrialEvent {
  enum class Type {
    kCollision,         ///< a body (or head) contact starts: contact_episodes.h
    kNearMiss,          ///< clearance under 0.3 m to an instance never touched
    kFall,              ///< stepped into a descending stair or drop unwarned
    kWarningSent,       ///< the device started delivering a code
    kWarningPerceived,  ///< the person understood a code (correctly or not)
    kMisread,           ///< perceived code differs from the delivered one
    kStop,              ///< the walker stopped (to scan, at stairs, at a cane contact)
    kCaneContact,       ///< the white cane touched something
    kGoal,              ///< reached the goal
    kTurnedBack,        ///< gave up: no way round after repeated scans
    kTimeout,           ///< gave up: the trial's time limit
    kWarningIgnored,    ///< understood, but not heeded: low trust (trials/trust_model.h)
    kFalseAlarm,        ///< a warning episode with nothing found (what: the trust left)
  };
  /// The last type: readers of event names (sim/study/suite_trial_line.cpp) iterate up to it, so a
  /// new type is added here, after kFalseAlarm, and moves this line.
  static constexpr Type kLastType = Type::kFalseAlarm;
  double t = 0;
  Type type = Type::kStop;
  double x = 0, y = 0;  ///< where the walker was
  int instance = 0;     ///< scene instance involved (0 = none)
  std::string what;     ///< class or code name, e.g. "sign", "S-front-near"
};

std::string_view ToString(TrialEvent::Type t);

struct TrialMetrics {
  int collisions = 0;
  int head_collisions = 0;  ///< of which above 1.2 m: what a cane cannot find
  int falls = 0;
  int near_misses = 0;
  int stops = 0;
  int warnings_sent = 0;
  int warnings_perceived = 0;
  int warnings_misread = 0;
  double time = 0;             ///< s until the goal, a fall or the time limit
  double distance = 0;         ///< m walked
  double walking_speed = 0;    ///< m/s: progress towards the goal per second
  double ppws = 0;             ///< percentage of preferred walking speed: speed / preferred x 100
  double path_efficiency = 0;  ///< straight start-goal distance / distance walked
  bool reached_goal = false;
  bool turned_back = false;
};

/// A sensor frame kept for the report.
/// A frame the report shows: the data, not a picture of it (the engine records, the report
/// draws: sim/report/detection_overlay.h).
struct FrameSnapshot {
  double t = 0;
  SensorFrame frame;             ///< what the device saw (its own copy of the images)
  Detections detections;         ///< what its detector found in it
  double near_m = 0, far_m = 0;  ///< the sensor's range, for the depth colours
  Warning warning;
};

struct TrialRecord {
  int walker = 0;
  uint64_t seed = 0;         ///< the person's seed (the same person with every device)
  uint64_t device_seed = 0;  ///< the device's streams: sensor noise, perception
  std::string profile;
  double preferred_speed = 0;  ///< m/s of this individual
  std::vector<PathSample> path;
  std::vector<TrialEvent> events;
  TrialMetrics metrics;
  std::vector<FrameSnapshot> snapshots;
};

}  // namespace etasim
