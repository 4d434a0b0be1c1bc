#pragma once
#include <CLI/CLI.hpp>

namespace etasim {
/// `etasim trial`: closed-loop walker trials with a device; results.json, trials.jsonl,
/// report.html.
void AddTrialCommand(CLI::App& app);
}  // namespace etasim
