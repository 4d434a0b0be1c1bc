#pragma once
// Seed 002 Table 6 (section 3.7) reproduced: the 4-class situation confusion obstacle /
// upstairs / downstairs / barrier free of every detector, each on its seed's device, over the
// built-in set assets/scenarios/seed002_table6; the paper's matrix beside ours, and each
// disagreement (off-diagonal cell) explained in one line.

#include <nlohmann/json.hpp>
#include <string>

#include "sim/study/reproduce_runs.h"

namespace etasim {

/// Frames the table renders (for the progress bar).
size_t Seed002Table6Frames(const ReproduceDetectionOptions& o);
/// Runs the table, appends its printed form to `text`, returns it as JSON.
nlohmann::json ReproduceSeed002Table6(const ReproduceDetectionOptions& o, ProgressCounter& progress,
                                      std::string& text);

}  // namespace etasim
