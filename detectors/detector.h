#pragma once
// The detector interface: a detector sees only what a real device delivers (depth, RGB,
// accelerometer, player mask, intrinsics, timestamp), never the scene or ground truth, so the
// same code runs on recorded Kinect sequences.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "detectors/detections.h"
#include "sensors/sensor_channels.h"
#include "sensors/sensor_frame.h"

namespace etasim {

class YamlMap;
class StereoRectifier;

class Detector {
 public:
  virtual ~Detector() = default;
  virtual std::string_view name() const = 0;
  virtual Detections Detect(const SensorFrame& frame) = 0;
};

/// What a detector may know about the device beyond the frame itself: how it is worn.
struct DeviceMounting {
  double sensor_height = 1.0;  ///< m above the floor (the ground check is scaled to it)
  /// What the device's sensor delivers; when set, a detector needing more is refused.
  std::optional<SensorChannels> channels;
  std::string sensor_model;  ///< for that message
  /// The calibration made at device setup (detectors/stereo_rectifier.h) for a sensor that
  /// delivers a raw stereo pair; null when there is nothing to rectify.
  std::shared_ptr<const StereoRectifier> stereo_rectifier = nullptr;
};

/// One detector of the registry (detectors/detector_registry.cpp).
struct DetectorEntry {
  const char* name;
  SensorChannels needs;  ///< refused on a sensor without these
  SensorChannels reads;  ///< what it uses when present: trials render only these
  std::unique_ptr<Detector> (*make)(YamlMap* options, const DeviceMounting& mounting);
  const char* summary;
};
const std::vector<DetectorEntry>& DetectorRegistry();
/// The entry named `name`, or null.
const DetectorEntry* FindDetector(const std::string& name);

/// Names of the built-in detectors.
const std::vector<std::string>& DetectorNames();
/// Builds detector `name` with options from `options` (may be null: all defaults). Unknown
/// names, bad options and a sensor without the channels it needs are InputErrors (one line).
std::unique_ptr<Detector> MakeDetector(const std::string& name, YamlMap* options,
                                       const DeviceMounting& mounting, const std::string& file = "",
                                       int line = 0);

}  // namespace etasim
