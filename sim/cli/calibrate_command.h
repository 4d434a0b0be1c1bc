#pragma once
#include <CLI/CLI.hpp>

namespace etasim {
/// `etasim calibrate`: fits the walker model's free parameters on the fit sets, writes
/// calibration.yaml and predicts the held-out sets with it (sim/study/calibrate_fit.h).
void AddCalibrateCommand(CLI::App& app);
}  // namespace etasim
