#pragma once
// Valid depth of a frame: of the pixels whose true depth lies in the sensor's range, those it
// measures within 1 px of the true disparity (the Middlebury bad-pixel threshold, as
// sim/study/lighting_comparison.h counts the Kinect's). The Kinect's depth is read as a disparity
// f b / z with its projector baseline b, so the tolerance is that of its own correlation. A
// sensor without a depth channel in the trial (the stereo camera delivers a pair, its detector
// matches it) counts no valid depth: `measured` is false.

#include <cstdint>

#include "sensors/sensor_frame.h"
#include "sensors/sensor_registry.h"

namespace etasim {

struct DepthCount {
  bool measured = false;  ///< false: the sensor delivers no depth to count
  int64_t in_range = 0;   ///< pixels whose true depth is in [MinRange, MaxRange]
  int64_t valid = 0;      ///< of those, read within 1 px of the true disparity
  void Add(const DepthCount& o) {
    measured = measured || o.measured;
    in_range += o.in_range, valid += o.valid;
  }
  /// valid / in_range; NaN when nothing was measured or nothing was in range.
  double fraction() const;
};

/// Counts one frame of `sensor` (the options it was rendered with).
DepthCount CountValidDepth(const Frame& frame, const SensorOptions& sensor);

}  // namespace etasim
