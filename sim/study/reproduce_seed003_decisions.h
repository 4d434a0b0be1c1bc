#pragma once
// Seed 003's decisions reproduced (Tables 2-3): stereo_path_finder on seed 003's belt stereo
// camera, standing in the built-in scenes assets/scenarios/seed003_decisions, against the
// decision the scene's geometry calls for (detectors/path_decision_truth.h): left / right /
// straight / blocked, and the head alert.

#include <nlohmann/json.hpp>
#include <string>

#include "sim/study/reproduce_runs.h"

namespace etasim {

/// Frames the table renders (for the progress bar).
size_t Seed003DecisionFrames(const ReproduceDetectionOptions& o);
/// Runs the table, appends its printed form to `text`, returns it as JSON.
nlohmann::json ReproduceSeed003Decisions(const ReproduceDetectionOptions& o,
                                         ProgressCounter& progress, std::string& text);

}  // namespace etasim
