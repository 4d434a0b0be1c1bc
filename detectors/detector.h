#pragma once
// The detector interface: a detector sees only what a real device delivers (depth, RGB,
// accelerometer, player mask, intrinsics, timestamp), never the scene or ground truth, so the
// same code runs on recorded Kinect sequences.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "detectors/detections.h"
#include "sensors/sensor_frame.h"

namespace etasim {

class YamlMap;

class Detector {
 public:
  virtual ~Detector() = default;
  virtual std::string_view name() const = 0;
  virtual Detections Detect(const SensorFrame& frame) = 0;
};

/// What a detector may know about the device beyond the frame itself: how it is worn.
struct DeviceMounting {
  double sensor_height = 1.0;  ///< m above the floor (the ground check is scaled to it)
};

/// Names of the built-in detectors.
const std::vector<std::string>& DetectorNames();
/// Builds detector `name` with options from `options` (may be null: all defaults). Unknown
/// names and bad options are InputErrors listing what is allowed.
std::unique_ptr<Detector> MakeDetector(const std::string& name, YamlMap* options, const DeviceMounting& mounting,
                                       const std::string& file = "", int line = 0);

}  // namespace etasim
