#pragma once
// Statistics over walkers: means with 95 % confidence intervals (Student t), the form the
// results.json contract reports every metric in (docs/ARCHITECTURE.md §7).

#include <nlohmann/json.hpp>
#include <vector>

#include "trials/trial_record.h"

namespace etasim {

struct MeanCi {
  int n = 0;
  double mean = 0, sd = 0, lo = 0, hi = 0;  ///< 95 % CI of the mean; lo = hi = mean for n < 2
};

/// Mean, sd and Student-t 95 % interval, clipped at 0 when `non_negative` (trial metrics are;
/// differences between two devices are not).
MeanCi Summarise(const std::vector<double>& values, bool non_negative = true);
nlohmann::json ToJson(const MeanCi& m);

/// {"collisions", "head_collisions", "falls", "near_misses", "stops", "warnings_sent",
///  "warnings_perceived", "warnings_misread", "walking_speed", "ppws", "time",
///  "path_efficiency": {mean, ci95: [lo, hi]}, "reached_goal": fraction}
nlohmann::json SummaryJson(const std::vector<TrialRecord>& records);

/// One walker's line of trials.jsonl: walker, seed, profile, preferred speed, metrics, events
/// and the path (one sample per 0.5 s), numbers rounded so that the file is byte-stable.
nlohmann::json TrialJson(const TrialRecord& r);

}  // namespace etasim
