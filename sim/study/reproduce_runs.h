#pragma once
// What the tables of `etasim reproduce detection` share (sim/cli/reproduce_command.cpp): the
// built-in scene sets, the device each detector is worn on, and running a detector over a scene.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "detectors/evaluation.h"
#include "scenes/scenario.h"
#include "sim/engine/frame_source.h"
#include "sim/engine/progress_callback.h"

namespace etasim {

/// Options of `reproduce detection`, declared once (the CLI fills them, every table reads them).
struct ReproduceDetectionOptions {
  int frames = 20;           ///< per scenario of the seed 000 sets
  int situation_frames = 5;  ///< per seed 004 Table I situation
  int table6_frames = 4;     ///< per scene of the seed 002 Table 6 set, per detector
  int stair_frames = 12;     ///< per stair scene walk (seed 001 section 4.2.2), per detector
  int decision_frames = 2;   ///< per seed 003 decision scene
  int jobs = 0;
  std::string json;
  bool quiet = false;
};

/// The .yaml files of assets/<folder>, sorted.
std::vector<std::string> ScenariosIn(const std::string& folder);

/// A detector with the device it is worn on: its seed's device preset (assets/devices), the
/// preset's detector replaced by this one, so that a stereo detector sees the scene through the
/// stereo camera and a Kinect detector through the Kinect, from the same walk.
struct WornDetector {
  std::string detector;
  std::string preset;
  std::string why;  ///< which seed's device and why, for the printed tables
  /// Situations its Warning can announce (obstacle, upstairs, downstairs, barrier free).
  std::array<bool, kSituationCount> reports{};
};
/// Every registered detector (detectors/detector_registry.cpp) with its device: each one's
/// Warning classifies the way ahead into some of seed 002 Table 6's situations.
const std::vector<WornDetector>& WornDetectors();
const WornDetector& WornDetectorOf(const std::string& detector);

/// `s` seen by `worn`'s device, frames `1 / rate` s apart whatever the device's own rate (so
/// every device sees the same poses of the walk).
Scenario WornBy(Scenario s, const WornDetector& worn, double rate);

/// One frame of a run, handed to a visitor (called concurrently, one call per frame).
struct RunFrame {
  size_t index;
  const SourceFrame& frame;
  const Detections& detections;
  const FrameEvaluation& evaluation;
  const FrameSource& source;
};
using FrameVisitor = std::function<void(const RunFrame&)>;

/// Every frame of `scenario` (source options `o`) through `detector`, evaluated (evaluation.h),
/// in frame order; `visit` sees each frame with its detections. `options`: the detector's
/// options as YAML text (empty: its defaults).
std::vector<FrameEvaluation> RunScenario(const Scenario& scenario, const std::string& detector,
                                         const FrameSourceOptions& o, ProgressCounter& progress,
                                         const FrameVisitor& visit = {},
                                         const std::string& options = "");

/// Every frame of every scenario file of `files` with its own device, evaluated for `detector`
/// (with `options`, YAML text, as RunScenario).
std::vector<FrameEvaluation> RunSet(const std::vector<std::string>& files,
                                    const std::string& detector, int frames, bool walk,
                                    ProgressCounter& progress,
                                    std::vector<Detections>* detections = nullptr,
                                    const std::string& options = "");

EvaluationSummary Summarise(const std::vector<FrameEvaluation>& evals);

/// printf onto the end of `text` (the tables print into a string, written once the progress bar
/// is done); lines longer than 1000 characters are cut.
void Appendf(std::string& text, const char* format, ...) __attribute__((format(printf, 2, 3)));

}  // namespace etasim
