#pragma once
// The seeds' closed-loop experiments replayed with simulated walkers (`etasim reproduce
// trials`): seed 003 section V (30 m path with 0, 2 and 5 obstacles: speed and avoidance with
// the vibration belt vs the cane), seed 004 Table II (hallway empty and with obstacles: time and
// hits with the smart walker vs walker and cane) and seed 002 section 3.9 (time with the cane vs
// the cane plus the spoken warnings) and seed 000 section 4.6 (avoidance of obstacles in front,
// left and right of the walking line with the tongue display). The scenarios are in
// assets/scenarios/seed00*_*/.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/engine/progress_callback.h"
#include "trials/free_parameters.h"

namespace etasim {

struct TrialReplicationOptions {
  int walkers = 10;               ///< per condition
  std::vector<std::string> only;  ///< experiment ids to run (ExperimentIds()); empty = all
  /// Free parameter values laid over the profiles (`--calibration FILE`,
  /// sim/study/calibrate_file.h; `etasim calibrate` while it fits); empty = the profiles' own
  /// values.
  ProfileValues calibration;
  void Validate() const;  ///< InputError naming the bad value
  static std::vector<std::string> ExperimentIds();
  /// Walker trials the options will run (for a progress bar).
  int TotalWalkers() const;
};

/// The arms the experiments run ("seed003_cane_0", "seed004_smart_empty", ...): the keys of the
/// JSON's "arms" (each arm's SummaryJson) and of the figures (sim/study/calibrate_figures.h).
std::vector<std::string> ReplicationArmIds();
bool ReplicationArmWearsDevice(const std::string& id);  ///< InputError for an unknown id
/// Runs one arm as ReplicateTrials does (its walkers, options' walkers and calibration): its
/// SummaryJson.
nlohmann::json RunReplicationArm(const std::string& id, const TrialReplicationOptions& options,
                                 const ProgressCallback& progress = {});

/// Runs the experiments; the JSON holds, per experiment, every condition's summary, the
/// derived figures the seed reports (avoidance rate, time in m:ss, paired differences) and the
/// seed's own numbers; "arms" every arm's summary by id; "figures" each figure set's paper
/// figures against the predictions (FiguresJson). `text` receives the tables as printed.
nlohmann::json ReplicateTrials(const TrialReplicationOptions& options,
                               const ProgressCallback& progress, std::string* text);

}  // namespace etasim
