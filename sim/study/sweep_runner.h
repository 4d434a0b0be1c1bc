#pragma once
// `etasim sweep`: the trial of a scenario at every point of a grid of scenario keys
// (sim/study/sweep_grid.h). Each point's scenario is the base scenario's YAML with the point's
// values set (sim/study/scenario_edit.h) and read by the normal strict loader, so a bad path or
// value is the loader's own message, prefixed with the --param that gave it. Everything is checked
// before the first walker runs: the grid's size, every value of every --param on its own (loaded
// and made into a trial plan), every point's scenario, and the total of trials
// (scenes/run_limits.h).
//
// Every point's walkers are the same people: the seeds hash the base scenario, not the edited
// text (sim/engine/trial_loop.h SeedsOf), so the curves compare like with like (common random
// numbers), and a point's figures depend only on the scenario, its values and the seed, never on
// --jobs.

#include <optional>
#include <string>
#include <vector>

#include "sim/engine/progress_callback.h"
#include "sim/study/sweep_grid.h"
#include "trials/statistics.h"
#include "trials/trial_summary.h"

namespace etasim {

struct SweepOptions {
  std::string scenario;  ///< a scenario file, or "" / "default" for the built-in one
  std::vector<SweepParam> params;
  std::optional<int> walkers;  ///< per point (default: the scenario's walker.count)
  std::optional<uint64_t> seed;
  ProgressCallback progress;  ///< each finished trial (may be empty)
};

struct SweepRow {
  SweepPoint point;
  int walkers = 0;
  MeanInterval valid_depth, recall, warning_latency;  ///< sim/study/device_metrics.h
  TrialSummary summary;
};

struct SweepResult {
  std::string scenario;       ///< its name
  std::string scenario_file;  ///< as given ("<built-in default>" for the default)
  uint64_t seed = 0;
  std::string device;  ///< the first point's, "kinect_v1+plane_segmentation+tongue_matrix"
  std::vector<SweepParam> params;
  std::vector<SweepRow> rows;  ///< one per grid point, in grid order
};

SweepResult RunSweep(const SweepOptions& options);

/// One figure of a row: mean and 95 % interval over its walkers; n = 0 when no walker gave one.
struct SweepFigure {
  double mean = 0, lo = 0, hi = 0;
  int n = 0;
};

/// The figures of a sweep in sweep.csv order: column prefix, label and unit, whether it is a
/// fraction (plotted 0..1), and its value in a row.
struct SweepMetric {
  const char* name;
  const char* label;
  const char* unit;
  bool fraction;
  SweepFigure (*of)(const SweepRow&);
};
const std::vector<SweepMetric>& SweepMetrics();

}  // namespace etasim
