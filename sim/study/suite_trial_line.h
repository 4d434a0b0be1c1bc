#pragma once
// One line of a suite's trials.jsonl: everything its summary needs, so that a suite's results
// are always computed from these lines, whether they come from one run, a resumed run or the
// shards of many machines merged (sim/study/suite_runner.h). Numbers are written exactly (JSON's
// shortest round-trip form), so a summary of the lines equals a summary of the trials. Nothing
// in a line depends on the machine or its load: the detector's measured latency is left out.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "detectors/evaluation.h"
#include "trials/trial_record.h"

namespace etasim {

struct TrialOutcome;

struct SuiteTrial {
  std::string case_id;
  int walker = 0;
  /// The record as far as summaries read it: metrics, events, the last path sample exactly, and
  /// before it the path every second (for the case's trial report).
  TrialRecord record;
  bool has_detection = false;           ///< the walker wore a device
  std::vector<FrameEvaluation> frames;  ///< counts, distance error and situations per frame
  double simulated_s = 0;
};

/// {"case", "walker", "seed", "device_seed", "profile", "preferred_speed", "outcome",
///  "metrics", "events", "end": [y, speed, t, x] | null,
///  "track": [[t, x, y, speed] every 1 s, rounded to 1e-3],  "detection": [[pixel tp, fp, fn,
///  object tp, fp, fn, |distance error| | null, false warning, truth, predicted], ...] (with a
///  device), "simulated_s"}, one line without the newline.
std::string SuiteTrialLine(const std::string& case_id, const TrialOutcome& outcome, bool device);

/// Reads a line back; InputError naming `file`:`line` when it is not one.
SuiteTrial ParseSuiteTrial(const std::string& text, const std::string& file, int line);

}  // namespace etasim
