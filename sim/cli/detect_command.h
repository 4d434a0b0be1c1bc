#pragma once
#include <CLI/CLI.hpp>

namespace etasim {
/// `etasim detect`: run a detector on a scenario or a TUM folder, evaluate it against ground truth.
void AddDetectCommand(CLI::App& app);
}  // namespace etasim
