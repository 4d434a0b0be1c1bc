#pragma once
// Trials of many walkers: building the setup from a scenario and overrides, running the
// walkers in parallel (deterministic whatever the thread count), and summarising them into the
// results.json contract (docs/ARCHITECTURE.md §7).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/engine/progress_callback.h"
#include "sim/engine/trial_loop.h"

namespace etasim {

struct TrialOverrides {
  /// A device preset (scenes/device_preset.h) replacing the scenario's device; --encoding and
  /// --detector then override parts of it.
  std::optional<std::string> device;
  std::optional<std::string> profile, encoding, detector;
  std::optional<int> walkers;
  std::optional<uint64_t> seed;
  bool no_device = false;
  bool no_cane = false;  ///< the walker carries no white cane, whatever the profile says
  std::optional<double> compute_time;
  bool measured_compute_time = false;  ///< the detector's own time on this machine
  bool full_resolution = false;        ///< VGA frames instead of the Kinect's QVGA mode
};

struct TrialPlan {
  Scenario scenario;
  TrialSetup setup;
  int walkers = 20;
  uint64_t seed = 1;
  std::string device_name;    ///< "kinect_v1+plane_segmentation+tongue_matrix" or "none"
  std::string device_preset;  ///< its preset's name, when --device chose it
};

/// Validates everything (InputError on bad names, files, options, an impossible goal) before
/// any walker runs.
TrialPlan MakeTrialPlan(Scenario scenario, const TrialOverrides& overrides);

/// Runs every walker of the plan (TBB; results in walker order), reporting each finished
/// walker to `progress` (may be empty).
std::vector<TrialOutcome> RunTrials(const TrialPlan& plan, const ProgressCallback& progress = {});

/// The results.json document of a finished trial; `wall_s` is the run's wall time.
nlohmann::json ResultsJson(const TrialPlan& plan, const std::vector<TrialOutcome>& outcomes,
                           double wall_s);

}  // namespace etasim
