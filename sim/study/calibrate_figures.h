#pragma once
// The seeds' figures that `etasim reproduce trials` predicts, grouped in figure sets, each
// either a fit set (its figures may choose a free parameter's value, `etasim calibrate`) or a
// held-out test set (never used to choose a value: `calibrate --fit` refuses them by
// construction). One figure is a number or a range from a seed's table with the JSON pointer of
// its prediction in the document ReplicateTrials writes (sim/study/trial_replication.h).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace etasim {

struct FigureSet {
  std::string id;          ///< "seed003_table4"
  std::string experiment;  ///< the ReplicateTrials experiment that predicts it ("seed003")
  std::string title;       ///< "seed 003 Table 4"
  bool held_out = false;   ///< a test set: no parameter is tuned on it
};

/// Fit sets first, then the held-out ones.
const std::vector<FigureSet>& FigureSets();
std::vector<std::string> FitSetIds();
std::vector<std::string> HeldOutSetIds();
/// The set `id` as a fit set: an InputError naming `where` if it is unknown or held out.
const FigureSet& FindFitSet(const std::string& id, const std::string& where);

struct SeedFigure {
  std::string set;   ///< FigureSet id
  std::string name;  ///< "cane speed, 2 obstacles (m/s)"
  /// The replication arm (ReplicationArmIds) whose summary holds the prediction, or empty
  /// when it needs its whole experiment (an avoidance by side, a paired difference).
  std::string arm;
  std::string pointer;  ///< JSON pointer to {mean | fraction, ci95} in the replication document
  double paper_lo = 0, paper_hi = 0;  ///< the seed's figure (lo == hi) or its range
  std::string paper_text;             ///< as the seed gives it
  /// The loss's unit of difference (sim/study/calibrate_fit.h): 10 % of a speed or a time (seed 002
  /// Table 7's sd is 10 % of its mean), sqrt(max(hits, 1)) for a count of hits (Poisson).
  double scale = 1;
};

/// Every figure of a set, in table order; an empty list for an unknown id.
std::vector<SeedFigure> FiguresOf(const std::string& set);

struct FigurePrediction {
  bool found = false;  ///< the document holds it (the experiment ran and the value is finite)
  double mean = 0, lo = 0, hi = 0;
};
FigurePrediction Predicted(const nlohmann::json& replication, const SeedFigure& f);

/// [lo, hi] and [a, b] share a point: the seed's figure (or range) falls inside the interval.
bool IntervalsMeet(double lo, double hi, double a, double b);

/// ((mean - the nearest point of the seed's figure) / scale)^2; a figure not predicted costs
/// nothing (its arm did not run).
double SquaredNormalisedDifference(const SeedFigure& f, const FigurePrediction& p);

/// The set's block under its table: a header with the set's role, then per figure the seed's
/// figure, the prediction with its 95 % interval and whether the figure falls inside.
std::string FiguresText(const nlohmann::json& replication, const std::string& set);
nlohmann::json FiguresJson(const nlohmann::json& replication, const std::string& set);

}  // namespace etasim
