#pragma once
// Where frames for `detect` (and later suites) come from: rendered from a scenario along the
// device's path, or read back from a TUM RGB-D folder (recorded or rendered). Both give the
// observed frame and, when it exists, its ground truth.

#include <memory>
#include <optional>
#include <string>

#include "detectors/detector.h"
#include "scenes/scenario.h"
#include "scenes/scene.h"
#include "sensors/sensor_frame.h"

namespace etasim {

struct SourceFrame {
  SensorFrame observed;
  std::optional<GroundTruth> truth;
};

struct FrameSourceOptions {
  int frames = 20;     ///< scenario: frames at the device rate
  double start = 0.0;  ///< scenario: time of the first frame, s
  bool walk = false;   ///< scenario: walk towards the goal
  std::optional<uint64_t> seed;
  bool clean = false;  ///< observe the true depth (within the sensor's range) instead
  /// A stereo calibration file (detectors/stereo_calibration.h) that rectifies raw pairs,
  /// instead of the device's own (a scenario: calibrated at setup; a folder: its
  /// stereo_calibration.yml).
  std::string calib;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual size_t size() const = 0;
  /// Frame k; thread-safe.
  virtual SourceFrame Get(size_t k) const = 0;
  /// The scene (instances and classes) ground truth refers to; null without ground truth.
  virtual const Scene* scene() const = 0;
  virtual DeviceMounting mounting() const = 0;
  virtual std::string description() const = 0;
  /// The scenario, when the frames come from one.
  virtual const Scenario* scenario() const { return nullptr; }
};

/// A TUM folder (has depth.txt) or a scenario file ("default" for the built-in one).
std::unique_ptr<FrameSource> OpenFrameSource(const std::string& input,
                                             const FrameSourceOptions& options);
/// Frames rendered from an already loaded scenario.
std::unique_ptr<FrameSource> OpenScenarioSource(Scenario scenario,
                                                const FrameSourceOptions& options);

}  // namespace etasim
