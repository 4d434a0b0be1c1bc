#pragma once
// Helpers shared by the tests: analytic scenes (a wall at a known distance, a box before a
// wall, a sunlit floor), camera poses, running the etasim binary, and assertions on messages.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "detectors/evaluation.h"
#include "scenes/input_error.h"
#include "scenes/scenario_loader.h"
#include "scenes/scene.h"
#include "sensors/geometry_buffer.h"
#include "sensors/kinect_v1.h"
#include "sensors/ray_caster.h"
#include "sim/engine/device_rig.h"

namespace etasim::test {

/// An empty scene with the shipped materials and the "none" instance.
std::shared_ptr<Scene> EmptyScene();
/// Adds an axis-aligned box (one instance) and returns its id.
InstanceId AddBox(Scene& scene, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                  SemanticClass cls, const std::string& material);
/// A person walking along x = 0 from y0 to y1 at `speed` m/s (skin all over); returns its instance.
InstanceId AddWalkingPerson(Scene& scene, double y0, double y1, double speed);
/// A wall facing -y at y = distance, 20 m wide and 10 m high, of `material`.
std::shared_ptr<Scene> WallScene(double distance, const std::string& material = "paint_white");

/// Camera at (0, 0, height) looking along +y, pitched by `pitch` (rad, negative = down).
Eigen::Isometry3d CameraLookingForward(double height, double pitch = 0.0);
/// Mounted camera at rest (no gait motion) at that pose.
MountedCamera AtRest(const Eigen::Isometry3d& X_WC);

/// The default Kinect's geometry pass at X_WC twice: with its options edited by `reference`,
/// then by `candidate` (for tests of a fast path against its reference).
struct BufferPair {
  GeometryBuffer reference, candidate;
};
BufferPair RenderTwice(const RayCaster& caster, const Eigen::Isometry3d& X_WC,
                       const std::function<void(GeometryPassOptions&)>& reference,
                       const std::function<void(GeometryPassOptions&)>& candidate);
/// Expects every array of the pair to be the same bytes; a failure names the array and `what`.
void ExpectSameBuffers(const BufferPair& pair, const std::string& what);

/// The built-in default scenario with its scene, device rig and a walk along it (0.8 m/s, gait
/// on): what the tests of whole default frames start from. Not copyable (the walk refers to
/// the scenario and the scene).
struct DefaultCorridor {
  Scenario scenario = DefaultScenario();
  std::shared_ptr<Scene> scene = std::make_shared<Scene>(BuildScene(scenario));
  DeviceRig rig = MakeDeviceRig(scenario);
  StraightWalk body{scenario, *scene, 0.8, true};
  DefaultCorridor() = default;
  DefaultCorridor(const DefaultCorridor&) = delete;
  DefaultCorridor& operator=(const DefaultCorridor&) = delete;
};

/// Renders one frame of `scene` at time t.
Frame Capture(const std::shared_ptr<Scene>& scene, const Eigen::Isometry3d& X_WC, uint64_t seed = 1,
              double t = 0.0, uint64_t frame = 0, KinectOptions options = {});

/// A detector's output on one rendered frame of a scenario and its evaluation.
struct ScenarioDetection {
  Detections d;
  FrameEvaluation e;
};
/// Renders the frame at time t of scenario `yaml` (clean: the true depth instead of the
/// sensor's) and runs detector `detector`, built with default options for its mounting, on it.
ScenarioDetection DetectOnScenario(const std::string& yaml, double t, bool clean,
                                   const std::string& detector);

/// Runs `etasim ARGS` (a shell command line), returns its exit code; stdout+stderr in *output.
int RunEtasim(const std::string& args, std::string* output);
/// The same with `folder` as the current folder (for relative output paths).
int RunEtasimIn(const std::string& folder, const std::string& args, std::string* output);
/// Runs a `sh` script, returns its exit code; stdout+stderr in *output.
int RunShell(const std::string& script, std::string* output);
/// A fresh, empty temporary folder for one test.
std::string TempDir(const std::string& name);
/// The whole file (a failed expectation when it cannot be read).
std::string ReadFile(const std::string& path);
/// Sorted names in `dir`, hidden ones included.
std::vector<std::string> List(const std::string& dir);
/// Whether `text` is exactly one line (the CLI's error contract).
::testing::AssertionResult IsOneLine(const std::string& text);

}  // namespace etasim::test

namespace etasim {

/// Whether `text` contains `part`, with both shown on failure.
inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

/// Runs `f`, which must throw an InputError, and returns its message ("" when it did not throw).
/// Every user-facing error is one line, and that is checked here too.
template <class F>
std::string InputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return msg;
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

}  // namespace etasim
