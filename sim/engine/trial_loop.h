#pragma once
// The closed loop of one simulated walker (docs/ARCHITECTURE.md §1, §6): a fixed-step world
// (people and the walker move), sensor frames taken when the device's pipeline is free,
// detector compute time before a warning exists, the code's delivery time, the person's
// reaction time, then motion. That chain of delays is what makes collisions happen or not,
// so every link of it is explicit here:
//
//   t_capture -> (+compute_time) warning -> encoder starts a code (its update policy)
//             -> (+code duration) delivered -> perception draw -> (+reaction time) the walker acts

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "detectors/detector.h"
#include "detectors/evaluation.h"
#include "scenes/scenario.h"
#include "scenes/scene.h"
#include "sensors/body_mount.h"
#include "sensors/ray_caster.h"
#include "sensors/sensor_registry.h"
#include "sim/engine/valid_depth.h"
#include "trials/encoding.h"
#include "trials/perception.h"
#include "trials/trial_record.h"
#include "trials/walker_profile.h"

namespace etasim {

struct TrialSetup {
  const Scenario* scenario = nullptr;
  std::shared_ptr<const Scene> scene;
  std::shared_ptr<const SceneGeometry> geometry;
  WalkerProfile profile;
  bool device = true;    ///< wear the device (false: the profile's own senses only)
  SensorOptions sensor;  ///< the sensor as the trial runs it (QVGA Kinect by default)
  BodyMountOptions mount;
  double rate = 10;  ///< Hz the sensor streams at
  /** s from a frame's capture to its warning: the detector's compute time on the device
      (seed 000: 4-5 Hz on a laptop, 0.2 s; a Raspberry Pi at 1 Hz, 1.0 s). The pipeline takes
      the next frame only when free. */
  double compute_time = 0.2;
  /** Use the detector's own compute time on this machine, frame by frame, instead of
      compute_time: how the device would behave if it ran here. The trial then depends on the
      machine's speed and load (its bytes are no longer a function of the seed alone). */
  bool measured_compute_time = false;
  std::string detector = "plane_segmentation";
  YAML::Node detector_options;  ///< may be null
  std::string detector_file;    ///< for messages
  std::shared_ptr<const Encoding> encoding;
  PerceptionOptions perception;
  double dt = 0.05;       ///< s world step
  double time_limit = 0;  ///< s; 0 = the scenario's walker.time_limit (scenes/scenario.h)
  int snapshots = 0;      ///< sensor frames to keep for the report
};

struct TrialOutcome {
  TrialRecord record;
  std::vector<FrameEvaluation> detection;  ///< one per processed frame
  DepthCount depth;  ///< valid depth over those frames (sim/engine/valid_depth.h)
  double simulated_s = 0, compute_s = 0;  ///< simulated time, and wall time spent on it
};

/// The random streams of one walker's trial (docs/ARCHITECTURE.md §8). `person` (their speed,
/// reaction time, drift, coin tosses) hashes the suite seed, scenario and walker index only: the
/// same people walk with every device and without one, so comparing devices compares like with
/// like (common random numbers). `device` (sensor noise, what they perceive of each code) also
/// hashes the device. Neither depends on --jobs or sharding.
struct WalkerSeeds {
  uint64_t person = 0, device = 0;
};
WalkerSeeds SeedsOf(uint64_t seed, const std::string& scenario_sha, const std::string& device,
                    int index);

/// s from an obstacle entering the device's range to the walker braking, walking at their own
/// pace (the walking-speed law's latency, trials/speed_law.h): the wait for the next frame, the
/// compute time, a near front code's delivery, the person's reaction and walking's dual-task
/// cost (PerceptionLoadOptions::walking_rt). Needs setup.encoding.
double DeviceLatency(const TrialSetup& setup, const WalkerProfile& person);

/// Individual `index` of the trial: draws the person from the profile and runs the loop. Pure
/// function of (setup, index, seeds) apart from compute_s.
TrialOutcome RunTrial(const TrialSetup& setup, int index, const WalkerSeeds& seeds);

/// The setup's detector with its options (InputError on bad names or options).
/// What the detector may know of the trial's device (mount height, sensor channels).
DeviceMounting MountingOf(const TrialSetup& setup);
std::unique_ptr<Detector> MakeTrialDetector(const TrialSetup& setup);

}  // namespace etasim
