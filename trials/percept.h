#pragma once
// What a walker knows at a moment, whatever told them: a device code they understood, the
// cane's tip, their own body bumping into something, or their eyes.

#include "detectors/warning.h"
#include "scenes/scene.h"

namespace etasim {

struct Percept {
  enum class Source {
    kDevice,  ///< a code of the ETA, as understood (it may be a misreading)
    kCane,    ///< the long cane's tip: low things and drops within reach
    kTouch,   ///< the body bumped into it: the person knows its height and where it is
    kSight,   ///< a sighted walker's eyes
  };
  Warning meaning;
  bool knows_distance =
      false;  ///< voice, sight, cane and touch say how far; tongue and belt only a level
  bool knows_direction = true;  ///< walker handles do not say where
  double t = 0;                 ///< s when the walker acts on it (reaction time included)
  Source source = Source::kDevice;
  InstanceId instance = 0;  ///< what the cane, body or eyes met (0 for device codes)
};

}  // namespace etasim
