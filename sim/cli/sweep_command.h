#pragma once
#include <CLI/CLI.hpp>

namespace etasim {
/// `etasim sweep SCENARIO --param PATH=v1,v2,... --out DIR`: trials over a grid of scenario
/// keys; sweep.csv, degradation plots and sweep.html (sim/study/sweep_runner.h,
/// sim/study/sweep_outputs.h).
void AddSweepCommand(CLI::App& app);
}  // namespace etasim
