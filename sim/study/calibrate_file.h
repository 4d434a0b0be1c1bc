#pragma once
// calibration.yaml: the free parameters' fitted values (trials/free_parameters.h) as
// `etasim calibrate` writes them and `etasim reproduce trials --calibration FILE` applies them.
//
//   fitted_on: "seed003_table4, seed004_table2"   # fit sets only (sim/study/calibrate_figures.h)
//   walkers: 4                                    # per arm in the fit
//   loss: 3.21                                    # sum of squared normalised differences
//   parameters:
//     comfortable_decel: 0.271                    # free parameters, each within its range
//     veer: 0.25

#include <string>
#include <vector>

#include "trials/free_parameters.h"

namespace etasim {

struct Calibration {
  ProfileValues values;
  std::vector<std::string> fitted_on;
  int walkers = 1;
  double loss = 0;
};

/// Strict: unknown keys, a held-out or unknown set, a key that is not a free parameter or a
/// value outside its range are InputErrors naming `file` and the line.
Calibration ParseCalibration(const std::string& text, const std::string& file);
Calibration LoadCalibration(const std::string& path);
/// The file's text; values with 6 significant digits (ParseCalibration gives them back).
std::string CalibrationYaml(const Calibration& c);

}  // namespace etasim
