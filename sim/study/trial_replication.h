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

namespace etasim {


struct TrialReplicationOptions {
  int walkers = 10;  ///< per condition
  std::vector<std::string>
      only;               ///< experiment ids to run (ExperimentIds()); empty = all
  void Validate() const;  ///< InputError naming the bad value
  static std::vector<std::string> ExperimentIds();
  /// Walker trials the options will run (for a progress bar).
  int TotalWalkers() const;
};

/// Runs the experiments; the JSON holds, per experiment, every condition's summary, the
/// derived figures the seed reports (avoidance rate, time in m:ss, paired differences) and the
/// seed's own numbers. `text` receives the tables as printed.
nlohmann::json ReplicateTrials(const TrialReplicationOptions& options, const ProgressCallback& progress,
                               std::string* text);

}  // namespace etasim
