#pragma once
// Writing a finished trial: trials.jsonl (one line per walker), results.json and report.html.

#include <string>
#include <vector>

#include "sim/engine/trial_runner.h"
#include "sim/output/output_dir.h"
#include "sim/report/trial_report.h"

namespace etasim {

/// The report's view of the scene: corridor, obstacle footprints, stairs, people, start, goal.
ReportScene ReportSceneOf(const Scenario& s, const Scene& scene);
/// The encoding's actuators and the pattern of some of its codes.
ActuatorPicture ActuatorPictureOf(const Encoding& e, int max_codes = 8);

/// Writes the three files into `out` and returns the results document.
nlohmann::json WriteTrialOutputs(const TrialPlan& plan, const std::vector<TrialOutcome>& outcomes,
                                 double wall_s, const OutputDir& out);

}  // namespace etasim
