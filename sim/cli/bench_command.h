#pragma once
#include <CLI/CLI.hpp>

namespace etasim {
/// `etasim bench render`: stage timings, each as a ratio to its reference path.
void AddBenchCommand(CLI::App& app);
}  // namespace etasim
