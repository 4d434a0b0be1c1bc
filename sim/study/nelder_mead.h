#pragma once
// A small deterministic Nelder-Mead minimiser within a box, for `etasim calibrate`
// (sim/study/calibrate_fit.h): a handful of parameters and an expensive, slightly rough loss (each
// evaluation runs simulated walkers), so no gradients and a hard budget of evaluations.

#include <functional>
#include <vector>

namespace etasim {

struct NelderMeadOptions {
  int max_evaluations = 30;
  /// Stop when the simplex is smaller than this in every coordinate, as a share of its range.
  double tolerance = 0.01;
  /// The first simplex: x0 moved by this share of each coordinate's range (away from a bound).
  double initial_step = 0.2;
};

struct NelderMeadResult {
  std::vector<double> x;
  double f = 0;
  int evaluations = 0;  ///< distinct points evaluated
};

/// Minimises f over lo <= x <= hi from x0 (clamped into the box). Points leaving the box are
/// projected back onto it; a point met twice is not evaluated again.
NelderMeadResult MinimiseNelderMead(const std::function<double(const std::vector<double>&)>& f,
                                    std::vector<double> x0, const std::vector<double>& lo,
                                    const std::vector<double>& hi, const NelderMeadOptions& o);

}  // namespace etasim
