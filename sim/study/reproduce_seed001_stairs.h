#pragma once
// Seed 001 section 4.2.2 reproduced: the stair detection rate and the distance to the first
// step of every detector that reports flights (Warning stairs up / down), each on its seed's
// device, walking towards the built-in stair scenes (assets/scenarios/stairs); truth from the
// scene's flights and the camera's true pose (detectors/stair_walk_score.h).

#include <nlohmann/json.hpp>
#include <string>

#include "sim/study/reproduce_runs.h"

namespace etasim {

/// Frames the table renders (for the progress bar).
size_t Seed001StairFrames(const ReproduceDetectionOptions& o);
/// Runs the table, appends its printed form to `text`, returns it as JSON.
nlohmann::json ReproduceSeed001Stairs(const ReproduceDetectionOptions& o, ProgressCounter& progress,
                                      std::string& text);

}  // namespace etasim
