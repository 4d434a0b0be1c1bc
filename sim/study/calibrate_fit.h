#pragma once
// `etasim calibrate`: fits the walker model's free parameters (trials/free_parameters.h) on
// fit sets of seed figures (sim/study/calibrate_figures.h). The loss is the sum over the fit
// figures of ((prediction - the seed's figure) / its scale)^2, the predictions from the same arms
// `reproduce trials` runs (sim/study/trial_replication.h). The walkers' seeds do not depend on the
// parameters (common random numbers), so two evaluations differ only by the parameters, and a
// deterministic Nelder-Mead (sim/study/nelder_mead.h) searches each parameter's declared range.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/study/calibrate_figures.h"
#include "sim/study/nelder_mead.h"
#include "trials/free_parameters.h"

namespace etasim {

struct CalibrateOptions {
  std::vector<std::string> fit = FitSetIds();             ///< fit sets; held-out ones refused
  std::vector<std::string> params = FreeParameterKeys();  ///< what to fit
  int walkers = 4;                                        ///< per arm and evaluation
  /// Also fit on the figures of the arms that wear a device. Off by default: the person model
  /// is fitted on the arms without one (cane, walker and cane: no frames to render, a second
  /// or so per arm), and the device arms of the fit tables are predicted like the held-out
  /// sets. On, an evaluation renders seed 004's smart walker (minutes per evaluation).
  bool device_arms = false;
  NelderMeadOptions search;
  void Validate() const;  ///< InputError naming the bad option
};

/// The figures of the fit sets that enter the loss (those with an arm; device arms only with
/// device_arms).
std::vector<SeedFigure> LossFigures(const CalibrateOptions& o);

/// The values the profile files hold today (each parameter's first profile: they share one).
ProfileValues ProfileFileValues(const std::vector<std::string>& params);

struct CalibrationFit {
  ProfileValues start, fitted;
  double start_loss = 0, loss = 0;
  int evaluations = 0;
  /// {"arms": {id: summary}} at the fitted values: FiguresText reads it.
  nlohmann::json fitted_doc;
};

/// Fits `params` from `start` on `figures` (each with an arm). `log` receives one line per
/// evaluation (may be empty).
CalibrationFit FitFreeParameters(const std::vector<SeedFigure>& figures, const ProfileValues& start,
                                 int walkers, const NelderMeadOptions& search,
                                 const std::function<void(const std::string&)>& log);

}  // namespace etasim
